era_add_library(physics DEPS era::particles era::time era::core)
