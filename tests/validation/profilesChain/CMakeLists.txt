# The calibration chain on a kinematic stand-in for a DEM flow (grains with known mean motion and
# uncorrelated fluctuations): frames -> renderSideViews -> pivFoam -> granularProfiles (dem, piv
# SV1 and SV2) -> calibratePIV, then the issue's numbers: a in [0.95, 1.05] with R2 >= 0.98,
# k > 1 with R2 >= 0.9. Then (label long) the paper's PIV configuration comparison (Fig 5) on the
# same footage: pivConfigurations.sh; and k against texture, resolution and frame rate:
# pivSensitivity.sh. Needs the render and PIV stages; skipped without them.
if(TARGET renderSideViews AND TARGET pivFoam)
  add_executable(makeKinematicCase makeKinematicCase.cpp)
  target_link_libraries(makeKinematicCase PRIVATE gf_caseTree gf_frames)
  target_compile_options(makeKinematicCase PRIVATE ${GF_WARNINGS})

  set(chainCase ${CMAKE_BINARY_DIR}/testTmp/profilesChain)
  set(chainLabels "validation;piv;profiles")
  set(steps
    "make|$<TARGET_FILE:makeKinematicCase> make ${chainCase} 120"
    "render|$<TARGET_FILE:renderSideViews> -case ${chainCase}"
    "piv|$<TARGET_FILE:pivFoam> -case ${chainCase}"
    "dem|$<TARGET_FILE:granularProfiles> -case ${chainCase} -source dem"
    "pivSV1|$<TARGET_FILE:granularProfiles> -case ${chainCase} -source piv -view SV1"
    "pivSV2|$<TARGET_FILE:granularProfiles> -case ${chainCase} -source piv -view SV2"
    "calibrate|$<TARGET_FILE:calibratePIV> -case ${chainCase}"
    "check|$<TARGET_FILE:makeKinematicCase> check ${chainCase}")
  set(previous "")
  foreach(step ${steps})
    string(REPLACE "|" ";" parts "${step}")
    list(GET parts 0 name)
    list(GET parts 1 command)
    separate_arguments(command UNIX_COMMAND "${command}")
    if(name STREQUAL "make")
      add_test(NAME profilesChain.${name}
        COMMAND sh -c "rm -rf '${chainCase}' && \"$@\"" sh ${command})
    else()
      add_test(NAME profilesChain.${name} COMMAND ${command})
    endif()
    set_tests_properties(profilesChain.${name} PROPERTIES LABELS "${chainLabels}" TIMEOUT 900
      FIXTURES_SETUP profilesChain_${name})
    if(previous)
      set_tests_properties(profilesChain.${name} PROPERTIES FIXTURES_REQUIRED profilesChain_${previous})
    endif()
    set(previous ${name})
  endforeach()

  # which k: the calibration's setup against the footage k is applied to (issue 19, item 4)
  add_test(NAME profilesChain.calibrationSetup
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/calibrationSetup.sh $<TARGET_FILE_DIR:granularProfiles> ${chainCase})
  set_tests_properties(profilesChain.calibrationSetup PROPERTIES LABELS "${chainLabels}" TIMEOUT 300
    FIXTURES_REQUIRED profilesChain_check)

  # k for another footage's setup (issue 16, item 6): cases/pivCalibration/pivStudy setup
  if(TARGET gfDictionary AND TARGET calibratePIV)
    add_test(NAME profilesChain.setupCalibration
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/setupCalibration.sh $<TARGET_FILE_DIR:granularProfiles> ${chainCase}
              ${PROJECT_SOURCE_DIR})
    set_tests_properties(profilesChain.setupCalibration PROPERTIES LABELS "${chainLabels}" TIMEOUT 900
      FIXTURES_REQUIRED profilesChain_check)
  endif()

  # Fig 5 of the paper on the same footage: 1-4 passes from 4 d43, and 48/24/12/6 px
  add_test(NAME profilesChain.pivConfigurations
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/pivConfigurations.sh $<TARGET_FILE_DIR:pivFoam> ${chainCase} 60)
  set_tests_properties(profilesChain.pivConfigurations PROPERTIES LABELS "${chainLabels};long"
    TIMEOUT 1800 FIXTURES_REQUIRED profilesChain_calibrate)

  # beyond the paper (§4.2): k against texture, pixels per d43 and frame rate
  if(TARGET gfDictionary)
    add_test(NAME profilesChain.pivSensitivity
      COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/pivSensitivity.sh $<TARGET_FILE_DIR:pivFoam> ${chainCase} 60)
    set_tests_properties(profilesChain.pivSensitivity PROPERTIES LABELS "${chainLabels};long"
      TIMEOUT 1800 FIXTURES_REQUIRED profilesChain_calibrate)
  endif()
endif()
