#!/usr/bin/env python3
# Description: Bagnold fit of a scan profile (prof_<slope>.dat of solverSteps.in), the same fit
#   as tests/validation/chuteFixed38/checkChuteFlow: 1 d43 bins above baseTop, flow height = top
#   of the bins with solid fraction >= 0.25 of the largest, v = A [h^1.5 - (h - z)^1.5] fitted
#   through the origin for h in [0.6, 1.4] x flow height, R^2 about the mean.
# Usage: bagnoldFit.py [-baseTop 0.000778720853] prof_38.dat [...]
import sys

d43, rho, area = 8.754e-4, 2650.0, 8.754e-3 ** 2
baseTop = 0.000778720853   # the tutorial's packing (dem/chuteGeometry)

def fit(path):
    rows = []
    for line in open(path):
        f = line.split()
        if line.startswith('#') or len(f) != 5:
            continue
        _, z, n, m, mvx = (float(x) for x in f)
        z -= baseTop   # bin/1d tiles the box from baseTop both ways: skip the bins below it
        if z < 0:
            continue
        rows.append((z, n, m, mvx))
    z = [r[0] for r in rows]
    v = [r[3] / r[2] if r[2] > 0 else 0.0 for r in rows]
    phi = [r[1] * r[2] / rho / (area * d43) for r in rows]
    pmax = max(phi)
    height = max((i + 1) * d43 for i, p in enumerate(phi) if p >= 0.25 * pmax)
    best = (-1.0, 0.0)
    h = 0.6 * height
    while h <= 1.4 * height:
        pts = [((h ** 1.5 - (h - zi) ** 1.5), vi) for zi, vi, pi in zip(z, v, phi) if zi < h and pi > 0]
        if len(pts) >= 4:
            a = sum(x * y for x, y in pts) / sum(x * x for x, _ in pts)
            mean = sum(y for _, y in pts) / len(pts)
            ssr = sum((y - a * x) ** 2 for x, y in pts)
            sst = sum((y - mean) ** 2 for _, y in pts)
            r2 = 1 - ssr / sst if sst > 0 else -1
            best = max(best, (r2, h))
        h += 0.01 * height
    inside = [vi for zi, vi in zip(z, v) if zi < height]
    bulk = [p for zi, p in zip(z, phi) if 0.2 * height <= zi <= 0.7 * height]
    print('%s: height %.1f d43, v base %.3f top %.3f m/s, bulk phi %.3f, Bagnold R2 %.3f (h %.1f d43)'
          % (path, height / d43, inside[0], max(inside), sum(bulk) / len(bulk), best[0], best[1] / d43))

args = sys.argv[1:]
if args[:1] == ['-baseTop']:
    baseTop = float(args[1])
    args = args[2:]
for p in args:
    fit(p)
