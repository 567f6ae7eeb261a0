# CMake generated Testfile for 
# Source directory: /work/wt-simd/tests
# Build directory: /work/wt-simd/build2/tests
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
include("/work/wt-simd/build2/tests/unit_caseSetup[1]_include.cmake")
include("/work/wt-simd/build2/tests/unit_core[1]_include.cmake")
include("/work/wt-simd/build2/tests/unit_io[1]_include.cmake")
include("/work/wt-simd/build2/tests/unit_kernels[1]_include.cmake")
include("/work/wt-simd/build2/tests/unit_materials[1]_include.cmake")
include("/work/wt-simd/build2/tests/unit_neighbours[1]_include.cmake")
include("/work/wt-simd/build2/tests/unit_particles[1]_include.cmake")
include("/work/wt-simd/build2/tests/unit_physics[1]_include.cmake")
include("/work/wt-simd/build2/tests/unit_postProcessing[1]_include.cmake")
include("/work/wt-simd/build2/tests/unit_sph[1]_include.cmake")
include("/work/wt-simd/build2/tests/unit_time[1]_include.cmake")
subdirs("integration")
