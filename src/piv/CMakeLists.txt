# gf_piv: multi-pass window-deformation PIV (FFTW float correlation, sub-pixel peaks,
# validation, predictor deformation), image pre-processing and masks.
gf_add_library(piv DEPS gf_caseTree gf_footage PkgConfig::FFTW3F Eigen3::Eigen)
if(GF_WITH_OPENMP)
  target_link_libraries(gf_piv PUBLIC OpenMP::OpenMP_CXX)
endif()
