# runs demChuteFoam: only with LAMMPS (GF_WITH_LAMMPS)
if(NOT TARGET demChuteFoam)
  return()
endif()
# Real-DEM hidden-effect studies of findMissingEffect (issue 8, cases/hiddenEffect):
#   hiddenEffectDem.ci    the CI cases, each made from the tiny DEM chain (~520 grains:
#                         demChuteFoam, renderSideViews, pivFoam SV1 SV2, granularProfiles) with
#                         another seed and particle draw and reduced to the two PIV profiles:
#                         PIV spatial averaging hidden (against the chain measured by DEM truth,
#                         candidates pivSpatialAveraging, rollingResistance, sidewallFriction):
#                         named, structured gap halved; and a null case (against the chain
#                         measured by PIV): none. 13 DEM runs, 5 of them with rendering and PIV.
#   hiddenEffectDem.full  the whole set of cases/hiddenEffect/Allrun, labelled long: side-wall
#                         friction and rolling resistance hidden give "ambiguous" (their
#                         signatures are parallel in this narrow chute), with the truth one of
#                         the pair.
# The model is sampled at a fixed time, 2.0 s after the tilt (model/system/demDict
# steadyState/earliestTime), where the tiny 30 deg flow has settled: the seed-to-seed spread
# is then small (modelNoise 2, cases/hiddenEffect/calibrateModelNoise). Sampled as soon as the
# steady test first passed (0.3-0.5 s, still accelerating), the measured seed 2003 flowed
# 20-35 % slower than the model seed 1001 and the PIV-averaging case came out "ambiguous";
# hiddenEffectDem.ci was labelled long from the wall fix (8ca157f) until then.
set(studyDir ${CMAKE_BINARY_DIR}/testTmp/validation/hiddenEffectDem)
add_test(NAME hiddenEffectDem.ci
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runStudies.sh ${PROJECT_SOURCE_DIR}/cases/hiddenEffect
          ${studyDir}/ci $<TARGET_FILE_DIR:findMissingEffect> ${PROJECT_SOURCE_DIR}
          -ci -- pivSpatialAveraging=pivSpatialAveraging none=none)
set_tests_properties(hiddenEffectDem.ci PROPERTIES LABELS "validation;dem;piv" TIMEOUT 2400)

# the null case alone (part of hiddenEffectDem.ci): the DEM chain measured by PIV against the
# same chain with another seed and particle draw must give "none"
add_test(NAME hiddenEffectDem.null
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runStudies.sh ${PROJECT_SOURCE_DIR}/cases/hiddenEffect
          ${studyDir}/null $<TARGET_FILE_DIR:findMissingEffect> ${PROJECT_SOURCE_DIR}
          none -- none=none)
set_tests_properties(hiddenEffectDem.null PROPERTIES LABELS "validation;dem;piv;long" TIMEOUT 2400)

add_test(NAME hiddenEffectDem.full
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runStudies.sh ${PROJECT_SOURCE_DIR}/cases/hiddenEffect
          ${studyDir}/full $<TARGET_FILE_DIR:findMissingEffect> ${PROJECT_SOURCE_DIR}
          -- sidewallFriction=ambiguous:sidewallFriction rollingResistance=ambiguous:rollingResistance
             pivSpatialAveraging=pivSpatialAveraging none=none)
set_tests_properties(hiddenEffectDem.full PROPERTIES LABELS "validation;dem;piv;long" TIMEOUT 14400)

# the friction pair with a designed second experiment (issue 15, item 5): each hidden friction
# measured in the 6 d43 chute and again 12 d43 wide, against modelTwoWidths (every trial runs
# both widths, each with two seeds). Measured 2026-12-18: still "ambiguous" with the truth one of
# the pair (signature cosines 0.974 and 0.976; the truth leads by Δχ² 13 and 21 of ~1,100): the
# narrow chute dominates the stacked signatures. 38 DEM runs; made piecewise (19:15-20:11 UTC with
# other jobs on the machine), not yet timed as one ctest run.
add_test(NAME hiddenEffectDem.twoWidths
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runStudies.sh ${PROJECT_SOURCE_DIR}/cases/hiddenEffect
          ${studyDir}/twoWidths $<TARGET_FILE_DIR:findMissingEffect> ${PROJECT_SOURCE_DIR}
          sidewallFrictionTwoWidths rollingResistanceTwoWidths
          -- sidewallFrictionTwoWidths=ambiguous:sidewallFriction
             rollingResistanceTwoWidths=ambiguous:rollingResistance)
set_tests_properties(hiddenEffectDem.twoWidths PROPERTIES LABELS "validation;dem;piv;long" TIMEOUT 7200)

# the friction pair with a designed second experiment of another depth (issue 15, item 5): each
# hidden friction measured in the 8 d43 deep flow and again 16 d43 deep (another seed), against
# modelTwoDepths (every trial runs both depths, one seed). The wall's drag grows with depth,
# rolling resistance's does not: in the deep flow μ_w + 0.04 slows the mean velocity by 74 %,
# μ_r + 0.04 by 43 % (single runs). Measured 2026-12-24: both named right, the truth leading by
# 19 and 8.8 standard deviations of the fits' residual χ² (decisiveLead 3; the signature
# cosines, 0.986 and 0.961, alone said "ambiguous"); 4 measured runs and 32 model runs, 59 min
# with another job on the machine (made in two passes, not yet timed as one ctest run).
add_test(NAME hiddenEffectDem.twoDepths
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runStudies.sh ${PROJECT_SOURCE_DIR}/cases/hiddenEffect
          ${studyDir}/twoDepths $<TARGET_FILE_DIR:findMissingEffect> ${PROJECT_SOURCE_DIR}
          sidewallFrictionTwoDepths rollingResistanceTwoDepths
          -- sidewallFrictionTwoDepths=sidewallFriction
             rollingResistanceTwoDepths=rollingResistance)
set_tests_properties(hiddenEffectDem.twoDepths PROPERTIES LABELS "validation;dem;piv;long" TIMEOUT 7200)
