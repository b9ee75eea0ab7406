#!/usr/bin/env python3
"""checkLabChute: the lab-footage tutorial (cases/labChute) against the answer its footage was made from.

  checkLabChute.py check LAB SOURCE [GIVEN]
                                       LAB: a labChute case run on makeLabFootage's footage of SOURCE
                                       (a DEM case with images/SV1, its PIV and DEM profiles); GIVEN:
                                       LAB's PIV profiled again with baseTop = truthBase
  checkLabChute.py same LAB OTHER      the profiles of two runs on the same footage stored alike
  checkLabChute.py truthBase LAB SOURCE  print the DEM's baseTop in LAB's frame [m]

check (issue 19's acceptance): the lens is recovered (reprojection error < 0.5 px, pixel size within
1 % of the clean frames'), the base found from the footage (baseTop auto) lies within 0.5 d43 of the
DEM's baseTop, Tcorrected is within 20 % of the DEM truth (T2D of the near-wall layer) in >= 90 % of
the bins below PIV's surface layer, and, with the DEM's base given (GIVEN: the same bins as the
clean render's), the mean velocity is within 3 % of the clean render's PIV in every one of them. Heights are compared in the chute frame: the lab case's
z (origin at its bottom-left pixel, its own calibrated pixel size) is mapped to the clean frames'
through the rows they share. The velocity against the DEM truth is printed too (PIV's own error
near the base, in the clean render as here, exceeds 3 %).
same: velocity within 0.5 % and Tcorrected within 2 % in every bin below the surface layer.
Exit status 1 with a message naming what is off.
"""
import math
import pathlib
import re
import sys


def readProfiles(path):
    cols, rows, meta = None, [], {}
    for line in open(path):
        if line.startswith("#"):
            if re.match(r"#\s*z \[m\]", line):
                cols = re.findall(r"(\S+) \[[^\]]*\]", line[1:])
            else:
                parts = line[1:].split()
                if parts:
                    meta[parts[0]] = parts[1:]
            continue
        if line.strip():
            rows.append(dict(zip(cols, (float(x) for x in line.split()))))
    return rows, meta


def entry(path, key):
    """a number of an OpenFOAM-style dictionary entry (first match, any depth)"""
    m = re.search(r"^\s*" + re.escape(key) + r"\s+\(?\s*([-+0-9.eE]+)", pathlib.Path(path).read_text(), re.M)
    if not m:
        sys.exit(f"checkLabChute: no '{key}' in {path}")
    return float(m.group(1))


def interpolate(rows, key, z):
    zs = [r["z"] for r in rows]
    if not zs[0] <= z <= zs[-1]:
        return math.nan
    for a, b in zip(rows, rows[1:]):
        if a["z"] <= z <= b["z"]:
            s = (z - a["z"]) / (b["z"] - a["z"])
            return (1 - s) * a[key] + s * b[key]
    return math.nan


problems = []


def expect(ok, message):
    print(("ok   " if ok else "FAIL ") + message)
    if not ok:
        problems.append(message)


def frames(lab, source):
    """the clean frames' pixel size, the lab case's, and z in the lab case -> z of the clean frames
    (chute frame): row r from the bottom lies at originZ + r p; the camera keeps the top rows of an
    odd-sized render, so its bottom row is the render's row `dropped`"""
    truth = lab / "footage" / "labFootageTruth"
    cleanPixel = entry(truth, "pixelSize")
    labPixel = entry(lab / "constant" / "cameraProperties", "pixelSize")
    viewInfo = (source / "images/SV1/viewInfo").read_text()
    originZ = float(re.search(r"^origin\s+\(\s*\S+\s+(\S+)\s*\)", viewInfo, re.M).group(1))
    nz = int(re.search(r"^nz\s+(\d+)", viewInfo, re.M).group(1))
    camRows = int(re.search(r"imageSize\s*\(\s*\d+\s+(\d+)", truth.read_text()).group(1))
    dropped = nz - camRows

    def toClean(zLab):
        return originZ + (zLab / labPixel + dropped) * cleanPixel

    def toLab(zClean):
        return ((zClean - originZ) / cleanPixel - dropped) * labPixel

    return cleanPixel, labPixel, toClean, toLab


