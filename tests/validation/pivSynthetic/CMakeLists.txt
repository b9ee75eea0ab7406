# pivFoam on synthetic cases with a known displacement (makePivCase writes them and checks
# the output): uniform sub-pixel shift, linear shear, a texture-free band above a "free
# surface" that the dynamic mask must blank, resume, and the bad-input messages.
add_executable(makePivCase makePivCase.cpp)
target_link_libraries(makePivCase PRIVATE gf_piv gf_caseTree)
target_compile_options(makePivCase PRIVATE ${GF_WARNINGS})

set(root ${CMAKE_BINARY_DIR}/testTmp/pivSynthetic)
set(labels "validation;piv;quick")

# name: make args, then pivFoam, then check limits
function(gf_piv_case name maxRms maxBias)
  set(dir ${root}/${name})
  string(JOIN " " makeArgs ${ARGN})
  add_test(NAME pivSynthetic.${name}.make
    COMMAND sh -c "rm -rf '${dir}' && '$<TARGET_FILE:makePivCase>' make '${dir}' ${makeArgs}")
  set_tests_properties(pivSynthetic.${name}.make PROPERTIES LABELS "${labels}" TIMEOUT 120
    FIXTURES_SETUP pivSynthetic.${name}.case)
  add_test(NAME pivSynthetic.${name}.run COMMAND pivFoam -case ${dir})
  set_tests_properties(pivSynthetic.${name}.run PROPERTIES LABELS "${labels}" TIMEOUT 120
    FIXTURES_REQUIRED pivSynthetic.${name}.case FIXTURES_SETUP pivSynthetic.${name}.output)
  add_test(NAME pivSynthetic.${name}.check COMMAND makePivCase check ${dir} ${maxRms} ${maxBias})
  set_tests_properties(pivSynthetic.${name}.check PROPERTIES LABELS "${labels}" TIMEOUT 60
    FIXTURES_REQUIRED pivSynthetic.${name}.output)
endfunction()

# issue 5: uniform (3.3, 1.7) px, 3 passes down to 16 px: |bias| <= 0.01, RMS <= 0.03
gf_piv_case(uniform 0.03 0.01 -flow uniform -u 3.3 -v 1.7 -windows "'64 32 16'" -images 3)
# linear shear u = 8 px z/H, 64/32/16/8 (OpenPIV measured 0.10 px on particle images)
gf_piv_case(shear 0.10 0.02 -flow shear -u 8 -windows "'64 32 16 8'" -images 2)
# grain-like discs (20 px, shaded) with empty space above a free surface: masked, never
# valid there; discs are harder than particles (OpenPIV measured 0.16 px RMS on them)
gf_piv_case(surface 0.16 0.09 -kind discs -flow uniform -u 2.4 -v -0.6 -surface 64
            -windows "'64 32 16'" -images 2 -height 256)

# resume: a second run computes nothing
add_test(NAME pivSynthetic.resume COMMAND pivFoam -case ${root}/uniform)
set_tests_properties(pivSynthetic.resume PROPERTIES LABELS "${labels}" TIMEOUT 60
  FIXTURES_REQUIRED pivSynthetic.uniform.output PASS_REGULAR_EXPRESSION "0 computed, 2 already done")

# two ranks split the pairs (launcher environment as mpirun sets it; no MPI needed), and each
# writes the complete piv.pvd once the other's pairs exist
set(ranksDir ${root}/ranks)
add_test(NAME pivSynthetic.ranks
  COMMAND sh -c "rm -rf '${ranksDir}' && '$<TARGET_FILE:makePivCase>' make '${ranksDir}' -flow uniform -u 1.5 -v 0.5 -windows '32 16' -images 5 -width 128 -height 96 >/dev/null && \
(OMPI_COMM_WORLD_RANK=1 OMPI_COMM_WORLD_SIZE=2 '$<TARGET_FILE:pivFoam>' -case '${ranksDir}' -parallel > '${ranksDir}/log.rank1' 2>&1 &) && \
OMPI_COMM_WORLD_RANK=0 OMPI_COMM_WORLD_SIZE=2 '$<TARGET_FILE:pivFoam>' -case '${ranksDir}' -parallel && sleep 1 && \
grep -q '2 pairs (2 computed' '${ranksDir}/log.rank1' && [ $(grep -c DataSet '${ranksDir}/piv/SV1/piv.pvd') -eq 4 ] && \
'$<TARGET_FILE:makePivCase>' check '${ranksDir}' 0.05 0.02")
set_tests_properties(pivSynthetic.ranks PROPERTIES LABELS "${labels}" TIMEOUT 120)

