# Description: the tiny chute of the restart and parallel tests, sourced by resumeCase.sh and
#   parallelCase.sh: makeCase DIR [FILE ENTRY VALUE]... copies $src (constant/, system/) to DIR
#   and shrinks it (5 x 5 d43, 6 d43 deep, ~270 grains, restarts every 0.05 s, a loose
#   steady-state test on 0.05 s intervals so that it samples after ~0.2 s), then applies the
#   extra edits. Needs $src and gfDictionary on PATH.
makeCase()
{
    local dir=$1
    shift
    mkdir -p "$dir" && cp -r "$src/constant" "$src/system" "$dir"/ || exit 1
    local edits=(
        constant/chuteProperties sizes/small/length "5 [d43]"
        constant/chuteProperties sizes/small/width "5 [d43]"
        constant/chuteProperties sizes/small/depth "6 [d43]"
        system/controlDict endTime "1 [s]"
        system/controlDict sampleDuration "0.1 [s]"
        system/controlDict writeInterval "0 [s]"
        system/controlDict restartInterval "0.05 [s]"
        system/demDict settleTime "0.05 [s]"
        system/demDict steadyState/interval "0.05 [s]"
        system/demDict steadyState/tolerance 1
        system/demDict steadyState/stdTolerance 1
        system/demDict steadyState/heightTolerance 1
        system/demDict steadyState/trendTolerance 1
        "$@"
    )
    local i
    for ((i = 0; i < ${#edits[@]}; i += 3)); do
        (cd "$dir" && gfDictionary "${edits[i]}" -entry "${edits[i+1]}" -set "${edits[i+2]}") \
            > /dev/null || exit 1
    done
}

