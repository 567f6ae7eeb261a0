era_add_library(particles DEPS era::core)
