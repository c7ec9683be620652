#!/usr/bin/env python3
"""capytaineToOFreq on a DOF-subset dataset (issue 7 item 6): the barge with only Surge, Heave and Pitch.

data/bargeSurgeHeavePitch.nc was made by Capytaine 2.3.1 for a body with only those three DOFs (data/generate.py,
barge_surge_heave_pitch), so its inertia_matrix is the 3 x 3 block of the rigid-body mass matrix about the rotation
centre p = (0.5 0 0). Three checks, each against numbers that do not come from the C++:

1. constant/bodies is written, with `dofs (surge heave pitch)`, and mass, centre of mass and Iyy derived here with
   numpy from the dataset's inertia_matrix (data/bargeSurgeHeavePitch.inertia.csv, the same matrix as text):
       m = M[Surge, Surge] = M[Heave, Heave],  M[Surge, Pitch] = m (z_G - z_p),  M[Heave, Pitch] = -m (x_G - x_p),
       Iyy = M[Pitch, Pitch] - m ((x_G - x_p)^2 + (z_G - z_p)^2)
   and against what the generator gave Capytaine (centre of mass (0 0 -0.1), mass = rho V = 4000 kg); y_G is not
   in the matrix and must be the reference point's; no other inertia component may be written.
2. oFreq's RAOs of the imported case equal conj(Capytaine's own post_pro.rao of the subset dataset), at every
   frequency and heading (0, 30 and 90 degrees), with validate_capytaine.py's tolerance.
3. At heading 0 the barge (symmetric about xz, centre of mass on y = 0) has surge, heave and pitch decoupled from
   sway, roll and yaw, so the subset case must give the same surge, heave and pitch as the full 6-DOF dataset
   data/barge.nc (Capytaine 3.0.0, the same mesh and centre of mass; the two versions' coefficients agree to 1e-15)
   imported with its 6 x 6 inertia_matrix and solved by oFreq.

    validate_subset.py --bin BUILD_DIR [--keep DIR]
"""
import argparse
import csv
import os
import shutil
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import validate_capytaine as vc  # noqa: E402

foamdict = vc.foamdict
SUBSET = "data/bargeSurgeHeavePitch.nc"
REFERENCE_POINT = np.array([0.5, 0.0, 0.0])  # the rotation centre the generator gave Capytaine
CENTRE_OF_MASS = np.array([0.0, 0.0, -0.1])  # the centre of mass it gave
MASS = 1000.0 * 4 * 2 * 0.5  # rho V of the 4 x 2 m box at 0.5 m draft
TOL = 1e-12  # the matrix passes through text with 17 digits; the split is a few flops


def inertia_matrix():
    m = {}
    with open(os.path.join(HERE, "data/bargeSurgeHeavePitch.inertia.csv")) as f:
        for r in csv.DictReader(line for line in f if not line.startswith("#")):
            m[(r["influenced_dof"], r["radiating_dof"])] = float(r["value"])
    return m


