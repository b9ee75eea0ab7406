#!/usr/bin/env python3
"""Description
    Synthetic DEM frames for bench/render: a sheared granular layer behind the
    SV1 wall, seen through a 900 x 400 px window at 0.04 mm/px (36 x 16 mm).
    Grains sit on a jittered lattice (two layers inside 2 d43 of the wall, so
    ~1,000 visible grains, and four more layers behind them that the renderer
    must cull), log-normal diameters (d43 ~ 0.875 mm), and move with a linear
    shear u = 0.5 m/s * z/H plus a small random vertical velocity.
    Writes dem/chuteGeometry, constant/cameraProperties and dem/frames/*.gfr
    in the frame format of src/dem/FrameFile.hpp (pure Python, no numpy).

Usage
    makeFrames.py CASE_DIR [FRAMES]
"""
import array
import math
import os
import random
import struct
import sys

case = sys.argv[1]
frames = int(sys.argv[2]) if len(sys.argv) > 2 else 60
rate = 1800.0
pixel = 4e-5
nx, nz = 900, 400
xLength, height = nx*pixel, nz*pixel
d43, sigma = 8.754e-4, 0.268
width = 8.75e-3

rng = random.Random(7)
median = 8.147e-4*math.exp(-2.5*sigma*sigma)
spacing = 1.02e-3
layers = [0.55*d43 + k*0.75*d43 for k in range(6)]     # y of each lattice layer
grains = []
for layer, y in enumerate(layers):
    for i in range(int(xLength/spacing)):
        for j in range(int((height - 2e-3)/spacing)):
            d = median*math.exp(max(-3*sigma, min(3*sigma, rng.gauss(0.0, sigma))))
            x = (i + 0.5*(layer % 2) + rng.uniform(-0.2, 0.2))*spacing
            z = 1e-3 + (j + rng.uniform(-0.2, 0.2))*spacing
            grains.append([x, y + rng.uniform(-0.1, 0.1)*d43, z, d, rng.gauss(0, 0.02)])

os.makedirs(os.path.join(case, "dem", "frames"), exist_ok=True)
os.makedirs(os.path.join(case, "constant"), exist_ok=True)
with open(os.path.join(case, "dem", "chuteGeometry"), "w") as f:
    f.write("xLength %g [m];\nyLow 0 [m];\nyHigh %g [m];\nbaseTop 1e-3 [m];\nperiodic yes;\n"
            "flowD43 %g [m];\n" % (xLength, width, d43))
with open(os.path.join(case, "constant", "cameraProperties"), "w") as f:
    f.write("FoamFile { version 2.0; format ascii; class dictionary; object cameraProperties; }\n"
            "pixelSize 0.04 [mm];\ndepthOfField 2 [d43];\n"
            "origin (2e-5 2e-5) [m];\nresolution (%d %d);\n"
            "views { SV1 { wall yLow; } }\n" % (nx, nz))

n = len(grains)
names = b"".join(name.ljust(8, b"\0") for name in
                 [b"id", b"type", b"d", b"x", b"y", b"z", b"vx", b"vy", b"vz"])
for k in range(frames):
    t = 2.0 + k/rate
    cols = [array.array("f") for _ in range(9)]
    for g, (x, y, z, d, w) in enumerate(grains):
        u = 0.5*z/height
        xs = (x + u*k/rate) % xLength
        for c, v in zip(cols, (g + 1, 1, d, xs, y, z + w*k/rate, u, 0.0, w)):
            c.append(v)
    header = b"GFFRAME1" + struct.pack("<IIQdQ6dI", 1, 92 + 8*9, k, t, n,
                                       0.0, xLength, 0.0, width, 0.0, 0.02, 9) + names
    path = os.path.join(case, "dem", "frames", "frame_%06d.gfr" % k)
    with open(path + ".tmp", "wb") as f:
        f.write(header)
        for c in cols:
            f.write(c.tobytes())
    os.replace(path + ".tmp", path)
print("%d grains (%d lattice layers), %d frames" % (n, len(layers), frames))
