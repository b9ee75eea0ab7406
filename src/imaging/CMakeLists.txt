# gf_imaging: synthetic side-view footage rendered from DEM frames (renderSideViews): the
# cameras of cameraProperties, the renderer, textures. Reading footage is gf_footage.
gf_add_library(imaging DEPS gf_caseTree gf_frames ${OpenCV_LIBS})
target_include_directories(gf_imaging PUBLIC ${OpenCV_INCLUDE_DIRS})
if(GF_WITH_OPENMP)
  target_link_libraries(gf_imaging PUBLIC OpenMP::OpenMP_CXX)
endif()
