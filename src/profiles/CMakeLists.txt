gf_add_library(profiles DEPS gf_caseTree gf_dem Eigen3::Eigen)
