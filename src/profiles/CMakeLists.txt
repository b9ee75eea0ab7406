gf_add_library(profiles DEPS gf_caseTree gf_frames Eigen3::Eigen)
