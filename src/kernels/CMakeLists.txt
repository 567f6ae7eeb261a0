# SPDX-License-Identifier: GPL-3.0-or-later
era_add_library(kernels DEPS era::core)
