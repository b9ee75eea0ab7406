gf_add_library(bulking DEPS gf_caseTree)
