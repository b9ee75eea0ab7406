# Every executable made with gf_add_executable gets two tests:
#   <exe>.help        `<exe> -help` exits 0 and prints a Usage line naming the executable
#   <exe>.badOption   `<exe> -noSuchOption` exits non-zero (WILL_FAIL)
get_property(executables GLOBAL PROPERTY GF_EXECUTABLES)
foreach(exe ${executables})
  add_test(NAME ${exe}.help COMMAND ${exe} -help)
  set_tests_properties(${exe}.help PROPERTIES LABELS "quick;cli"
    PASS_REGULAR_EXPRESSION "Usage: ${exe}")
  add_test(NAME ${exe}.badOption COMMAND ${exe} -noSuchOption)
  set_tests_properties(${exe}.badOption PROPERTIES LABELS "quick;cli" WILL_FAIL TRUE)
endforeach()

# Bad input gives one line naming file and line, and exit status 1
set(expectError ${CMAKE_CURRENT_SOURCE_DIR}/expectError.sh)
set(cliData ${CMAKE_CURRENT_SOURCE_DIR}/data)
add_test(NAME gfDictionary.malformed COMMAND ${expectError}
  "unterminatedDict at line 6: dictionary 'passes' opened at line 6 has no closing '}'"
  $<TARGET_FILE:gfDictionary> ${cliData}/unterminatedDict)
add_test(NAME gfDictionary.undefinedKeyword COMMAND ${expectError}
  "undefinedKeyDict at line [0-9]+: keyword 'windowSizes' is undefined in dictionary 'undefinedKeyDict/passes'"
  $<TARGET_FILE:gfDictionary> ${cliData}/undefinedKeyDict -entry passes/windowSizes -value)
add_test(NAME gfDictionary.missingFile COMMAND ${expectError}
  "noSuchDict: file does not exist" $<TARGET_FILE:gfDictionary> ${cliData}/noSuchDict)
# the first missing part of a path is named, not its last (nothere/x named 'x')
add_test(NAME gfDictionary.missingPathPart COMMAND ${expectError}
  "undefinedKeyDict at line 1: keyword 'nothere' is undefined in dictionary 'undefinedKeyDict'"
  $<TARGET_FILE:gfDictionary> ${cliData}/undefinedKeyDict -entry nothere/x -value)
set_tests_properties(gfDictionary.malformed gfDictionary.undefinedKeyword gfDictionary.missingFile
  gfDictionary.missingPathPart PROPERTIES LABELS "quick;cli")

# the utility's name once, not twice ("bulkingModels: bulkingModels: no ...", issue 17)
add_test(NAME bulkingModels.noZones COMMAND ${expectError}
  "^bulkingModels: no .*postProcessing/trackBoundary/zones.dat \\(run trackBoundary first\\)$"
  $<TARGET_FILE:bulkingModels> -case ${cliData})
add_test(NAME trackBoundary.unknownSource COMMAND ${expectError}
  "^trackBoundary: [^:]*unknown source 'x'; valid sources: dem piv$"
  $<TARGET_FILE:trackBoundary> -case ${cliData} -source x)
set_tests_properties(bulkingModels.noZones trackBoundary.unknownSource PROPERTIES LABELS "quick;cli")

# plotCase on a case with nothing drawn yet, or a folder without scripts, says so
add_test(NAME plotCase.noPostProcessing COMMAND ${expectError}
  "no folder .*postProcessing: run the stages that write it first"
  $<TARGET_FILE:plotCase> -case ${cliData})
add_test(NAME plotCase.noScripts COMMAND ${expectError}
  "no gnuplot scripts \\(\\*\\.gp\\) below"
  $<TARGET_FILE:plotCase> -case ${PROJECT_SOURCE_DIR} -dir tests/cli/data)
set_tests_properties(plotCase.noPostProcessing plotCase.noScripts PROPERTIES LABELS "quick;cli")

# caseVariant: a change that is not FILE/ENTRY=VALUE, a file the source lacks, a value that
# breaks the file (its line in the source), no -to; each exits 1 with one line, writes nothing
set(variantSource ${PROJECT_SOURCE_DIR}/cases/chuteFixed38)
set(variantDir ${CMAKE_BINARY_DIR}/testTmp/cli/caseVariant)
add_test(NAME caseVariant.notAChange COMMAND ${expectError}
  "'system/pivDict' is not a change FILE/ENTRY=VALUE"
  $<TARGET_FILE:caseVariant> -case ${variantSource} -to ${variantDir}/a system/pivDict)
add_test(NAME caseVariant.noSuchDictionary COMMAND ${expectError}
  "chuteFixed38/system/noDict: no dictionary system/noDict for the change of 'x'"
  $<TARGET_FILE:caseVariant> -case ${variantSource} -to ${variantDir}/b system/noDict/x=1)
add_test(NAME caseVariant.breaksTheFile COMMAND ${expectError}
  "chuteFixed38/system/pivDict at line [0-9]+: .*windowSizes"
  $<TARGET_FILE:caseVariant> -case ${variantSource} -to ${variantDir}/c "system/pivDict/windowSizes=(4 2")
add_test(NAME caseVariant.noTo COMMAND ${expectError} "caseVariant needs -to DIR"
  $<TARGET_FILE:caseVariant> -case ${variantSource} system/pivDict/overlap=0.5)
set_tests_properties(caseVariant.notAChange caseVariant.noSuchDictionary caseVariant.breaksTheFile
  caseVariant.noTo PROPERTIES LABELS "quick;cli")
