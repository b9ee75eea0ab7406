"""bench/piv/bench.py: driven by bench/piv/run (see there). pivFoam and openpiv.windef
on the same images; CPU seconds per pair (time.process_time / child rusage, so that a
shared machine does not distort the comparison), RMS and bias of the vectors each code
keeps (pivFoam: flag 0; OpenPIV: not flagged by its validation) against the truth."""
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
    ap.add_argument("--images", type=int, default=3, help="images per case (pivFoam pairs = images-1)")
    args = ap.parse_args()
    make = os.path.join(args.bin, "makePivCase")
    piv = os.path.join(args.bin, "pivFoam")

    rows = []
    for passes in PASSES:
        floor = subprocess.run([os.path.join(args.out, "fftFloor"), str(W), str(H)] + [str(p) for p in passes],
                               capture_output=True, text=True, check=True).stdout
        floor_s = float(re.search(r"total ([0-9.]+)", floor).group(1))
        for name, extra, truth in CASES:
            case = os.path.join(args.out, "case_" + re.sub(r"[^a-z0-9]+", "_", name.lower()).strip("_")
                                + "_" + "_".join(map(str, passes)))
            subprocess.run(["rm", "-rf", case], check=True)
            subprocess.run([make, "make", case, "-width", str(W), "-height", str(H), "-images", str(args.images),
                            "-windows", " ".join(map(str, passes))] + extra, check=True, capture_output=True)
            c0 = child_cpu()
            log = subprocess.run([piv, "-case", case], capture_output=True, text=True, check=True).stdout
            total_cpu = (child_cpu() - c0) / (args.images - 1)
            chain_cpu = float(re.search(r"s correlation chain, ([0-9.]+) s CPU", log).group(1))
            check = subprocess.run([make, "check", case, "100", "100"], capture_output=True, text=True).stdout
            m = re.search(r"rms ([0-9.]+) px, bias u ([-0-9.]+) w ([-0-9.]+)", check)
            ours = (float(m.group(1)), float(m.group(2)), -float(m.group(3)))  # w up -> v down
            a = imread(os.path.join(case, "images/SV1/img_000000.png")).astype(np.float64)
            b = imread(os.path.join(case, "images/SV1/img_000001.png")).astype(np.float64)
            op = run_openpiv(a, b, passes, truth)
            rows.append((passes, name, chain_cpu, total_cpu, op[0], ours, op[1:4], floor_s, op[4]))
            print(f"{'/'.join(map(str, passes)):>11}  {name:34s} pivFoam {chain_cpu:6.3f} s "
                  f"(whole run {total_cpu:6.3f} s)  OpenPIV {op[0]:6.2f} s  ratio {op[0] / chain_cpu:5.1f}x  "
                  f"RMS {ours[0]:.4f} vs {op[1]:.4f} px  bias ({ours[1]:+.4f}, {ours[2]:+.4f}) vs "
                  f"({op[2]:+.4f}, {op[3]:+.4f}) px  FFT floor {floor_s:.3f} s", flush=True)

    print("\n| passes | case | pivFoam chain [s/pair] | pivFoam run [s/pair] | OpenPIV [s/pair] | speed-up "
          "| RMS pivFoam [px] | RMS OpenPIV [px] | bias pivFoam (u, v) [px] | bias OpenPIV (u, v) [px] "
          "| FFT floor [s] | chain / floor |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for passes, name, chain, total, opt, ours, op, floor_s, kept in rows:
        print(f"| {'/'.join(map(str, passes))} | {name} | {chain:.3f} | {total:.3f} | {opt:.2f} | "
              f"{opt / chain:.1f}x | {ours[0]:.4f} | {op[0]:.4f} | ({ours[1]:+.4f}, {ours[2]:+.4f}) | "
              f"({op[1]:+.4f}, {op[2]:+.4f}) | {floor_s:.3f} | {chain / floor_s:.1f} |")


if __name__ == "__main__":
    sys.exit(main())
