gf_add_executable(plotCase DEPS gf_caseTree)
