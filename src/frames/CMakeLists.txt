gf_add_library(frames DEPS gf_caseTree)
