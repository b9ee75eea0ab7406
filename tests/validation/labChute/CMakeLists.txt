# cases/labChute, the tutorial for a user's own footage (issue 19), on lab-like footage that
# makeLabFootage makes from the CI copy of chuteFixed38 (its DEM truth, PIV and k are the answer):
#   labChute.run        Allrun on the video: calibrateCamera, pivFoam, granularProfiles (baseTop
#                       auto, Tcorrected), trackBoundary, plots
#   labChute.givenBase  the same PIV profiled with the DEM's baseTop (the clean render's bins)
#   labChute.check      lens (reprojection < 0.5 px, scale within 1 %), base within 0.5 d43, velocity
#                       within 3 % of the clean render's PIV in every bin below the surface layer,
#                       Tcorrected within 20 % of the DEM's T2D in >= 90 % of them
#   labChute.tiffs, labChute.multipage: the same Allrun on the 16-bit TIFFs and the multi-page
#                       TIFF give the video's profiles (checkLabChute.py same)
# Needs the DEM (chuteFixed38.run): only with LAMMPS.
if(NOT TARGET demChuteFoam)
  return()
endif()
set(source ${CMAKE_BINARY_DIR}/testTmp/validation/chuteFixed38)
set(root ${CMAKE_BINARY_DIR}/testTmp/validation/labChute)
set(run ${CMAKE_CURRENT_SOURCE_DIR}/runLabChute.sh)
set(check ${CMAKE_CURRENT_SOURCE_DIR}/checkLabChute.py)
set(bin $<TARGET_FILE_DIR:pivFoam>)

add_test(NAME labChute.run COMMAND ${run} ${PROJECT_SOURCE_DIR}/cases/labChute ${root}/video ${bin}
                                   ${PROJECT_SOURCE_DIR} ${source})
set_tests_properties(labChute.run PROPERTIES LABELS "validation;piv" TIMEOUT 600
  FIXTURES_REQUIRED chuteFixed38Run FIXTURES_SETUP labChuteRun)

add_test(NAME labChute.givenBase COMMAND sh -c "rm -rf '${root}/givenBase' && mkdir -p '${root}/givenBase/system' && \
for d in constant piv footage; do ln -s '${root}/video/'$d '${root}/givenBase/'$d || exit 1; done && \
base=$(python3 '${check}' truthBase '${root}/video' '${source}') && \
sed \"s|^baseTop .*|baseTop $base [m];|\" '${root}/video/system/postProcessDict' > '${root}/givenBase/system/postProcessDict' && \
'${bin}/granularProfiles' -case '${root}/givenBase' -source piv -view SV1")
set_tests_properties(labChute.givenBase PROPERTIES LABELS "validation;piv" TIMEOUT 300
  FIXTURES_REQUIRED "chuteFixed38Run;labChuteRun" FIXTURES_SETUP labChuteGivenBase)

add_test(NAME labChute.check COMMAND python3 ${check} check ${root}/video ${source} ${root}/givenBase)
set_tests_properties(labChute.check PROPERTIES LABELS "validation;piv" TIMEOUT 60
  FIXTURES_REQUIRED "chuteFixed38Run;labChuteRun;labChuteGivenBase")

foreach(kind tiffs multipage)
  add_test(NAME labChute.${kind} COMMAND sh -c "FOOTAGE_FROM='${root}/video' '${run}' '${PROJECT_SOURCE_DIR}/cases/labChute' \
'${root}/${kind}' '${bin}' '${PROJECT_SOURCE_DIR}' '${source}' -footage ${kind} && \
python3 '${check}' same '${root}/video' '${root}/${kind}'")
  set_tests_properties(labChute.${kind} PROPERTIES LABELS "validation;piv" TIMEOUT 600
    FIXTURES_REQUIRED "chuteFixed38Run;labChuteRun")
endforeach()