# pairing and frame range: 5 images give 4 time-resolved pairs, 2 pairwise (0-1, 2-3), and
# -start 1 -end 3 gives (1-2, 2-3), written as 000001.vti and 000002.vti
set(rangeDir ${root}/range)
add_test(NAME pivSynthetic.range
  COMMAND sh -c "rm -rf '${rangeDir}' && '$<TARGET_FILE:makePivCase>' make '${rangeDir}' -flow uniform -u 1 -v 0 -windows '32' -images 5 -width 96 -height 64 >/dev/null && \
'$<TARGET_FILE:pivFoam>' -case '${rangeDir}' -pairing pairwise | grep -q '2 pairs (2 computed' && ls '${rangeDir}/piv/SV1' | tr '\\n' ' ' | grep -q '^000000.vti 000002.vti piv.pvd' && \
rm -rf '${rangeDir}/piv' && '$<TARGET_FILE:pivFoam>' -case '${rangeDir}' -start 1 -end 3 | grep -q '2 pairs (2 computed' && \
ls '${rangeDir}/piv/SV1' | tr '\\n' ' ' | grep -q '^000001.vti 000002.vti piv.pvd' && \
rm -rf '${rangeDir}/piv' && '$<TARGET_FILE:pivFoam>' -case '${rangeDir}' -stride 2 | grep -q '2 pairs (2 computed' && \
ls '${rangeDir}/piv/SV1' | tr '\\n' ' ' | grep -q '^000000.vti 000002.vti piv.pvd'")
set_tests_properties(pivSynthetic.range PROPERTIES LABELS "${labels}" TIMEOUT 60)

# issue 17: a run over part of the range keeps every field of the folder in piv.pvd; a start
# after the end or a stride below 1 is an error naming the option (or pivDict line) and changes nothing
add_test(NAME pivSynthetic.partialRange
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/partialRange.sh $<TARGET_FILE:makePivCase> $<TARGET_FILE:pivFoam> ${root}/partialRange)
set_tests_properties(pivSynthetic.partialRange PROPERTIES LABELS "${labels}" TIMEOUT 120)

# issue 17 (bad-input corpus): pivDict, the image size, times.dat and the frame range are checked
# before a pair is skipped or computed and before anything is written, also when every pair is
# done; one line naming file, line and keyword (or the option), exit 1, every file unchanged
foreach(scenario unknownUnit windowMm threshold emptyRange timesDecreasing missingImage windowLarger doneSummary)
  add_test(NAME pivSynthetic.inputsCheckedFirst.${scenario}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/inputsCheckedFirst.sh $<TARGET_FILE:makePivCase> $<TARGET_FILE:pivFoam>
            ${root}/inputsCheckedFirst ${scenario})
  set_tests_properties(pivSynthetic.inputsCheckedFirst.${scenario} PROPERTIES LABELS "${labels}" TIMEOUT 120)
endforeach()

# issue 17: a run killed during a write leaves a hidden temporary; the next run removes it (its
# process no longer runs) and says so, and keeps a temporary of a process that still runs
add_test(NAME pivSynthetic.staleTemporary
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/staleTemporary.sh $<TARGET_FILE:pivFoam> ${root}/uniform ${root}/staleTemporary)
set_tests_properties(pivSynthetic.staleTemporary PROPERTIES LABELS "${labels}" TIMEOUT 60
  FIXTURES_REQUIRED pivSynthetic.uniform.output)

