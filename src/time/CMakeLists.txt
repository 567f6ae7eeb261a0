era_add_library(time DEPS era::io era::core)
