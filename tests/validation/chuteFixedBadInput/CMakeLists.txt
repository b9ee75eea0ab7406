# runs demChuteFoam: only with LAMMPS (GF_WITH_LAMMPS)
if(NOT TARGET demChuteFoam)
  return()
endif()
# demChuteFoam rejects bad input before anything reaches LAMMPS: exit 1, a message naming the
# file and the keyword, nothing written.
set(src ${PROJECT_SOURCE_DIR}/cases/chuteFixed38)
set(tmp ${CMAKE_BINARY_DIR}/testTmp/validation/chuteFixedBadInput)
set(bin $<TARGET_FILE_DIR:demChuteFoam>)
set(script ${CMAKE_CURRENT_SOURCE_DIR}/badInput.sh)

add_test(NAME chuteFixedBadInput.fractions COMMAND ${script} ${src} ${tmp}/fractions ${bin}
  "constant/granularProperties.*volumeFractions.*sum to 0.8"
  constant/granularProperties psd/type histogram
  constant/granularProperties psd/diameters "(0.5 0.8 1.2) [mm]"
  constant/granularProperties psd/volumeFractions "(0.3 0.5)")
add_test(NAME chuteFixedBadInput.slope COMMAND ${script} ${src} ${tmp}/slope ${bin}
  "constant/chuteProperties.*slope 75 deg is outside \\(0, 60\\) deg"
  constant/chuteProperties slope "75 [deg]")
add_test(NAME chuteFixedBadInput.basePsd COMMAND ${script} ${src} ${tmp}/basePsd ${bin}
  "constant/chuteProperties.*substrate/psd.*larger than the domain"
  constant/chuteProperties substrate/psd/d43 "12 [mm]"
  constant/chuteProperties substrate/psd/d32 "11 [mm]")
add_test(NAME chuteFixedBadInput.frameRate COMMAND ${script} ${src} ${tmp}/frameRate ${bin}
  "system/demDict.*timeStep.*not a multiple"
  system/demDict timeStep "2.1e-6 [s]")
set_tests_properties(chuteFixedBadInput.fractions chuteFixedBadInput.slope
  chuteFixedBadInput.basePsd chuteFixedBadInput.frameRate
  PROPERTIES LABELS "validation;dem;quick" TIMEOUT 60)