# issue 17: the same images give the same bytes twice (FFTW plans that do not depend on timing)
add_test(NAME pivSynthetic.reproducible
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/reproducible.sh $<TARGET_FILE:makePivCase> $<TARGET_FILE:pivFoam> ${root}/reproducible)
set_tests_properties(pivSynthetic.reproducible PROPERTIES LABELS "${labels}" TIMEOUT 120)

# issue 17: one run per case at a time (a lock naming pid and host); a killed run's lock is taken over
add_test(NAME pivSynthetic.concurrentRuns
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/concurrentRuns.sh $<TARGET_FILE:makePivCase> $<TARGET_FILE:pivFoam> ${root}/concurrentRuns)
set_tests_properties(pivSynthetic.concurrentRuns PROPERTIES LABELS "${labels}" TIMEOUT 180)

# issue 17: blank images gave 0 % valid vectors, exit 0 and no word; now a warning with the shares
# (exit 0), none with minValidFraction 0, and a share outside [0, 1] is an error at its line
set(blankDir ${root}/blank)
add_test(NAME pivSynthetic.blankImages
  COMMAND sh -c "rm -rf '${blankDir}' && '$<TARGET_FILE:makePivCase>' make '${blankDir}' -surface 192 -images 3 >/dev/null && \
out=$('$<TARGET_FILE:pivFoam>' -case '${blankDir}' 2>&1) && echo \"$out\" && \
echo \"$out\" | grep -q 'pivFoam: warning: view SV1: 2 of 2 pairs have fewer than 50 % valid vectors (pivDict validation/minValidFraction), 0 % on average, 0 % in 000000.vti' && \
echo 'validation { minValidFraction 0; }' >> '${blankDir}/system/pivDict' && \
out=$('$<TARGET_FILE:pivFoam>' -case '${blankDir}' -overwrite 2>&1) && ! echo \"$out\" | grep -q 'valid vectors' && \
sed -i 's/minValidFraction 0;/minValidFraction 1.5;/' '${blankDir}/system/pivDict' && \
'${PROJECT_SOURCE_DIR}/tests/cli/expectError.sh' 'pivDict at line [0-9]+: .minValidFraction. = 1.5 is outside .0, 1.$' '$<TARGET_FILE:pivFoam>' -case '${blankDir}'")
set_tests_properties(pivSynthetic.blankImages PROPERTIES LABELS "${labels}" TIMEOUT 60)

# warnings of paper section 2.4: first window below 4 d43, and below 4x the largest displacement
add_test(NAME pivSynthetic.warnD43
  COMMAND sh -c "rm -rf '${root}/warnD43' && cp -r '${root}/uniform' '${root}/warnD43' && rm -rf '${root}/warnD43/piv' && \
echo 'd43 1 [mm];' >> '${root}/warnD43/system/pivDict' && '$<TARGET_FILE:pivFoam>' -case '${root}/warnD43' 2>&1")
set_tests_properties(pivSynthetic.warnD43 PROPERTIES LABELS "${labels}" TIMEOUT 60
  FIXTURES_REQUIRED pivSynthetic.uniform.case
  PASS_REGULAR_EXPRESSION "first window 64 px = 2.56 d43 is below the 4 d43")
add_test(NAME pivSynthetic.warnDisplacement
  COMMAND sh -c "rm -rf '${root}/warnDisp' && '$<TARGET_FILE:makePivCase>' make '${root}/warnDisp' -flow uniform -u 6 -v 0 -windows 16 -images 2 -width 96 -height 96 >/dev/null && \
'$<TARGET_FILE:pivFoam>' -case '${root}/warnDisp' 2>&1")
set_tests_properties(pivSynthetic.warnDisplacement PROPERTIES LABELS "${labels}" TIMEOUT 60
  PASS_REGULAR_EXPRESSION "first window 16 px is below 4x the largest displacement")

