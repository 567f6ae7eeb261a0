era_add_library(postProcessing DEPS era::io era::time era::particles era::core)
