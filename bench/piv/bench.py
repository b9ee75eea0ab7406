"""bench/piv/bench.py: driven by bench/piv/run (see there). pivFoam and openpiv.windef
on the same images; CPU seconds per pair (time.process_time / child rusage, so that a
shared machine does not distort the comparison), RMS and bias of the vectors each code
keeps (pivFoam: flag 0; OpenPIV: not flagged by its validation) against the truth.

Per case, in this order: pivFoam on one thread (its whole process per pair, and the chain's
CPU seconds per pair from its log, the mean over the pairs, FFTW planning excluded as it is
made once per run), the chain alone (MultiPassPiv::process, `makePivCase time`: best of 5
on the first pair, as the floor is a best of 3), the FFT floor on one thread, the same two
on two threads, and OpenPIV (single-threaded; best of 2 runs). The goals (20x OpenPIV,
chain <= 2x floor) are judged on one thread, CPU time, best against best. The floor is the
faster of two ways of making each pass's transforms (fftFloor.cpp): the complex transforms
of two windows at a time that pivFoam makes, or the real r2c/c2r ones; the real-transform
floor alone is printed too, the floor of a PIV built on FFTW's real transforms."""
import argparse
import os
import re
import resource
import subprocess
import sys
import time

import numpy as np
from openpiv import windef, validation, filters
from openpiv.tools import imread

W, H = 2048, 1152
CASES = [
    # name, makePivCase arguments, truth(x, y) -> (u, v) in image coordinates (v down)
    ("uniform particles (3.3, 1.7) px", ["-flow", "uniform", "-u", "3.3", "-v", "1.7"],
     lambda x, y: (3.3 + 0 * x, 1.7 + 0 * y)),
    ("shear particles u = 8 z/H", ["-flow", "shear", "-u", "8", "-v", "0"],
     lambda x, y: (8.0 * (H - 1 - y) / H, 0 * y)),
    ("shear grain-like discs u = 8 z/H", ["-flow", "shear", "-u", "8", "-v", "0", "-kind", "discs"],
     lambda x, y: (8.0 * (H - 1 - y) / H, 0 * y)),
]
PASSES = [(64, 32, 16, 8), (64, 32, 16)]


def floor_seconds(out, passes, threads):
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    text = subprocess.run([os.path.join(out, "fftFloor"), str(W), str(H)] + [str(p) for p in passes],
                          capture_output=True, text=True, check=True, env=env).stdout
    m = re.search(r"total ([0-9.]+) s CPU, ([0-9.]+) s wall", text)
    real = re.search(r"real transforms only: ([0-9.]+) s CPU", text)
    return float(m.group(1)), float(m.group(2)), float(real.group(1))


def run_pivfoam(piv, case, threads, pairs):
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    c0 = child_cpu()
    log = subprocess.run([piv, "-case", case, "-overwrite"], capture_output=True, text=True, check=True,
                         env=env).stdout
    total_cpu = (child_cpu() - c0) / pairs
    m = re.search(r"\(([0-9.]+) s correlation chain, ([0-9.]+) s CPU\)", log)
    return float(m.group(2)), float(m.group(1)), total_cpu


def chain_best(make, case, threads):
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    text = subprocess.run([make, "time", case, "5"], capture_output=True, text=True, check=True, env=env).stdout
    m = re.search(r"best of 5 ([0-9.]+) s CPU, ([0-9.]+) s wall", text)
    return float(m.group(1)), float(m.group(2))


def child_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def errors(u, v, tu, tv, keep):
    du, dv = (u - tu)[keep], (v - tv)[keep]
    return float(np.sqrt(np.mean(du ** 2 + dv ** 2))), float(np.mean(du)), float(np.mean(dv))


