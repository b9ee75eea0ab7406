# A second slope tells a larger dilatancy from rolling resistance (issue 15):
# cases/muIChute/twoSlopes/Allrun, three seeds per truth, in a copy.
add_test(NAME findMissingEffectTwoSlopes
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/twoSlopes.sh ${PROJECT_SOURCE_DIR}/cases/muIChute
          ${CMAKE_BINARY_DIR}/testTmp/validation/findMissingEffectTwoSlopes
          $<TARGET_FILE_DIR:findMissingEffect> ${PROJECT_SOURCE_DIR})
set_tests_properties(findMissingEffectTwoSlopes PROPERTIES LABELS "validation;discrepancy" TIMEOUT 900)
