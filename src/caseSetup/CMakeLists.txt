era_add_library(caseSetup DEPS era::particles era::core)
