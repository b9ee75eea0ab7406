/*---------------------------------------------------------------------------*\
Description
    The floor of any FFT-based PIV on one core: the bare FFTW single-precision
    transforms (2 real-to-complex + 1 complex-to-real per window, plans made
    once, FFTW_MEASURE; CPU time, best of 3) for the windows of the given passes on a W x H image
    with 50 % overlap, nothing else. Built and run by bench/piv/run.

Usage
    fftFloor 2048 1152 64 32 16 8     # prints seconds per pair
\*---------------------------------------------------------------------------*/
#include <fftw3.h>

#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <vector>

int main(int argc, char** argv)
{
    if (argc < 4) { std::fprintf(stderr, "Usage: fftFloor W H window...\n"); return 2; }
    const int width = std::atoi(argv[1]), height = std::atoi(argv[2]);
    double total = 0.0;
    for (int a = 3; a < argc; ++a)
    {
        const int N = std::atoi(argv[a]);
        const int step = N / 2;
        const long windows = static_cast<long>((width - N) / step + 1) * ((height - N) / step + 1);
        float* real = fftwf_alloc_real(N * N);
        float* back = fftwf_alloc_real(N * N);
        fftwf_complex* sa = fftwf_alloc_complex(N * (N / 2 + 1));
        fftwf_complex* sb = fftwf_alloc_complex(N * (N / 2 + 1));
        fftwf_plan f = fftwf_plan_dft_r2c_2d(N, N, real, sa, FFTW_MEASURE);
        fftwf_plan i = fftwf_plan_dft_c2r_2d(N, N, sa, back, FFTW_MEASURE);
        for (int k = 0; k < N * N; ++k) real[k] = static_cast<float>(k % 7);
        double best = 1e30;
        for (int repeat = 0; repeat < 3; ++repeat)
        {
            const std::clock_t t0 = std::clock();   // CPU time: the machine may be shared
            for (long w = 0; w < windows; ++w)
            {
                fftwf_execute_dft_r2c(f, real, sa);
                fftwf_execute_dft_r2c(f, real, sb);
                fftwf_execute_dft_c2r(i, sa, back);
            }
            const double s = static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
            if (s < best) best = s;
        }
        std::printf("window %3d: %7ld windows, %.4f s\n", N, windows, best);
        total += best;
        fftwf_destroy_plan(f);
        fftwf_destroy_plan(i);
        fftwf_free(real);
        fftwf_free(back);
        fftwf_free(sa);
        fftwf_free(sb);
    }
    std::printf("total %.4f s per pair\n", total);
    return 0;
}
