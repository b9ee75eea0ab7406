/*---------------------------------------------------------------------------*\
Description
    The floor of any FFT-based PIV: the bare FFTW single-precision transforms
    the chain makes, nothing else: per window and pass, a real-to-complex
    transform of the window of A and of B and one complex-to-real inverse,
    the sizes of the given passes on a W x H image with 50 % overlap, plans
    made once (FFTW_MEASURE, as pivFoam; not timed), each thread with its own
    plans and buffers, the windows split between the threads as pivFoam
    splits them (OpenMP, static). Best of 3; prints CPU seconds (all threads)
    and wall seconds. Built and run by bench/piv/run.

    The transforms read an input that stays in the cache, which is the best
    case: pivFoam has to bring its windows from the images.

    Two ways of making the transforms are timed per window size, and the
    faster is the floor of that pass: the real ones above (two r2c and one
    c2r per window) and the complex ones pivFoam makes
    (FftCorrelator::correlateRawPair: per two windows, one complex transform
    of a + i b for each and one complex inverse of both products), which
    FFTW vectorises better.

    8 px windows: pivFoam correlates them directly (AVX2) instead of through
    the transforms, as that is faster; the floor of that pass is then the
    bare direct correlation (the 512 multiply-adds of the 64 lags, input in
    the cache, no means or energies), when it is faster than the transforms
    on this processor. Both are printed.

Usage
    fftFloor 2048 1152 64 32 16 8              # OMP_NUM_THREADS threads
\*---------------------------------------------------------------------------*/
#include <fftw3.h>
#include <immintrin.h>
#include <omp.h>

#include <cstdio>
#include <algorithm>
#include <cstdlib>
#include <ctime>
#include <vector>

//- The arithmetic of pivFoam's 8 x 8 direct circular correlation
//  (src/piv/FftAvx2Kernels.cpp, lags8 of directCircular8) without its
//  preparation: the rows of B (read from the cache) rotated in registers per
//  column offset, 512 multiply-adds
__attribute__((target("avx2,fma")))
void direct8(const float* ca, const float (*cb)[8], float* plane)
{
    __m256 rb[8];
    for (int y = 0; y < 8; ++y) rb[y] = _mm256_load_ps(cb[y]);
    const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    const __m256i seven = _mm256_set1_epi32(7);
    __m256 r[8];
    for (int sy = 0; sy < 8; ++sy) r[sy] = _mm256_setzero_ps();
    for (int x = 0; x < 8; ++x)
    {
        const __m256i idx = _mm256_and_si256(_mm256_add_epi32(lane, _mm256_set1_epi32(x)), seven);
        __m256 rot[8];
        for (int y = 0; y < 8; ++y) rot[y] = _mm256_permutevar8x32_ps(rb[y], idx);
        for (int y = 0; y < 8; ++y)
        {
            const __m256 va = _mm256_broadcast_ss(ca + 8 * y + x);
            for (int sy = 0; sy < 8; ++sy) r[sy] = _mm256_fmadd_ps(va, rot[(y + sy) & 7], r[sy]);
        }
    }
    for (int sy = 0; sy < 8; ++sy)
        _mm256_storeu_ps(plane + 8 * ((sy + 4) & 7), _mm256_permute2f128_ps(r[sy], r[sy], 1));
}

//- Best of 3, CPU and wall seconds, of run() (CPU time: the machine may be shared)
template<class Run>
void bestOf3(Run run, double& bestCpu, double& bestWall)
{
    bestCpu = bestWall = 1e30;
    for (int repeat = 0; repeat < 3; ++repeat)
    {
        const std::clock_t c0 = std::clock();
        const double w0 = omp_get_wtime();
        run();
        const double wall = omp_get_wtime() - w0;
        const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
        if (cpu < bestCpu) bestCpu = cpu;
        if (wall < bestWall) bestWall = wall;
    }
}

//- body(thread, window) for windows 0 .. count-1, split between the threads as pivFoam splits them
template<class Body>
void forWindows(long count, Body body)
{
    #pragma omp parallel
    {
        const int t = omp_get_thread_num();
        #pragma omp for schedule(static)
        for (long w = 0; w < count; ++w) body(t, w);
    }
}

//- Best of 3, CPU and wall seconds, of the direct 8 x 8 correlation of `windows` windows
void timeDirect8(long windows, double& bestCpu, double& bestWall)
{
    bestOf3([&]
    {
        #pragma omp parallel
        {
            alignas(32) float ca[64], cb[8][8], plane[64];
            for (int k = 0; k < 64; ++k) ca[k] = static_cast<float>(k % 7) - 3.0f;
            for (int y = 0; y < 8; ++y)
                for (int x = 0; x < 8; ++x) cb[y][x] = static_cast<float>((y * 8 + x) % 5) - 2.0f;
            float sink = 0.0f;
            #pragma omp for schedule(static)
            for (long w = 0; w < windows; ++w)
            {
                direct8(ca, cb, plane);
                sink += plane[w & 63];
                ca[w & 63] += 1e-7f;   // keep the compiler from hoisting the work
            }
            if (sink == 12345.0f) std::printf(" ");
        }
    }, bestCpu, bestWall);
}

