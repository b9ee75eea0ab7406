gf_add_library(granular DEPS gf_caseDict Eigen3::Eigen)
