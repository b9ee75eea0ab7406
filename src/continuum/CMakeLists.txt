gf_add_library(continuum DEPS gf_caseTree Eigen3::Eigen)
