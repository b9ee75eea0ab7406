/*---------------------------------------------------------------------------*\
Description
    gf::haveAvx2(), gf::haveAvx2Fma(): whether the processor running the
    program has AVX2 (and FMA). The AVX2 paths of src/piv (correlation,
    peak search, spline resampling, median test) are compiled with target
    attributes and chosen at run time with these; the SSE2 or plain code runs
    otherwise (and always off x86-64).

Usage
    if (gf::haveAvx2()) x = rowAvx2(...);
\*---------------------------------------------------------------------------*/
#pragma once

namespace gf
{

inline bool haveAvx2()
{
#if defined(__x86_64__) && defined(__GNUC__)
    static const bool have = __builtin_cpu_supports("avx2");
    return have;
#else
    return false;
#endif
}

inline bool haveAvx2Fma()
{
#if defined(__x86_64__) && defined(__GNUC__)
    static const bool have = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    return have;
#else
    return false;
#endif
}

} // namespace gf
