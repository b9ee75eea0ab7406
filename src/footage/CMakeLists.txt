# gf_footage: what a user's own footage needs, without rendering or the DEM: image, video and
# multi-page TIFF readers, the lens model and the chessboard it is fitted on.
gf_add_library(footage DEPS gf_caseTree ${OpenCV_LIBS} ZLIB::ZLIB)
target_include_directories(gf_footage PUBLIC ${OpenCV_INCLUDE_DIRS})
