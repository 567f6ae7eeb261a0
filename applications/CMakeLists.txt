# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(sphSolve solvers/sphSolve/sphSolve.cpp)
target_link_libraries(sphSolve PRIVATE era::postProcessing era::physics era::io era::time era::core)

add_executable(eraCaseSetup utilities/eraCaseSetup/eraCaseSetup.cpp)
target_link_libraries(eraCaseSetup PRIVATE era::caseSetup era::io era::time era::core)

add_executable(sphPostProcess utilities/sphPostProcess/sphPostProcess.cpp)
target_link_libraries(sphPostProcess PRIVATE era::postProcessing era::io era::time era::core)
