gf_add_library(discrepancy DEPS gf_caseTree gf_continuum gf_bulking Eigen3::Eigen)
