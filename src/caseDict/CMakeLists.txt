gf_add_library(caseDict)
