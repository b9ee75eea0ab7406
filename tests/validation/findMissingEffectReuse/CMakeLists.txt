# findMissingEffect reuses a model run only when its changes and the model case's own inputs
# are what they were (issue 8, item 2): the continuum studies of cases/muIChute/hidden, run
# again (every run reused), then again after an edit of the model case (none reused).
add_test(NAME findMissingEffectReuse
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/reuse.sh ${PROJECT_SOURCE_DIR}/cases/muIChute
          ${CMAKE_BINARY_DIR}/testTmp/validation/findMissingEffectReuse
          $<TARGET_FILE_DIR:findMissingEffect> ${PROJECT_SOURCE_DIR})
set_tests_properties(findMissingEffectReuse PROPERTIES LABELS "validation" TIMEOUT 600)
