gf_add_library(discrepancy DEPS gf_caseTree gf_continuum Eigen3::Eigen)
