# SPDX-License-Identifier: GPL-3.0-or-later
# Libraries in dependency order; each is the target era::<folder>.
add_subdirectory(core)
add_subdirectory(particles)
add_subdirectory(neighbours)
add_subdirectory(kernels)
add_subdirectory(io)
add_subdirectory(time)
add_subdirectory(caseSetup)
add_subdirectory(postProcessing)
add_subdirectory(materials)
add_subdirectory(sph)
add_subdirectory(physics)
