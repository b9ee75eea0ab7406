# runs demChuteFoam: only with LAMMPS (GF_WITH_LAMMPS)
if(NOT TARGET demChuteFoam)
  return()
endif()
# Steeper is faster: chuteFixed36 and chuteFixed40, shortened, both reach a steady state, and
# at the same height above the base the 40° flow is faster. Labelled long (not in CI): 36°
# becomes steady at 2.0 s and 40° only at 2.75 s (trend 4.2 % of the 5 % allowed), measured
# 1,023 s and 1,151 s of DEM on the loaded machine (docs/demChuteFoam.md); passes (0.21 against
# 0.83 m/s at 8.5 d43). On a machine loaded 12-16 a first attempt reached only 1 s of flow in
# 1,200 s: hence the 2,400 s timeout.
# Run with `ctest -L long -R chuteFixed36vs40 -j2`.
set(runCase ${PROJECT_SOURCE_DIR}/tests/validation/chuteFixed38/runCase.sh)
set(tmp ${CMAKE_BINARY_DIR}/testTmp/validation/chuteFixed36vs40)
foreach(slope 36 40)
  add_test(NAME chuteFixed36vs40.run${slope}
    COMMAND ${runCase} ${PROJECT_SOURCE_DIR}/cases/chuteFixed${slope} ${tmp}/chuteFixed${slope}
            $<TARGET_FILE_DIR:demChuteFoam> ${PROJECT_SOURCE_DIR}
            system/controlDict endTime "3 [s]"
            system/controlDict sampleDuration "0.25 [s]"
            system/controlDict writeInterval "0 [s]"
            system/controlDict restartInterval "0 [s]")
  set_tests_properties(chuteFixed36vs40.run${slope} PROPERTIES LABELS "validation;dem;long"
    TIMEOUT 2400 FIXTURES_SETUP chuteFixed36vs40Run)
endforeach()
add_test(NAME chuteFixed36vs40.faster
  COMMAND checkChuteFlow ${tmp}/chuteFixed36 -faster ${tmp}/chuteFixed40)
set_tests_properties(chuteFixed36vs40.faster PROPERTIES LABELS "validation;dem;long" TIMEOUT 120
  FIXTURES_REQUIRED chuteFixed36vs40Run)
# the steeper slope judged alone in the paper's terms (steady, basal slip, monotonic)
add_test(NAME chuteFixed36vs40.paper40 COMMAND checkChuteFlow ${tmp}/chuteFixed40)
set_tests_properties(chuteFixed36vs40.paper40 PROPERTIES LABELS "validation;dem;long" TIMEOUT 120
  FIXTURES_REQUIRED chuteFixed36vs40Run)
