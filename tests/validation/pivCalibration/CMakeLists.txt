# cases/pivCalibration: the paper's calibration on DEM footage (three slopes, both views, the
# Fig 5 PIV configurations and the a-priori sweep). The whole study is a long test: runQuick.sh
# runs `Allrun -quick` (38 deg: DEM, both views, calibration, study) in a copy beside a copy of
# the tutorial chuteFixed38 and checks its numbers (label long, about 15 minutes on 2 cores).
# The quick CI check is only the study driver's usage error.
if(TARGET demChuteFoam AND TARGET renderSideViews AND TARGET pivFoam AND TARGET granularProfiles
   AND TARGET calibratePIV AND TARGET gfDictionary)
  add_test(NAME pivCalibration.quick
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/runQuick.sh ${CMAKE_SOURCE_DIR}
            ${CMAKE_BINARY_DIR}/testTmp/pivCalibration $<TARGET_FILE_DIR:pivFoam>)
  set_tests_properties(pivCalibration.quick PROPERTIES
    LABELS "validation;dem;piv;profiles;long" TIMEOUT 5400)
endif()

# pivStudy's variants are caseVariant's (issue 18, item 5): five configurations on 4 pairs of
# the CI's chuteFixed38, a rerun that runs nothing, all made again after the source changed
if(TARGET demChuteFoam AND TARGET caseVariant)
  add_test(NAME pivCalibration.studyVariants
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/studyVariants.sh ${CMAKE_SOURCE_DIR}
            ${CMAKE_BINARY_DIR}/testTmp/validation/chuteFixed38
            ${CMAKE_BINARY_DIR}/testTmp/pivStudyVariants $<TARGET_FILE_DIR:pivFoam>)
  set_tests_properties(pivCalibration.studyVariants PROPERTIES LABELS "validation;piv;profiles"
    TIMEOUT 600 FIXTURES_REQUIRED chuteFixed38Run PASS_REGULAR_EXPRESSION "PASS: 5 configurations")
endif()

add_test(NAME pivCalibration.studyUsage
  COMMAND bash ${CMAKE_SOURCE_DIR}/cases/pivCalibration/pivStudy nonsense . .)
set_tests_properties(pivCalibration.studyUsage PROPERTIES LABELS "validation;quick"
  TIMEOUT 60 PASS_REGULAR_EXPRESSION "unknown study 'nonsense' \\(configurations sweep setup table\\)")
