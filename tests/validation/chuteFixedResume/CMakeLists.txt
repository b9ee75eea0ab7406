# runs demChuteFoam: only with LAMMPS (GF_WITH_LAMMPS)
if(NOT TARGET demChuteFoam)
  return()
endif()
# Restart and resume (issue 3, item 6): a tiny chute (~270 grains, restarts every 0.05 s) run
# uninterrupted, and run again killed (SIGKILL) after a restart written during sampling, then
# rerun; the rerun must resume from the newest restart and the two runs' frames must be
# identical, particle by particle, bit for bit (compareFrames).
add_executable(compareFrames compareFrames.cpp)
target_link_libraries(compareFrames PRIVATE gf_frames)
target_compile_options(compareFrames PRIVATE ${GF_WARNINGS})

add_test(NAME chuteFixedResume
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/resumeCase.sh ${PROJECT_SOURCE_DIR}/cases/chuteFixed38
          ${CMAKE_BINARY_DIR}/testTmp/validation/chuteFixedResume $<TARGET_FILE_DIR:demChuteFoam>)
set_tests_properties(chuteFixedResume PROPERTIES LABELS "validation;dem" TIMEOUT 900)

# Serial against parallel (issue 3, item 7): the same tiny chute on 1 and 2 MPI ranks writes the
# same frames with the same particles and statistically the same flow (parallelCase.sh)
if(GF_WITH_MPI)
  add_test(NAME chuteFixedParallel
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/parallelCase.sh ${PROJECT_SOURCE_DIR}/cases/chuteFixed38
            ${CMAKE_BINARY_DIR}/testTmp/validation/chuteFixedParallel $<TARGET_FILE_DIR:demChuteFoam>)
  set_tests_properties(chuteFixedParallel PROPERTIES LABELS "validation;dem" TIMEOUT 900)
endif()
