# The calibration chain on DEM frames: a shortened copy of cases/chuteFixed38 (0.08 s settling,
# frames from 0.1 s after the tilt for 0.1 s, no steadiness check: the start-up of the flow)
# -> demChuteFoam -> renderSideViews -> pivFoam -> granularProfiles (dem, piv SV1, SV2) ->
# calibratePIV, then the issue's numbers: a in [0.95, 1.05] with R2 >= 0.98, k > 1 with R2 >= 0.9.
# Several minutes on 2 cores (label long). Needs every stage; skipped without them.
if(TARGET demChuteFoam AND TARGET renderSideViews AND TARGET pivFoam AND TARGET gfDictionary
   AND TARGET makeKinematicCase)
  set(demCase ${CMAKE_BINARY_DIR}/testTmp/profilesDem)
  set(demLabels "validation;dem;piv;profiles;long")
  set(here ${CMAKE_CURRENT_SOURCE_DIR})
  set(edit $<TARGET_FILE:gfDictionary>)
  add_test(NAME profilesDem.setup COMMAND sh -c "rm -rf '${demCase}' && \
cp -r '${PROJECT_SOURCE_DIR}/cases/chuteFixed38' '${demCase}' && cd '${demCase}' && \
'${edit}' system/controlDict -entry endTime -set '0.4 [s]' && \
'${edit}' system/controlDict -entry sampleDuration -set '0.1 [s]' && \
'${edit}' system/controlDict -entry writeInterval -set '0 [s]' && \
'${edit}' system/demDict -entry settleTime -set '0.08 [s]' && \
'${edit}' system/demDict -entry steadyState/interval -set '0.05 [s]' && \
'${edit}' system/demDict -entry steadyState/intervals -set 2 && \
for key in tolerance stdTolerance heightTolerance trendTolerance; do \
'${edit}' system/demDict -entry steadyState/$key -set 100 || exit 1; done && \
cp '${here}/cameraProperties' constant/ && cp '${here}/pivDict' '${here}/postProcessDict' system/")
  set_tests_properties(profilesDem.setup PROPERTIES LABELS "${demLabels}" TIMEOUT 60
    FIXTURES_SETUP profilesDem_setup)
  set(steps
    "dem|$<TARGET_FILE:demChuteFoam> -case ${demCase}"
    "render|$<TARGET_FILE:renderSideViews> -case ${demCase}"
    "piv|$<TARGET_FILE:pivFoam> -case ${demCase}"
    "profilesDem|$<TARGET_FILE:granularProfiles> -case ${demCase} -source dem"
    "profilesSV1|$<TARGET_FILE:granularProfiles> -case ${demCase} -source piv -view SV1"
    "profilesSV2|$<TARGET_FILE:granularProfiles> -case ${demCase} -source piv -view SV2"
    "calibrate|$<TARGET_FILE:calibratePIV> -case ${demCase}"
    "check|$<TARGET_FILE:makeKinematicCase> check ${demCase}")
  set(previous setup)
  foreach(step ${steps})
    string(REPLACE "|" ";" parts "${step}")
    list(GET parts 0 name)
    list(GET parts 1 command)
    separate_arguments(command UNIX_COMMAND "${command}")
    add_test(NAME profilesDem.${name} COMMAND ${command})
    set_tests_properties(profilesDem.${name} PROPERTIES LABELS "${demLabels}" TIMEOUT 3600
      FIXTURES_SETUP profilesDem_${name} FIXTURES_REQUIRED profilesDem_${previous})
    set(previous ${name})
  endforeach()
endif()
