era_add_library(physics DEPS era::postProcessing era::io era::time era::particles era::core)