def run_openpiv(a, b, passes, truth):
    s = windef.PIVSettings()
    s.windowsizes = tuple(passes)
    s.overlap = tuple(p // 2 for p in passes)
    s.num_iterations = len(passes)
    s.subpixel_method = "gaussian"
    s.deformation_method = "symmetric"
    s.interpolation_order = 3
    s.show_plot = False
    t0 = time.process_time()
    x, y, u, v, s2n = windef.first_pass(a, b, s)
    u = np.ma.array(u, mask=np.zeros_like(u, dtype=bool))
    v = np.ma.array(v, mask=np.zeros_like(v, dtype=bool))
    flags = validation.typical_validation(u, v, s2n, s)
    u, v = filters.replace_outliers(u, v, flags)
    for i in range(1, s.num_iterations):
        x, y, u, v, grid_mask, flags = windef.multipass_img_deform(a, b, i, x, y, u, v, s)
    seconds = time.process_time() - t0
    u = np.ma.filled(u, np.nan).astype(float)
    v = np.ma.filled(v, np.nan).astype(float)
    # OpenPIV's untransformed output (before tools.transform_coordinates): x, y window
    # centres in pixels from the top-left, v positive down (checked on a uniform shift)
    tu, tv = truth(x, y)
    keep = np.isfinite(u) & np.isfinite(v) & ~np.asarray(flags, dtype=bool)
    rms, bu, bv = errors(u, v, tu, tv, keep)
    return seconds, rms, bu, bv, keep.mean()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--images", type=int, default=5, help="images per case (pivFoam pairs = images-1)")
    args = ap.parse_args()
    make = os.path.join(args.bin, "makePivCase")
    piv = os.path.join(args.bin, "pivFoam")

    rows = []
    pairs = args.images - 1
    for passes in PASSES:
        for name, extra, truth in CASES:
            case = os.path.join(args.out, "case_" + re.sub(r"[^a-z0-9]+", "_", name.lower()).strip("_")
                                + "_" + "_".join(map(str, passes)))
            subprocess.run(["rm", "-rf", case], check=True)
            subprocess.run([make, "make", case, "-width", str(W), "-height", str(H), "-images", str(args.images),
                            "-windows", " ".join(map(str, passes))] + extra, check=True, capture_output=True)
            log1, _, total1 = run_pivfoam(piv, case, 1, pairs)
            chain1, _ = chain_best(make, case, 1)
            floor1, _, realFloor1 = floor_seconds(args.out, passes, 1)
            chain2cpu, chain2wall = chain_best(make, case, 2)
            floor2cpu, floor2wall, _ = floor_seconds(args.out, passes, 2)
            check = subprocess.run([make, "check", case, "100", "100"], capture_output=True, text=True).stdout
            m = re.search(r"rms ([0-9.]+) px, bias u ([-0-9.]+) w ([-0-9.]+)", check)
            ours = (float(m.group(1)), float(m.group(2)), -float(m.group(3)))  # w up -> v down
            a = imread(os.path.join(case, "images/SV1/img_000000.png")).astype(np.float64)
            b = imread(os.path.join(case, "images/SV1/img_000001.png")).astype(np.float64)
            op = min((run_openpiv(a, b, passes, truth) for _ in range(2)), key=lambda r: r[0])
            rows.append(dict(passes=passes, name=name, chain1=chain1, log1=log1, total1=total1, floor1=floor1, realFloor1=realFloor1,
                             chain2cpu=chain2cpu, chain2wall=chain2wall, floor2cpu=floor2cpu,
                             floor2wall=floor2wall, op=op[0], ours=ours, theirs=op[1:4]))
            print(f"{'/'.join(map(str, passes)):>11}  {name:34s} 1 thread: pivFoam {chain1:6.3f} s "
                  f"(log mean {log1:6.3f} s, whole run {total1:6.3f} s)  OpenPIV {op[0]:6.2f} s  ratio {op[0] / chain1:5.1f}x  "
                  f"floor {floor1:.3f} s ({chain1 / floor1:.2f}x)  |  2 threads: chain {chain2cpu:.3f} s CPU "
                  f"{chain2wall:.3f} s wall, floor {floor2cpu:.3f} s CPU {floor2wall:.3f} s wall  |  "
                  f"RMS {ours[0]:.4f} vs {op[1]:.4f} px  bias ({ours[1]:+.4f}, {ours[2]:+.4f}) vs "
                  f"({op[2]:+.4f}, {op[3]:+.4f}) px", flush=True)

    print("\nOne thread (CPU seconds per pair; the goals are judged here):\n")
    print("| passes | case | pivFoam chain [s] | chain, pivFoam log [s] | pivFoam run [s] | OpenPIV [s] | speed-up "
          "| FFT floor [s] | chain / floor | real-transform floor [s] | chain / real floor "
          "| RMS pivFoam [px] | RMS OpenPIV [px] | bias pivFoam (u, v) [px] | bias OpenPIV (u, v) [px] |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        ours, theirs = r["ours"], r["theirs"]
        print(f"| {'/'.join(map(str, r['passes']))} | {r['name']} | {r['chain1']:.3f} | {r['log1']:.3f} | "
              f"{r['total1']:.3f} | "
              f"{r['op']:.2f} | {r['op'] / r['chain1']:.1f}x | {r['floor1']:.3f} | {r['chain1'] / r['floor1']:.2f} | "
              f"{r['realFloor1']:.3f} | {r['chain1'] / r['realFloor1']:.2f} | {ours[0]:.4f} | {theirs[0]:.4f} | ({ours[1]:+.4f}, {ours[2]:+.4f}) | "
              f"({theirs[1]:+.4f}, {theirs[2]:+.4f}) |")
    print("\nTwo threads (pivFoam and the floor; OpenPIV stays on one):\n")
    print("| passes | case | chain CPU [s] | chain wall [s] | floor CPU [s] | floor wall [s] "
          "| chain / floor (CPU) | chain / floor (wall) | OpenPIV / chain wall |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {'/'.join(map(str, r['passes']))} | {r['name']} | {r['chain2cpu']:.3f} | {r['chain2wall']:.3f} | "
              f"{r['floor2cpu']:.3f} | {r['floor2wall']:.3f} | {r['chain2cpu'] / r['floor2cpu']:.2f} | "
              f"{r['chain2wall'] / r['floor2wall']:.2f} | {r['op'] / r['chain2wall']:.1f}x |")


if __name__ == "__main__":
    sys.exit(main())
