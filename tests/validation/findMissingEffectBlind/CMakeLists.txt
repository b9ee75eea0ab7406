# findMissingEffect through the utility on blind cases made outside the repository's own
# measured cases (issue 15): cases/muIChute/blind/Allrun, two seeds per class, in a copy.
add_test(NAME findMissingEffectBlind
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/blind.sh ${PROJECT_SOURCE_DIR}/cases/muIChute
          ${CMAKE_BINARY_DIR}/testTmp/validation/findMissingEffectBlind
          $<TARGET_FILE_DIR:findMissingEffect> ${PROJECT_SOURCE_DIR})
set_tests_properties(findMissingEffectBlind PROPERTIES LABELS "validation;discrepancy" TIMEOUT 900)
