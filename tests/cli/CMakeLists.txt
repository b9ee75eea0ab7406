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
