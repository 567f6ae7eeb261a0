# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.20)
project(eraSPH VERSION 0.1.0 DESCRIPTION "SPH hydrocode for impact and explosive-driven problems" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

option(ERA_NATIVE "Optimise for this machine's processor (-march=native)" OFF)
option(ERA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ERA_BUILD_TESTS "Build the test suite" ON)
option(ERA_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang++; implies ASan+UBSan)" OFF)

# -Wno-restrict: GCC 12 reports false positives in std::string concatenation at -O3 (GCC bug 105329)
add_compile_options(-Wall -Wextra $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict> -Wno-missing-field-initializers -fno-math-errno)
if(ERA_NATIVE)
    add_compile_options(-march=native)
endif()
if(ERA_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
endif()
if(ERA_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "ERA_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
    endif()
    # every library carries the fuzzer's coverage instrumentation; undefined behaviour aborts
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                        -fno-omit-frame-pointer -g)
    add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(ZLIB REQUIRED)
# Highway (Debian's libhwy-dev, 1.0.3 in Debian 12; etc/installDependencies installs it): the
# vector-lane pair pass (src/sph/Lane*.cpp), compiled for every x86 instruction set and chosen at
# run time. Required: without it the configure step stops here and says so.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HWY REQUIRED IMPORTED_TARGET libhwy)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)
set(CMAKE_BUILD_RPATH "$ORIGIN/../lib")

# era_add_library(name DEPS era::x ... [PUBLIC_LIBS ...])
# One shared library per folder of src/ (shared, so that models registering themselves in their
# own .cpp are never dropped by the linker). Sources are every .cpp in the folder.
function(era_add_library name)
    cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
    add_library(era_${name} SHARED ${sources})
    add_library(era::${name} ALIAS era_${name})
    target_include_directories(era_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(era_${name} PUBLIC ${ARG_DEPS})
endfunction()

# `. eraRunFunctions` in a tutorial's Allrun finds this build's source tree from the PATH.
configure_file(etc/eraRunFunctions.in ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/eraRunFunctions @ONLY
               FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

add_subdirectory(src)
add_subdirectory(applications)

if(ERA_BUILD_TESTS)
    find_package(GTest REQUIRED)
    enable_testing()
    add_subdirectory(tests)
endif()
if(ERA_FUZZ)
    add_subdirectory(tests/fuzz)
endif()
