gf_add_library(boundary DEPS gf_caseTree gf_dem Eigen3::Eigen)
