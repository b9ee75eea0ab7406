# runs demChuteFoam: only with LAMMPS (GF_WITH_LAMMPS)
if(NOT TARGET demChuteFoam)
  return()
endif()
# Validation of the erodible-bed tutorial chuteErodible31 (issue 7), shortened: its Allrun runs
# DEM -> render -> PIV SV1 -> transient profiles -> trackBoundary -> bulkingModels; then
# checkErodibleFlow requires, after the front arrives, the PIV boundary below the initial bed
# level, DEM grains moving inside the initial bed, and a buffer zone with R² >= 0.9 in most
# flowing frames (docs/validation.md, "Erodible bed").
#   chuteErodible31.run / .check             CI: the 60 mm gate (2.4 mm), 0.3 s of flow
#   chuteErodible31.run100 / .check100       long: the 100 mm gate (4 mm), the tutorial's 0.4 s
add_executable(checkErodibleFlow checkErodibleFlow.cpp)
target_link_libraries(checkErodibleFlow PRIVATE gf_frames)
target_compile_options(checkErodibleFlow PRIVATE ${GF_WARNINGS})

set(script ${CMAKE_CURRENT_SOURCE_DIR}/runCase.sh)
set(src ${PROJECT_SOURCE_DIR}/cases/chuteErodible31)
set(tmp ${CMAKE_BINARY_DIR}/testTmp/validation)

add_test(NAME chuteErodible31.run
  COMMAND ${script} ${src} ${tmp}/chuteErodible31 $<TARGET_FILE_DIR:demChuteFoam> ${PROJECT_SOURCE_DIR}
          -gate 60 --
          system/controlDict sampleDuration "0.3 [s]"
          system/controlDict endTime "0.3 [s]"
          system/controlDict writeInterval "0 [s]"
          system/controlDict restartInterval "0 [s]")
set_tests_properties(chuteErodible31.run PROPERTIES LABELS "validation;dem;piv" TIMEOUT 1500
  FIXTURES_SETUP chuteErodible31Run)
add_test(NAME chuteErodible31.check COMMAND checkErodibleFlow ${tmp}/chuteErodible31)
set_tests_properties(chuteErodible31.check PROPERTIES LABELS "validation;dem" TIMEOUT 120
  FIXTURES_REQUIRED chuteErodible31Run)

add_test(NAME chuteErodible31.run100
  COMMAND ${script} ${src} ${tmp}/chuteErodible31gate100 $<TARGET_FILE_DIR:demChuteFoam>
          ${PROJECT_SOURCE_DIR} -gate 100 --)
set_tests_properties(chuteErodible31.run100 PROPERTIES LABELS "validation;dem;piv;long" TIMEOUT 3000
  FIXTURES_SETUP chuteErodible31Run100)
add_test(NAME chuteErodible31.check100 COMMAND checkErodibleFlow ${tmp}/chuteErodible31gate100)
set_tests_properties(chuteErodible31.check100 PROPERTIES LABELS "validation;dem;long" TIMEOUT 120
  FIXTURES_REQUIRED chuteErodible31Run100)

# Resume of the erodible bed (resumeCase.sh): a run killed after its first restart and rerun
# gives the uninterrupted run's frames bit for bit. Three settles of ~3,300 grains (~10 min on a
# loaded machine): long. Measured 2026-12-13: 108 of 108 frames identical.
add_test(NAME chuteErodible31.resume
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/resumeCase.sh ${src} ${tmp}/chuteErodibleResume
          $<TARGET_FILE_DIR:demChuteFoam>)
set_tests_properties(chuteErodible31.resume PROPERTIES LABELS "validation;dem;long" TIMEOUT 3000
  PASS_REGULAR_EXPRESSION "frames identical" FAIL_REGULAR_EXPRESSION "FAIL")

# Bad input of the erodible bed: exit 1, a message naming the file and keyword, nothing written
# (the script of chuteFixedBadInput)
set(badInput ${PROJECT_SOURCE_DIR}/tests/validation/chuteFixedBadInput/badInput.sh)
set(bin $<TARGET_FILE_DIR:demChuteFoam>)
add_test(NAME chuteErodible31.badGate COMMAND ${badInput} ${src} ${tmp}/chuteErodibleBad/gate ${bin}
  "constant/chuteProperties.*gateOpening.*must be > 0"
  constant/chuteProperties substrate/gateOpening "0 [mm]")
add_test(NAME chuteErodible31.badGateBox COMMAND ${badInput} ${src} ${tmp}/chuteErodibleBad/gateBox ${bin}
  "constant/chuteProperties.*gateOpening 0.013 m is larger than the release box"
  constant/chuteProperties substrate/gateOpening "13 [mm]")
add_test(NAME chuteErodible31.badLip COMMAND ${badInput} ${src} ${tmp}/chuteErodibleBad/lip ${bin}
  "constant/chuteProperties.*lipHeight 0.02 m is higher than the domain"
  constant/chuteProperties substrate/lipHeight "20 [mm]")
add_test(NAME chuteErodible31.badDepth COMMAND ${badInput} ${src} ${tmp}/chuteErodibleBad/depth ${bin}
  "constant/chuteProperties.*'depth' must be > 0"
  constant/chuteProperties substrate/depth "-1 [mm]")
set_tests_properties(chuteErodible31.badGate chuteErodible31.badGateBox chuteErodible31.badLip
  chuteErodible31.badDepth PROPERTIES LABELS "validation;dem;quick" TIMEOUT 60)
