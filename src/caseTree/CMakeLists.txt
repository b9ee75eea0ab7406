gf_add_library(caseTree DEPS gf_caseDict VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