# calibrateCamera on synthetic chessboards (k1 = -0.25), then pivFoam undistorts the frames of
# a 640x480 case with the stored lens model
set(lensDir ${root}/lens)
add_test(NAME pivSynthetic.lens.calibrate
  COMMAND sh -c "rm -rf '${lensDir}' && '$<TARGET_FILE:makePivCase>' make '${lensDir}' -flow uniform -u 2 -v 1 -windows '64 32' -images 2 -width 640 -height 480 >/dev/null && \
'$<TARGET_FILE:makePivCase>' chessboards '${lensDir}' && \
out=$('$<TARGET_FILE:calibrateCamera>' -case '${lensDir}' -images calibration -corners 10x7 -pitch 0.02) && echo \"$out\" && \
echo \"$out\" | grep -Eq '5 of 5 images used; reprojection error 0[.][0-4]' && \
grep -q 'cameraMatrix' '${lensDir}/constant/cameraProperties' && grep -q 'frameRate' '${lensDir}/constant/cameraProperties'")
set_tests_properties(pivSynthetic.lens.calibrate PROPERTIES LABELS "${labels}" TIMEOUT 120
  FIXTURES_SETUP pivSynthetic.lens.case)
add_test(NAME pivSynthetic.lens.piv
  COMMAND sh -c "out=$('$<TARGET_FILE:pivFoam>' -case '${lensDir}') && echo \"$out\" && echo \"$out\" | grep -q 'undistorted with the lens model'")
set_tests_properties(pivSynthetic.lens.piv PROPERTIES LABELS "${labels}" TIMEOUT 120
  FIXTURES_REQUIRED pivSynthetic.lens.case)

# Bad input: exit non-zero with a message that says why (and names the file).
function(gf_piv_expect_error name setup regex)
  set(dir ${root}/bad_${name})
  add_test(NAME pivSynthetic.bad.${name}
    COMMAND sh -c "rm -rf '${dir}' && cp -r '${root}/uniform' '${dir}' && rm -rf '${dir}/piv' && cd '${dir}' && ${setup} && \
out=$('$<TARGET_FILE:pivFoam>' -case '${dir}' 2>&1); rc=$?; echo \"$out\"; [ $rc -eq 1 ] && echo \"$out\" | grep -Eq -e '${regex}' && ! echo \"$out\" | grep -q libpng")
  set_tests_properties(pivSynthetic.bad.${name} PROPERTIES LABELS "${labels}" TIMEOUT 60
    FIXTURES_REQUIRED pivSynthetic.uniform.case)
endfunction()

gf_piv_expect_error(truncated "head -c 300 images/SV1/img_000001.png > t && mv t images/SV1/img_000001.png"
  "img_000001.png: truncated PNG: chunk")   # one line: libpng's own is not printed
gf_piv_expect_error(unreadable "echo garbage > images/SV1/img_000002.png" "img_000002.png")
gf_piv_expect_error(sizes "'$<TARGET_FILE:makePivCase>' make other -width 128 -images 2 >/dev/null && cp other/images/SV1/img_000001.png images/SV1/img_000001.png"
  "img_000001.png.*128x192 px in a sequence of 256x192")
gf_piv_expect_error(windowTooLarge "sed -i 's/(64 32 16)/(512 32 16)/' system/pivDict"
  "pivDict at line [0-9]+: keyword .windowSizes.: window size 512 px is larger than the image")
gf_piv_expect_error(passesGrow "sed -i 's/(64 32 16)/(32 64 16)/' system/pivDict"
  "pivDict.*pass list grows")
# issue 17: unknown, misplaced and odd entries are errors naming file, line and keyword (they
# were ignored or rounded), and each settings error names its own keyword and line
gf_piv_expect_error(unknownKeyword "sed -i 's/windowSizes/windowSize/' system/pivDict"
  "pivDict at line [0-9]+: unknown keyword .windowSize. in dictionary .pivDict. [(]did you mean .windowSizes.[?][)]")
gf_piv_expect_error(misplacedKeyword "echo 'interpolation bicubic;' >> system/pivDict"
  "pivDict at line [0-9]+: unknown keyword .interpolation. .*did you mean .deformation/interpolation.")
