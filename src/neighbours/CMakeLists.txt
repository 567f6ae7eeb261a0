# SPDX-License-Identifier: GPL-3.0-or-later
era_add_library(neighbours DEPS era::core PkgConfig::HWY)
# the vector distance tests round as the scalar code: no fused multiply-add
set_source_files_properties(CandidateLanes.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
