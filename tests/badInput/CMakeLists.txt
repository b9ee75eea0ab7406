# Bad-input corpus and kill -9 tests (issue 17, item 7; tests/badInput/README.md).
# run.sh runs the rows of cases.tsv whose name or category matches its patterns; here one test
# per executable (the name prefix), so that a failure points at the stage. The fixtures are
# built once in the work folder and shared: the tests take one lock (no two build them at once).
set(badInputDir ${CMAKE_CURRENT_SOURCE_DIR})
set(badInputBin ${CMAKE_BINARY_DIR}/bin)
set(badInputWork ${CMAKE_BINARY_DIR}/testTmp/badInput)

# prefix of the case names | executable | labels, comma-separated (seconds measured on one busy core of 2, the
# fixtures already built; "quick" only for the groups of a few seconds on small fixtures)
set(badInputGroups
  piv  pivFoam           "reliability"         # 25 s, 83 cases
  gp   granularProfiles  "reliability"         # 21 s, 48 cases (28 MB fixture copied per case)
  rsv  renderSideViews   "reliability"         # 15 s, 32 cases
  cpiv calibratePIV      "reliability"         #  4 s
  tb   trackBoundary     "reliability"         #  3 s
  plot plotCase          "reliability"         #  2 s
  bm   bulkingModels     "reliability,quick"   #  1 s
  fme  findMissingEffect "reliability,quick"   #  3 s
  mui  muIChuteFoam      "reliability,quick"   #  2 s
  cam  calibrateCamera   "reliability,quick"   #  4 s
  gfd  gfDictionary      "reliability,quick"   #  1 s
  lab  makeLabFootage    "reliability,quick")  #  1 s
list(LENGTH badInputGroups n)
math(EXPR last "${n} - 1")
foreach(i RANGE 0 ${last} 3)
  math(EXPR j "${i} + 1")
  math(EXPR k "${i} + 2")
  list(GET badInputGroups ${i} prefix)
  list(GET badInputGroups ${j} exe)
  list(GET badInputGroups ${k} labels)
  string(REPLACE "," ";" labels "${labels}")
  add_test(NAME badInput.${exe}
    COMMAND ${badInputDir}/run.sh ${badInputBin} ${badInputWork} "${prefix}.*")
  set_tests_properties(badInput.${exe} PROPERTIES LABELS "${labels}" TIMEOUT 300
    RESOURCE_LOCK badInputWork)
endforeach()

# kill -9 during pivFoam, renderSideViews and granularProfiles, rerun, outputs identical (~25 s)
add_test(NAME badInput.kill
  COMMAND ${badInputDir}/kill.sh ${badInputBin} ${badInputWork} piv render profiles)
set_tests_properties(badInput.kill PROPERTIES LABELS "reliability" TIMEOUT 300
  RESOURCE_LOCK badInputWork)

# demChuteFoam: only with LAMMPS (a build without it has no demChuteFoam)
if(TARGET demChuteFoam)
  # bad dictionaries checked by -dryRun (nothing reaches LAMMPS, nothing is written; 5 s)
  add_test(NAME badInput.demChuteFoam
    COMMAND ${badInputDir}/run.sh ${badInputBin} ${badInputWork} "dem.*")
  set_tests_properties(badInput.demChuteFoam PROPERTIES LABELS "reliability;dem;quick" TIMEOUT 300
    RESOURCE_LOCK badInputWork)
  # runs that fail after they have started (not steady, stopped, LAMMPS lost atoms) over a
  # finished case, whose outputs must come back unchanged (~30 s: two fixture runs, four failing)
  add_test(NAME badInput.demChuteFoamRun
    COMMAND ${badInputDir}/run.sh ${badInputBin} ${badInputWork} "demrun.*")
  set_tests_properties(badInput.demChuteFoamRun PROPERTIES LABELS "reliability;dem" TIMEOUT 300
    RESOURCE_LOCK badInputWork)
  # kill -9 of the tiny chute by a relative and by an absolute -case, resumed bit for bit, and
  # of fresh runs over a finished case (~60 s: eight runs of ~270 grains)
  add_test(NAME badInput.killDem
    COMMAND ${badInputDir}/kill.sh ${badInputBin} ${badInputWork} dem)
  set_tests_properties(badInput.killDem PROPERTIES LABELS "reliability;dem" TIMEOUT 600
    RESOURCE_LOCK badInputWork)
endif()
