gf_add_library(dem DEPS gf_caseTree gf_granular PkgConfig::LAMMPS)