def check_bodies(case, failures):
    M = inertia_matrix()
    m = M[("Surge", "Surge")]
    if abs(M[("Heave", "Heave")] - m) > TOL * m:
        failures.append("the dataset's inertia_matrix has two masses")
    r = np.array([-M[("Heave", "Pitch")] / m, 0.0, M[("Surge", "Pitch")] / m])  # G - p; r_y not in the matrix
    expected = {
        "mass": m,
        "centreOfMass": REFERENCE_POINT + r,
        "Iyy": M[("Pitch", "Pitch")] - m * (r[0] ** 2 + r[2] ** 2),
    }
    bodies = foamdict.parse_file(os.path.join(case, "constant/bodies"))
    bodies.pop("FoamFile", None)
    if list(bodies) != ["bargeSurgeHeavePitch"]:
        failures.append(f"constant/bodies: found bodies {list(bodies)}, expected bargeSurgeHeavePitch")
        return
    b = bodies["bargeSurgeHeavePitch"]
    got = {"mass": b.get("mass"), "centreOfMass": np.array(b.get("centreOfMass", [np.nan] * 3), dtype=float),
           "Iyy": b.get("inertia", {}).get("Iyy") if isinstance(b.get("inertia"), dict) else None}
    print(f"bodies: mass {got['mass']!r} (numpy {expected['mass']!r}), centreOfMass {got['centreOfMass']} "
          f"(numpy {expected['centreOfMass']}), Iyy {got['Iyy']!r} (numpy {float(expected['Iyy'])!r})")
    if b.get("dofs") != ["surge", "heave", "pitch"]:
        failures.append(f"dofs: found {b.get('dofs')}, expected (surge heave pitch)")
    if not isinstance(b.get("inertia"), dict) or list(b["inertia"]) != ["Iyy"]:
        failures.append(f"inertia: found {b.get('inertia')}, expected {{ Iyy ...; }} alone")
    for key in ("mass", "Iyy"):
        if got[key] is None or abs(got[key] - expected[key]) > TOL * abs(expected[key]):
            failures.append(f"{key}: found {got[key]!r}, expected {expected[key]!r}")
    if not np.allclose(got["centreOfMass"], expected["centreOfMass"], rtol=0, atol=TOL):
        failures.append(f"centreOfMass: found {got['centreOfMass']}, expected {expected['centreOfMass']}")
    # The numpy derivation against what Capytaine was given (mass from the mesh's volume: exact for a box).
    if abs(m - MASS) > 1e-9 * MASS or not np.allclose(expected["centreOfMass"], CENTRE_OF_MASS, atol=1e-12):
        failures.append(f"numpy's split of inertia_matrix ({m}, {expected['centreOfMass']}) is not the "
                        f"generator's ({MASS}, {CENTRE_OF_MASS})")
    if not np.allclose(np.array(b.get("referencePoint", [np.nan] * 3), dtype=float), REFERENCE_POINT, atol=0):
        failures.append(f"referencePoint: found {b.get('referencePoint')}, expected {REFERENCE_POINT}")


def check_against_full(subset_case, full_case, omegas, directions, failures):
    """Heading 0: the subset's surge, heave and pitch against the full dataset's, entry by entry."""
    sub = vc.read_motions(subset_case, omegas)
    full = vc.read_motions(full_case, omegas)
    j0 = directions.index(0.0)
    worst = 0.0
    compared = 0
    for k in range(len(omegas)):
        dofs_s, x_s = sub[(k, j0, "bargeSurgeHeavePitch")]
        dofs_f, x_f = full[(k, 0, "barge")]
        pick = np.array([x_f[dofs_f.index(d)] for d in dofs_s])
        scale = np.max(np.abs(pick))
        for d, a, b in zip(dofs_s, x_s, pick):
            err = abs(a - b) / max(abs(b), vc.FLOOR * scale)
            worst = max(worst, err)
            compared += 1
            if err > vc.RTOL:
                failures.append(f"omega {omegas[k]:.6g}, heading 0, {d}: subset {a:.10g}, full {b:.10g}")
    print(f"subset against the full 6-DOF import at heading 0: {compared} entries, worst difference {worst:.2e} "
          f"(tolerance {vc.RTOL:g})")
    if compared != 3 * len(omegas):
        failures.append(f"compared {compared} entries, expected {3 * len(omegas)}")


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--bin", required=True, help="the build folder holding capytaineToOFreq and oFreq")
    p.add_argument("--keep", help="build the cases in this folder and keep them")
    a = p.parse_args(argv)
    work = a.keep or tempfile.mkdtemp(prefix="capytaine-subset-")
    subset_case, full_case = os.path.join(work, "subset"), os.path.join(work, "full")
    for c in (subset_case, full_case):
        shutil.rmtree(c, ignore_errors=True)
    failures = []
    try:
        rao, omegas, directions = vc.read_rao(os.path.join(HERE, "data/bargeSurgeHeavePitch.rao.csv"))
        vc.build_case(subset_case, a.bin, SUBSET, ["-referencePoint", "(0.5 0 0)"], {}, omegas, directions)
        check_bodies(subset_case, failures)
        if not vc.compare("bargeSurgeHeavePitch", subset_case, rao, omegas, directions, multibody=False):
            failures.append("the RAOs differ from Capytaine's (above)")
        vc.build_case(full_case, a.bin, "data/barge.nc", [], {}, omegas, [0.0])
        check_against_full(subset_case, full_case, omegas, directions, failures)
    except (RuntimeError, OSError, KeyError, foamdict.FoamDictError) as e:
        failures.append(f"{type(e).__name__}: {e}")
    for f in failures[:10]:
        print(f"FAIL {f}")
    if failures:
        print(f"cases kept in {work}")
        return 1
    if not a.keep:
        shutil.rmtree(work, ignore_errors=True)
    print("passed")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
