# Helper functions shared by every CMakeLists.txt of the project.
#
#   gf_add_subdirectories(dir)    add every dir/<name>/ that holds a CMakeLists.txt, sorted
#   gf_add_library(name [DEPS targets...])
#                                 library gf_<name> from src/<name>/*.cpp, public include of src/
#   gf_add_executable(name [DEPS targets...])
#                                 executable <name> from the current folder's *.cpp, into build/bin

set(GF_WARNINGS -Wall -Wextra -Wno-unused-parameter)

function(gf_add_subdirectories dir)
  file(GLOB children RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/${dir} ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*)
  list(SORT children)
  foreach(child ${children})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/${child}/CMakeLists.txt)
      add_subdirectory(${dir}/${child})
    endif()
  endforeach()
endfunction()

function(gf_add_library name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  add_library(gf_${name} STATIC ${sources})
  target_include_directories(gf_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(gf_${name} PRIVATE ${GF_WARNINGS})
  set_target_properties(gf_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_link_libraries(gf_${name} PUBLIC ${ARG_DEPS})
endfunction()

function(gf_add_executable name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  add_executable(${name} ${sources})
  target_compile_options(${name} PRIVATE ${GF_WARNINGS})
  target_link_libraries(${name} PRIVATE gf_caseTree ${ARG_DEPS})
  install(TARGETS ${name} RUNTIME DESTINATION bin)
  set_property(GLOBAL APPEND PROPERTY GF_EXECUTABLES ${name})
endfunction()
