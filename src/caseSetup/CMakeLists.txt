era_add_library(caseSetup DEPS era::io era::particles era::core)
