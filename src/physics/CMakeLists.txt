era_add_library(physics DEPS era::sph era::postProcessing era::materials era::neighbours era::kernels era::io era::time era::particles era::core)
