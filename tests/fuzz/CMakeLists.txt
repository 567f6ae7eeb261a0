# SPDX-License-Identifier: GPL-3.0-or-later
# libFuzzer targets (configure with -DERA_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++; tests/fuzz/runFuzz
# builds and runs them for a bounded time). Every library is instrumented for coverage and built
# with AddressSanitizer and UndefinedBehaviorSanitizer (see the top-level CMakeLists.txt).
foreach(target fuzzDictionary fuzzParticleFields)
    string(SUBSTRING ${target} 4 -1 stem)
    add_executable(${target} Fuzz${stem}.cpp)
    target_link_libraries(${target} PRIVATE era::io era::core)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    target_compile_definitions(${target} PRIVATE ERA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

add_executable(fuzzParticleFieldSeeds FuzzSeeds.cpp)
target_link_libraries(fuzzParticleFieldSeeds PRIVATE era::io era::core)
