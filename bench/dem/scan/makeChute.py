#!/usr/bin/env python3
# Description: parameter-scan helper for demChuteFoam (not part of the build).
#   Writes a LAMMPS data file of a small periodic chute: one random layer of frozen
#   base grains (type 2, log-normal d43 1.0635 mm) and loosely packed flowing grains
#   (type 1, log-normal d43 0.8754 mm) placed by random sequential addition.
# Usage: makeChute.py out.data [lengthD43 widthD43 depthD43 seed]
import math, random, sys

def lognormal(d43, d32, rng):
    s2 = math.log(d43 / d32)
    s = math.sqrt(s2)
    d50 = d32 * math.exp(-2.5 * s2)
    while True:
        z = rng.gauss(0.0, 1.0)
        if abs(z) <= 3.0:
            return d50 * math.exp(s * z)

def main():
    out = sys.argv[1]
    L, W, D = (float(a) for a in sys.argv[2:5]) if len(sys.argv) > 4 else (10.0, 10.0, 15.0)
    seed = int(sys.argv[5]) if len(sys.argv) > 5 else 1
    rng = random.Random(seed)
    d43, d32 = 875.4e-6, 814.7e-6
    b43, b32 = 1063.5e-6, 983.0e-6
    Lx, Ly = L * d43, W * d43
    rho = 2650.0
    atoms = []  # (type, d, x, y, z)
    # base: 2D RSA of spheres resting on z = 0
    cell = 2.0e-3
    grid = {}
    def key(x, y, z):
        return (int(x // cell), int(y // cell), int(z // cell))
    def free(x, y, z, r):
        kx, ky, kz = key(x, y, z)
        for i in range(kx - 1, kx + 2):
            for j in range(ky - 1, ky + 2):
                for k in range(kz - 1, kz + 2):
                    ii = i % int(round(Lx / cell)) if False else i
                    for (ox, oy, oz, orr) in grid.get((i, j, k), ()):
                        dx = x - ox
                        dx -= Lx * round(dx / Lx)
                        if (dx * dx + (y - oy) ** 2 + (z - oz) ** 2) < (r + orr) ** 2:
                            return False
        return True
    def add(t, d, x, y, z):
        atoms.append((t, d, x, y, z))
        for sx in (-Lx, 0.0, Lx):
            grid.setdefault(key(x + sx, y, z), []).append((x + sx, y, z, d / 2))
    fails = 0
    while fails < 4000:
        d = lognormal(b43, b32, rng)
        r = d / 2
        x = rng.uniform(0, Lx); y = rng.uniform(r, Ly - r); z = r
        if free(x, y, z, r):
            add(2, d, x, y, z); fails = 0
        else:
            fails += 1
    baseTop = sum(a[1] for a in atoms) / len(atoms)
    # flow: RSA in a tall box at ~30 % solid fraction, mass for D d43 at 0.58
    target = D * d43 * Lx * Ly * 0.58
    H = D * d43 * 0.58 / 0.30
    z0 = max(a[1] for a in atoms) + 0.05e-3
    sizes = []
    vol = 0.0
    while vol < target:
        d = lognormal(d43, d32, rng); sizes.append(d); vol += math.pi / 6 * d ** 3
    sizes.sort(reverse=True)
    top = z0 + H
    for d in sizes:
        r = d / 2
        for attempt in range(200000):
            x = rng.uniform(0, Lx); y = rng.uniform(r, Ly - r); z = rng.uniform(z0 + r, top - r)
            if free(x, y, z, r):
                add(1, d, x, y, z); break
        else:
            top += 0.5e-3
    zmax = max(a[4] + a[1] / 2 for a in atoms)
    with open(out, 'w') as f:
        f.write('chute scan data\n\n%d atoms\n2 atom types\n\n' % len(atoms))
        f.write('0 %.9g xlo xhi\n0 %.9g ylo yhi\n0 %.9g zlo zhi\n\nAtoms # sphere\n\n' % (Lx, Ly, 2 * zmax))
        for i, (t, d, x, y, z) in enumerate(atoms):
            f.write('%d %d %.9g %.9g %.9g %.9g %.9g\n' % (i + 1, t, d, rho, x, y, z))
    nflow = sum(1 for a in atoms if a[0] == 1)
    print('base %d flow %d baseTop %.6g zmax %.6g' % (len(atoms) - nflow, nflow, baseTop, zmax))

main()