gf_piv_expect_error(fooBar "echo 'fooBar 3;' >> system/pivDict"
  "pivDict at line [0-9]+: unknown keyword .fooBar. in dictionary .pivDict. [(]known: ")
gf_piv_expect_error(oddWindow "sed -i 's/(64 32 16)/(64 33 16)/' system/pivDict"
  "pivDict at line [0-9]+: keyword .windowSizes.: the window of pass 2, 33 px, is not an even number of pixels")
gf_piv_expect_error(overlapLine "sed -i 's/^overlap 0.5;/overlap 1e308;/' system/pivDict && echo 'subPixel centroid;' >> system/pivDict"
  "pivDict at line 10: .*.overlap. = 1e[+]308 is outside [[]0, 1[)]$")
gf_piv_expect_error(windowUnits "sed -i 's/(64 32 16) \\[px\\]/(4 2 1) [d43]/' system/pivDict"
  "need d43")

# quarterRule adapt (paper section 2.4): 8.6 px per frame with a 24 px first window; pivFoam
# measures the displacement on probe pairs and runs with the smallest even window >= 4x it
# (36 px), without the quarter-rule warning, and recovers the shift; a displacement that
# needs a window larger than the images is an error naming pivDict and quarterRule
set(quarterDir ${root}/quarterRule)
add_test(NAME pivSynthetic.quarterRule
  COMMAND sh -c "rm -rf '${quarterDir}' && '$<TARGET_FILE:makePivCase>' make '${quarterDir}' -flow uniform -u 8.6 -v 0 -windows '24 16' -images 3 -width 160 -height 96 >/dev/null && \
echo 'quarterRule adapt;' >> '${quarterDir}/system/pivDict' && \
out=$('$<TARGET_FILE:pivFoam>' -case '${quarterDir}' 2>&1) && echo \"$out\" && \
echo \"$out\" | grep -q 'first window 24 -> 36 px' && echo \"$out\" | grep -q 'windows 36/16 px' && \
! echo \"$out\" | grep -q 'below 4x' && '$<TARGET_FILE:makePivCase>' check '${quarterDir}' 0.05 0.02")
set_tests_properties(pivSynthetic.quarterRule PROPERTIES LABELS "${labels}" TIMEOUT 60)
set(quarterBig ${root}/quarterRuleTooLarge)
add_test(NAME pivSynthetic.bad.quarterRuleTooLarge
  COMMAND sh -c "rm -rf '${quarterBig}' && '$<TARGET_FILE:makePivCase>' make '${quarterBig}' -flow uniform -u 20 -v 0 -windows '48' -images 2 -width 64 -height 64 >/dev/null && \
echo 'quarterRule adapt;' >> '${quarterBig}/system/pivDict' && \
out=$('$<TARGET_FILE:pivFoam>' -case '${quarterBig}' 2>&1); rc=$?; echo \"$out\"; [ $rc -eq 1 ] && \
echo \"$out\" | grep -q 'pivDict.*quarterRule' && echo \"$out\" | grep -Eq 'needs a first window of 8[02] px'")
set_tests_properties(pivSynthetic.bad.quarterRuleTooLarge PROPERTIES LABELS "${labels}" TIMEOUT 60)
gf_piv_expect_error(quarterRuleValue "echo 'quarterRule always;' >> system/pivDict"
  "pivDict.*quarterRule.*(warn|adapt)")

# issue 18 item 1: one view resolver: a pixel size given for the view only (footage without
# viewInfo) gives the same m/s in pivFoam, granularProfiles and trackBoundary
add_test(NAME pivSynthetic.perViewPixelSize
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/perViewPixelSize.sh $<TARGET_FILE:makePivCase> ${CMAKE_BINARY_DIR}/bin ${root}/perViewPixelSize)
set_tests_properties(pivSynthetic.perViewPixelSize PROPERTIES LABELS "${labels}" TIMEOUT 120)
