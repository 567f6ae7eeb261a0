# SPDX-License-Identifier: GPL-3.0-or-later
# common/OpenMPThreads.cpp is compiled into each executable: its .preinit_array entry (the wait
# policy, set before libgomp loads) works only in the executable itself, not in a shared library.
add_executable(sphSolve solvers/sphSolve/sphSolve.cpp common/OpenMPThreads.cpp)
target_link_libraries(sphSolve PRIVATE era::postProcessing era::physics era::io era::time era::core)

add_executable(eraCaseSetup utilities/eraCaseSetup/eraCaseSetup.cpp common/OpenMPThreads.cpp)
target_link_libraries(eraCaseSetup PRIVATE era::caseSetup era::io era::time era::core)

add_executable(sphPostProcess utilities/sphPostProcess/sphPostProcess.cpp common/OpenMPThreads.cpp)
target_link_libraries(sphPostProcess PRIVATE era::postProcessing era::io era::time era::core)

foreach(app sphSolve eraCaseSetup sphPostProcess)
    target_include_directories(${app} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
