gf_add_library(profiles DEPS gf_caseTree gf_dem Eigen3::Eigen)
if(GF_WITH_OPENMP)
  target_link_libraries(gf_profiles PUBLIC OpenMP::OpenMP_CXX)
endif()