//- Best of 3, CPU and wall seconds, of the complex transforms of `windows`
//  N x N windows taken two at a time: a forward transform per window (of
//  a + i b) and one inverse per two (of P0 + i P1), each thread its own plans
void timePairs(int N, long windows, double& bestCpu, double& bestWall)
{
    const int threads = omp_get_max_threads();
    std::vector<fftwf_complex*> in(threads), spec(threads), out(threads);
    std::vector<fftwf_plan> forward(threads), inverse(threads);
    for (int t = 0; t < threads; ++t)
    {
        in[t] = fftwf_alloc_complex(N * N);
        spec[t] = fftwf_alloc_complex(N * N);
        out[t] = fftwf_alloc_complex(N * N);
        forward[t] = fftwf_plan_dft_2d(N, N, in[t], spec[t], FFTW_FORWARD, FFTW_MEASURE);
        inverse[t] = fftwf_plan_dft_2d(N, N, spec[t], out[t], FFTW_BACKWARD, FFTW_MEASURE);
        for (int k = 0; k < N * N; ++k) in[t][k][0] = in[t][k][1] = static_cast<float>(k % 7);
    }
    const long pairs = (windows + 1) / 2;
    bestOf3([&]
    {
        forWindows(pairs, [&](int t, long)
        {
            fftwf_execute_dft(forward[t], in[t], spec[t]);
            fftwf_execute_dft(forward[t], in[t], spec[t]);
            fftwf_execute_dft(inverse[t], spec[t], out[t]);
        });
    }, bestCpu, bestWall);
    for (int t = 0; t < threads; ++t)
    {
        fftwf_destroy_plan(forward[t]);
        fftwf_destroy_plan(inverse[t]);
        fftwf_free(in[t]);
        fftwf_free(spec[t]);
        fftwf_free(out[t]);
    }
}

int main(int argc, char** argv)
{
    if (argc < 4) { std::fprintf(stderr, "Usage: fftFloor W H window...\n"); return 2; }
    const int width = std::atoi(argv[1]), height = std::atoi(argv[2]);
    double totalCpu = 0.0, totalWall = 0.0;
    double realCpu = 0.0;   // the real transforms alone (r2c/c2r; direct 8 px when faster)
    for (int a = 3; a < argc; ++a)
    {
        const int N = std::atoi(argv[a]);
        const int step = N / 2;
        const long windows = static_cast<long>((width - N) / step + 1) * ((height - N) / step + 1);
        const int threads = omp_get_max_threads();
        std::vector<float*> real(threads), back(threads);
        std::vector<fftwf_complex*> sa(threads), sb(threads);
        std::vector<fftwf_plan> forward(threads), inverse(threads);
        for (int t = 0; t < threads; ++t)
        {
            real[t] = fftwf_alloc_real(N * N);
            back[t] = fftwf_alloc_real(N * N);
            sa[t] = fftwf_alloc_complex(N * (N / 2 + 1));
            sb[t] = fftwf_alloc_complex(N * (N / 2 + 1));
            forward[t] = fftwf_plan_dft_r2c_2d(N, N, real[t], sa[t], FFTW_MEASURE);
            inverse[t] = fftwf_plan_dft_c2r_2d(N, N, sa[t], back[t], FFTW_MEASURE);
            for (int k = 0; k < N * N; ++k) real[t][k] = static_cast<float>(k % 7);
        }
        double bestCpu, bestWall;
        bestOf3([&]
        {
            forWindows(windows, [&](int t, long)
            {
                fftwf_execute_dft_r2c(forward[t], real[t], sa[t]);
                fftwf_execute_dft_r2c(forward[t], real[t], sb[t]);
                fftwf_execute_dft_c2r(inverse[t], sa[t], back[t]);
            });
        }, bestCpu, bestWall);
        std::printf("window %3d: %7ld windows, %.4f s CPU, %.4f s wall (real transforms)\n", N, windows,
                    bestCpu, bestWall);
        double windowRealCpu = bestCpu;
        {
            double pairCpu, pairWall;
            timePairs(N, windows, pairCpu, pairWall);
            std::printf("window %3d: %7ld windows, %.4f s CPU, %.4f s wall (complex, two windows at a time)%s\n",
                        N, windows, pairCpu, pairWall, pairCpu < bestCpu ? " (faster)" : "");
            if (pairCpu < bestCpu)
            {
                bestCpu = pairCpu;
                bestWall = pairWall;
            }
        }
        if (N == 8 && __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
        {
            double directCpu, directWall;
            timeDirect8(windows, directCpu, directWall);
            std::printf("window   8 direct: %7ld windows, %.4f s CPU, %.4f s wall%s\n", windows, directCpu,
                        directWall, directCpu < bestCpu ? " (faster: the floor of this pass)" : "");
            if (directCpu < bestCpu)
            {
                bestCpu = directCpu;
                bestWall = directWall;
            }
            windowRealCpu = std::min(windowRealCpu, directCpu);
        }
        realCpu += windowRealCpu;
        totalCpu += bestCpu;
        totalWall += bestWall;
        for (int t = 0; t < threads; ++t)
        {
            fftwf_destroy_plan(forward[t]);
            fftwf_destroy_plan(inverse[t]);
            fftwf_free(real[t]);
            fftwf_free(back[t]);
            fftwf_free(sa[t]);
            fftwf_free(sb[t]);
        }
    }
    std::printf("real transforms only: %.4f s CPU per pair\n", realCpu);
    std::printf("total %.4f s CPU, %.4f s wall per pair (%d threads)\n", totalCpu, totalWall, omp_get_max_threads());
    return 0;
}
