# runs demChuteFoam: only with LAMMPS (GF_WITH_LAMMPS)
if(NOT TARGET demChuteFoam)
  return()
endif()
# Validation of the tutorial chuteFixed38, shortened: its Allrun runs the whole chain (DEM ->
# render -> PIV SV1 -> profiles -> calibratePIV); the DEM reaches a steady state (Allrun exits 0
# only then); the calibration of PIV against DEM truth gives a in [0.95, 1.05] with R² >= 0.98 and
# k > 1 with R² >= 0.9, the 95 % interval of k above 1 (chuteFixed38.calibration, issue 6); and
# the DEM is judged in the paper's terms (chuteFixed38.profile, issue 16 item 5): the last two
# 0.25 s intervals of flowStats.dat agree within 5 % (mean velocity, its std) and 10 % (height),
# the lowest bin moves at less than 5 % of the surface velocity, the profile rises monotonically.
# The Bagnold R² (0.935 measured at 38°) and the bulk solid fraction are printed by that test
# and reported in docs/validation.md, not asserted (the paper does not ask for them).
# Measured with the machine loaded 12-16: the whole chain 1,284 s, of which the DEM 1,138 s
# (5 min 20 s on a quiet machine): hence the 2,400 s timeout.
add_executable(checkChuteFlow checkChuteFlow.cpp)
target_link_libraries(checkChuteFlow PRIVATE gf_frames gf_caseTree gf_dem)
target_compile_options(checkChuteFlow PRIVATE ${GF_WARNINGS})

set(caseDir ${CMAKE_BINARY_DIR}/testTmp/validation/chuteFixed38)
add_test(NAME chuteFixed38.run
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runCase.sh ${PROJECT_SOURCE_DIR}/cases/chuteFixed38
          ${caseDir} $<TARGET_FILE_DIR:demChuteFoam> ${PROJECT_SOURCE_DIR}
          system/controlDict endTime "3 [s]"
          system/controlDict sampleDuration "0.25 [s]"
          system/controlDict writeInterval "0 [s]"
          system/controlDict restartInterval "0 [s]")
set_tests_properties(chuteFixed38.run PROPERTIES LABELS "validation;dem;piv" TIMEOUT 2400
  FIXTURES_SETUP chuteFixed38Run)

add_test(NAME chuteFixed38.profile COMMAND checkChuteFlow ${caseDir})
set_tests_properties(chuteFixed38.profile PROPERTIES LABELS "validation;dem" TIMEOUT 60
  FIXTURES_REQUIRED chuteFixed38Run)

# makeKinematicCase (tests/validation/profilesChain) checks constant/pivCalibration
add_test(NAME chuteFixed38.calibration COMMAND $<TARGET_FILE:makeKinematicCase> check ${caseDir})
set_tests_properties(chuteFixed38.calibration PROPERTIES LABELS "validation;piv" TIMEOUT 60
  FIXTURES_REQUIRED chuteFixed38Run)
