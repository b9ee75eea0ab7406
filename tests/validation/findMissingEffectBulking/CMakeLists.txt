# findMissingEffect with model kind bulkingModels (issue 8, item 2): a synthetic erodible-bed
# study made by makeBulkingCase (two views' trackBoundary zones.dat of a surging front, erosion
# depth from gf::BulkingModel with lambda 1.85 m^-1 and a hidden debulkingRate 1.5 1/s, about
# twice its detectable size, AR(1) noise from one seed per view) against a model case without
# debulking (lambda 1.8, re-tuned). The hidden case must name debulking with the fitted rate
# within 20 % of the truth and the structured gap halved, and write model.withDebulking; the
# null case (no debulking hidden) must give none. Bad input stops before any run with one line
# naming file and keyword. In-process model: the whole set takes a few seconds.
add_executable(makeBulkingCase makeBulkingCase.cpp)
target_link_libraries(makeBulkingCase PRIVATE gf_discrepancy)
target_compile_options(makeBulkingCase PRIVATE ${GF_WARNINGS})

set(root ${CMAKE_BINARY_DIR}/testTmp/validation/findMissingEffectBulking)
set(bin $<TARGET_FILE_DIR:findMissingEffect>)
set(labels "validation;quick")

add_test(NAME findMissingEffectBulking.make
  COMMAND sh -c "rm -rf '${root}' && \"$@\"" sh $<TARGET_FILE:makeBulkingCase> make ${root})
set_tests_properties(findMissingEffectBulking.make PROPERTIES FIXTURES_SETUP findMissingEffectBulking_make)

foreach(study hidden null)
  add_test(NAME findMissingEffectBulking.${study}
    COMMAND ${bin}/findMissingEffect -case ${root}/${study} -model ${root}/model)
  set_tests_properties(findMissingEffectBulking.${study} PROPERTIES
    FIXTURES_REQUIRED findMissingEffectBulking_make FIXTURES_SETUP findMissingEffectBulking_${study})
endforeach()
add_test(NAME findMissingEffectBulking.checkHidden
  COMMAND $<TARGET_FILE:makeBulkingCase> check ${root}/hidden debulking ${root}/model)
add_test(NAME findMissingEffectBulking.checkNull
  COMMAND $<TARGET_FILE:makeBulkingCase> check ${root}/null none ${root}/model)
set_tests_properties(findMissingEffectBulking.checkHidden PROPERTIES FIXTURES_REQUIRED findMissingEffectBulking_hidden)
set_tests_properties(findMissingEffectBulking.checkNull PROPERTIES FIXTURES_REQUIRED findMissingEffectBulking_null)

set(badInput ${CMAKE_CURRENT_SOURCE_DIR}/badInput.sh ${bin} ${root})
add_test(NAME findMissingEffectBulking.badColumn COMMAND ${badInput} badColumn badColumn
  "findMissingEffectDict.*measured/views: .*SV2/zones.dat has no column 'erosionDepth'")
add_test(NAME findMissingEffectBulking.badTimes COMMAND ${badInput} badTimes badTimes
  "findMissingEffectDict.*measured/views: .*SV2/zones.dat has other times than .*SV1/zones.dat")
add_test(NAME findMissingEffectBulking.badLaw COMMAND ${badInput} badLaw hidden
  "findMissingEffectDict.*law.*fermiX.*bernard2014, fagentsBaloga2006"
  system/findMissingEffectDict model/law fermiX)
add_test(NAME findMissingEffectBulking.badObservable COMMAND ${badInput} badObservable hidden
  "findMissingEffectDict.*observables: .velocity. is not one a bulkingModels model gives"
  system/findMissingEffectDict observables "(boundaryTrace velocity)")
add_test(NAME findMissingEffectBulking.oneView COMMAND ${badInput} oneView hidden
  "findMissingEffectDict.*measured/views: noiseModel replicates needs exactly 2 views"
  system/findMissingEffectDict measured/views "(\"postProcessing/trackBoundary/SV1/zones.dat\")")
add_test(NAME findMissingEffectBulking.blockBootstrap COMMAND ${badInput} blockBootstrap hidden
  "findMissingEffectDict.*measured/noiseModel: .*a boundary trace is one transient"
  system/findMissingEffectDict measured/noiseModel blockBootstrap)
add_test(NAME findMissingEffectBulking.badRetune COMMAND ${badInput} badRetune hidden
  "findMissingEffectDict.*retune/lambda/key: .*not an entry of the bulking model \\(fagentsBaloga2006\\); its entries: debulkingRate lambda vs"
  system/findMissingEffectDict retune/lambda/key system/postProcessDict/bulking/bernard2014Coeffs/entrainmentDistance)
set_tests_properties(findMissingEffectBulking.badColumn findMissingEffectBulking.badTimes
  findMissingEffectBulking.badLaw findMissingEffectBulking.badObservable findMissingEffectBulking.oneView
  findMissingEffectBulking.blockBootstrap findMissingEffectBulking.badRetune
  PROPERTIES FIXTURES_REQUIRED findMissingEffectBulking_make)

get_property(tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${tests} PROPERTIES LABELS "${labels}" TIMEOUT 60)
