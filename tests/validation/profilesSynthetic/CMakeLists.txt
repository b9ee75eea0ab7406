# Synthetic case with known answers: DEM frames and PIV fields written by makeProfilesCase,
# then granularProfiles (dem, piv) and calibratePIV, checked against eqs 1-4 and the
# factor built into the synthetic PIV. Also the bad-input messages.
add_executable(makeProfilesCase makeProfilesCase.cpp)
target_link_libraries(makeProfilesCase PRIVATE gf_caseTree gf_frames)
target_compile_options(makeProfilesCase PRIVATE ${GF_WARNINGS})

set(caseDir ${CMAKE_BINARY_DIR}/testTmp/profilesSynthetic)
set(badCase ${CMAKE_BINARY_DIR}/testTmp/profilesSyntheticBad)
set(labels "validation;profiles;quick")

add_test(NAME profilesSynthetic.make
  COMMAND ${CMAKE_COMMAND} -E env sh -c "rm -rf '${caseDir}' && '$<TARGET_FILE:makeProfilesCase>' make '${caseDir}'")
set_tests_properties(profilesSynthetic.make PROPERTIES LABELS "${labels}" TIMEOUT 120
  FIXTURES_SETUP profilesSyntheticCase)

add_test(NAME profilesSynthetic.dem COMMAND granularProfiles -case ${caseDir} -source dem)
set_tests_properties(profilesSynthetic.dem PROPERTIES LABELS "${labels}" TIMEOUT 120
  FIXTURES_REQUIRED profilesSyntheticCase FIXTURES_SETUP profilesSyntheticDem)

add_test(NAME profilesSynthetic.piv COMMAND granularProfiles -case ${caseDir} -source piv -view SV1)
set_tests_properties(profilesSynthetic.piv PROPERTIES LABELS "${labels}" TIMEOUT 120
  FIXTURES_REQUIRED "profilesSyntheticCase;profilesSyntheticDem" FIXTURES_SETUP profilesSyntheticPiv)

add_test(NAME profilesSynthetic.check COMMAND makeProfilesCase check ${caseDir})
set_tests_properties(profilesSynthetic.check PROPERTIES LABELS "${labels}" TIMEOUT 60
  FIXTURES_REQUIRED profilesSyntheticPiv)

add_test(NAME profilesSynthetic.calibrate COMMAND calibratePIV -case ${caseDir} -resamples 500)
set_tests_properties(profilesSynthetic.calibrate PROPERTIES LABELS "${labels}" TIMEOUT 60
  FIXTURES_REQUIRED profilesSyntheticPiv FIXTURES_SETUP profilesSyntheticCalibration)

add_test(NAME profilesSynthetic.checkCalibration COMMAND makeProfilesCase checkCalibration ${caseDir})
set_tests_properties(profilesSynthetic.checkCalibration PROPERTIES LABELS "${labels}" TIMEOUT 60
  FIXTURES_REQUIRED profilesSyntheticCalibration)

add_test(NAME profilesSynthetic.transient COMMAND granularProfiles -case ${caseDir} -source piv -view SV1 -transient)
set_tests_properties(profilesSynthetic.transient PROPERTIES LABELS "${labels}" TIMEOUT 120
  FIXTURES_REQUIRED profilesSyntheticPiv)

# Bad input: each must fail (exit status non-zero) with a message that says why.
function(gf_profiles_expect_error name regex)
  add_test(NAME profilesSynthetic.${name}
    COMMAND sh -c "out=$(\"$@\" 2>&1); rc=$?; echo \"$out\"; [ $rc -ne 0 ] && echo \"$out\" | grep -Eq -e '${regex}'"
    sh ${ARGN})
  set_tests_properties(profilesSynthetic.${name} PROPERTIES LABELS "${labels}" TIMEOUT 60
    FIXTURES_REQUIRED profilesSyntheticPiv)
endfunction()

gf_profiles_expect_error(noPivOutput "no PIV output for view SV2"
  $<TARGET_FILE:granularProfiles> -case ${caseDir} -source piv -view SV2)
gf_profiles_expect_error(badSource "-source must be one of: dem piv"
  $<TARGET_FILE:granularProfiles> -case ${caseDir} -source lidar)

# mismatched bin heights: PIV profiles of a copy made with binHeight 2 d43
add_test(NAME profilesSynthetic.makeMismatch
  COMMAND sh -c "rm -rf '${badCase}' && mkdir -p '${badCase}' && cp -r '${caseDir}/postProcessing' '${badCase}/' && \
mkdir -p '${badCase}/piv' '${badCase}/images' '${badCase}/dem' '${badCase}/system' '${badCase}/constant' && \
cp -r '${caseDir}/piv/SV1' '${badCase}/piv/' && cp -r '${caseDir}/images/SV1' '${badCase}/images/' && \
cp '${caseDir}/dem/chuteGeometry' '${badCase}/dem/' && cp '${caseDir}/constant/cameraProperties' '${badCase}/constant/' && \
printf 'FoamFile { object postProcessDict; }\\nbinHeight 2 [d43];\\nsteadyWindow (1 2.4) [s];\\n' > '${badCase}/system/postProcessDict' && \
'$<TARGET_FILE:granularProfiles>' -case '${badCase}' -source piv -view SV1")
set_tests_properties(profilesSynthetic.makeMismatch PROPERTIES LABELS "${labels}" TIMEOUT 120
  FIXTURES_REQUIRED profilesSyntheticPiv FIXTURES_SETUP profilesSyntheticMismatch)

add_test(NAME profilesSynthetic.mismatchedBins
  COMMAND sh -c "out=$('$<TARGET_FILE:calibratePIV>' -case '${badCase}' 2>&1); rc=$?; echo \"$out\"; [ $rc -ne 0 ] && echo \"$out\" | grep -q -e 'mismatched bin heights'")
set_tests_properties(profilesSynthetic.mismatchedBins PROPERTIES LABELS "${labels}" TIMEOUT 60
  FIXTURES_REQUIRED profilesSyntheticMismatch)
