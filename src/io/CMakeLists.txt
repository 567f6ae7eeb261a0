era_add_library(io DEPS era::particles era::core ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS era_io MODULES ${VTK_LIBRARIES})
