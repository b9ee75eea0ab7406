gf_add_library(boundary DEPS gf_caseTree gf_frames gf_profiles Eigen3::Eigen)
