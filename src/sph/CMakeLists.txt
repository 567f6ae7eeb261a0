# SPDX-License-Identifier: GPL-3.0-or-later
era_add_library(sph DEPS era::materials era::neighbours era::kernels era::particles era::core PkgConfig::HWY)
