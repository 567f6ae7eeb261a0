# CMake generated Testfile for 
# Source directory: /work/wt-simd
# Build directory: /work/wt-simd/build2
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
subdirs("src")
subdirs("applications")
subdirs("tests")
