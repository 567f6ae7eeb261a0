era_add_library(materials DEPS era::core)
