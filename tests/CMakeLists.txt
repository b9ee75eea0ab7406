# Tests. Labels: quick (seconds), dem, piv, validation (runs a small case), long (not in CI).
#   unit/test_<lib>[_<part>].cpp   GoogleTest, linked against gf_<lib>; one executable per file
#   cli/CMakeLists.txt             -help and bad-call tests of every executable
#   validation/<name>/             CTest fixtures that run a small case and check numbers

include(GoogleTest)

file(GLOB unitTests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.cpp)
list(SORT unitTests)
foreach(source ${unitTests})
  get_filename_component(testName ${source} NAME_WE)
  string(REGEX REPLACE "^test_([A-Za-z0-9]+).*$" "\\1" lib ${testName})
  if(NOT TARGET gf_${lib})
    continue()   # gf_dem without GF_WITH_LAMMPS
  endif()
  add_executable(${testName} ${source})
  target_compile_options(${testName} PRIVATE ${GF_WARNINGS})
  target_include_directories(${testName} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/unit)
  target_link_libraries(${testName} PRIVATE gf_${lib} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${testName} PRIVATE
    GF_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GF_TEST_TMP="${CMAKE_BINARY_DIR}/testTmp")
  set_target_properties(${testName} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(${testName} DISCOVERY_TIMEOUT 60)
  # gtest_discover_tests applies only the first of several labels (CMake issue 17812):
  # label the discovered tests from an include file that ctest reads after discovery
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${testName}_labels.cmake
       "set_tests_properties(\${${testName}_TESTS} PROPERTIES LABELS \"quick;unit;${lib}\")\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/${testName}_labels.cmake)
endforeach()

add_subdirectory(cli)
gf_add_subdirectories(validation)
add_subdirectory(badInput)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME check-docs COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/checkDocs.py ${PROJECT_SOURCE_DIR})
set_tests_properties(check-docs PROPERTIES LABELS "quick;docs")
add_test(NAME check-layering COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/checkLayering.py ${PROJECT_SOURCE_DIR})
set_tests_properties(check-layering PROPERTIES LABELS "quick;docs")