def check(lab, source, given=None):
    lab, source = pathlib.Path(lab), pathlib.Path(source)
    cam = lab / "constant" / "cameraProperties"
    cleanPixel, labPixel, toClean, _ = frames(lab, source)
    rms = entry(cam, "rms")
    expect(rms < 0.5, f"lens: reprojection error {rms:.3f} px (< 0.5)")
    expect(abs(labPixel / cleanPixel - 1) < 0.01,
           f"scale: pixel size {labPixel*1e3:.5f} mm against {cleanPixel*1e3:.5f} mm ({100*(labPixel/cleanPixel-1):+.2f} %, within 1 %)")

    labRows, labMeta = readProfiles(lab / "postProcessing/granularProfiles/pivSV1/profiles.dat")
    cleanRows, cleanMeta = readProfiles(source / "postProcessing/granularProfiles/pivSV1/profiles.dat")
    # the answer is the same frames' (makeLabFootage -frames N averages another window)
    expect(labMeta["frames"] == cleanMeta["frames"],
           f"frames: {labMeta['frames'][0]} PIV fields, the reference's {cleanMeta['frames'][0]}")
    demRows, demMeta = readProfiles(source / "postProcessing/granularProfiles/demSV1/profiles.dat")
    d43 = float(labMeta["d43"][0])

    labBase = float(labMeta["baseTop"][0])
    demBase = float(demMeta["baseTop"][0])
    baseError = (toClean(labBase) - demBase) / d43
    expect(abs(baseError) <= 0.5,
           f"base: baseTop auto {labBase*1e3:.4f} mm in the footage = {toClean(labBase)*1e3:.4f} mm, the DEM's "
           f"{demBase*1e3:.4f} mm ({baseError:+.2f} d43, within 0.5 d43)")

    compareBins(labRows, cleanRows, demRows, toClean, "the base found", velocityGate=given is None)
    if given:
        givenRows, _ = readProfiles(pathlib.Path(given) / "postProcessing/granularProfiles/pivSV1/profiles.dat")
        compareBins(givenRows, cleanRows, demRows, toClean, "the DEM's base given", velocityGate=True)


def compareBins(labRows, cleanRows, demRows, toClean, what, velocityGate):
    print(f"     profiles from {what}:")
    below = [r for r in labRows if r.get("surfaceLayer", 0) == 0 and r["samples"] > 0]
    expect(len(below) >= 5, f"{len(below)} bins below PIV's surface layer (>= 5)")
    worstClean, tWithin, n = 0.0, 0, 0
    for r in below:
        z = toClean(r["z"])
        uClean = interpolate(cleanRows, "u", z)
        uDem = interpolate(demRows, "vx", z)
        tDem = interpolate(demRows, "T2D", z)
        if math.isnan(uClean) or math.isnan(tDem):
            continue
        n += 1
        du = r["u"] / uClean - 1
        dT = r["Tcorrected"] / tDem - 1
        worstClean = max(worstClean, abs(du))
        tWithin += abs(dT) <= 0.2
        print(f"     zD43 {r['zD43']:5.1f}: u {r['u']:.4f} m/s, clean PIV {uClean:.4f} ({100*du:+5.1f} %), "
              f"DEM {uDem:.4f} ({100*(r['u']/uDem-1):+5.1f} %); Tcorrected {r['Tcorrected']:.3g}, DEM T2D {tDem:.3g} ({100*dT:+5.1f} %)")
    message = f"velocity: within {100*worstClean:.1f} % of the clean render's PIV in all {n} bins below the surface layer (3 %)"
    if velocityGate:
        expect(n >= 5 and worstClean <= 0.03, message)
    else:
        print("     " + message + ": not gated (bins of another base; the base's error shows where the profile is steep)")
    expect(n >= 5 and tWithin >= 0.9 * n,
           f"temperature: Tcorrected within 20 % of the DEM's T2D in {tWithin} of {n} bins ({100*tWithin/max(n,1):.0f} %, >= 90 %)")


def same(a, b):
    ra, _ = readProfiles(pathlib.Path(a) / "postProcessing/granularProfiles/pivSV1/profiles.dat")
    rb, _ = readProfiles(pathlib.Path(b) / "postProcessing/granularProfiles/pivSV1/profiles.dat")
    expect(len(ra) == len(rb), f"{len(ra)} and {len(rb)} bins")
    worstU, worstT = 0.0, 0.0
    for x, y in zip(ra, rb):
        if x.get("surfaceLayer", 0) or y.get("surfaceLayer", 0) or not x["u"]:
            continue
        worstU = max(worstU, abs(y["u"] / x["u"] - 1))
        worstT = max(worstT, abs(y["Tcorrected"] / x["Tcorrected"] - 1))
    expect(worstU <= 0.005, f"velocity: the two agree within {100*worstU:.3f} % below the surface layer (0.5 %)")
    expect(worstT <= 0.02, f"Tcorrected: the two agree within {100*worstT:.3f} % below the surface layer (2 %)")


def truthBase(lab, source):
    """the DEM's baseTop in the lab case's frame (for a run with the base given, not found)"""
    lab, source = pathlib.Path(lab), pathlib.Path(source)
    _, _, _, toLab = frames(lab, source)
    _, demMeta = readProfiles(source / "postProcessing/granularProfiles/demSV1/profiles.dat")
    print("%.9g" % toLab(float(demMeta["baseTop"][0])))


if len(sys.argv) not in (4, 5) or sys.argv[1] not in ("check", "same", "truthBase"):
    sys.exit(__doc__)
{"check": check, "same": same, "truthBase": truthBase}[sys.argv[1]](*sys.argv[2:])
if problems:
    sys.exit("checkLabChute: " + "; ".join(problems))
