#!/usr/bin/env python3
"""Natural frequencies of coupled systems with frequency-dependent added mass, against an independent numpy
root search written here from the definition (docs/output.md, naturalFrequencies), not from the C++:

    the natural frequencies are the roots omega of det(K0 - omega^2 (M + A(omega))) = 0,

with A(omega) interpolated linearly in omega between the database's frequencies (docs/hydro-data.md). The
determinant is scanned on a fine grid (40 points per database interval), every sign change is bisected to
1e-15 omega, and the mode shape is the null vector of K0 - omega^2 (M + A) (its last right singular vector).
From it: dampingRatio = v' B v / (2 omega v' (M + A) v) and the dominant DOF, the largest potential-energy share
v_i (K0 v)_i / v' K0 v.

Cases:
1. The MSS tanker (WAMIT, tests/importers/wamit/data/mss_tanker_wamit) imported by wamitToOFreq with its .frc:
   A = Abar rho, B = Bbar rho omega, C = Cbar rho g (ULEN 1), mass and external damping from the .frc. Every root
   inside the database (heave, roll, pitch), three free modes (surge, sway, yaw), frequencies to 1e-6.
2. A constructed surge-pitch body (centre of mass 1 m below the reference point, so the rigid-body mass couples
   surge and pitch), moored in surge, with an added mass that drops steeply with frequency across the surge root
   (where the fixed-point iteration omega <- sqrt(lambda(omega)) diverges, and the lower branch crosses omega^2
   three times) and a frequency-dependent surge-pitch added-mass coupling: all four roots, none merged into
   another, each labelled as numpy's potential-energy shares label it.
3. The same body with a soft mooring whose root lies below the database's lowest frequency: reported with
   converged false and the plain note, not as a mode at the edge.
4. The same soft mooring with addedMassZero in the database: A(omega) linear between A(0) at omega = 0 and the
   lowest frequency, B linear from 0 (docs/hydro-data.md): the root below the grid is found.
Case 1 also checks the importer: addedMassZero and addedMassInfinite are tanker.1's PER -1 and PER 0 rows times
rho ULEN^k, and soft moorings in surge, sway and yaw give three roots below the grid, found with A(0).
(Unequal masses, M != I, against numpy's eigenproblem of M^-1 K: test_natural_frequencies.py.)

    test_natural_modes.py --ofreq BUILD/oFreq --wamit BUILD/wamitToOFreq
Ends with 'N passed, M failed'.
"""
import argparse
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "..", "python"))
from ofreq import foamdict  # noqa: E402
from eom_reference import rigid_body_mass_matrix  # noqa: E402  (issue 2's rigid-body mass matrix)
from smallcase import Checks  # noqa: E402

TANKER = os.path.join(HERE, "..", "importers", "wamit", "data", "mss_tanker_wamit")
HEADER = "FoamFile { version 2.0; format ascii; class dictionary; object %s; }\n"
DOFS = ["surge", "sway", "heave", "roll", "pitch", "yaw"]


def write(case, rel, text, cls="dictionary"):
    path = os.path.join(case, rel)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(HEADER.replace("dictionary", cls) % os.path.basename(rel) + text)


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(" ".join(cmd) + ":\n" + r.stdout[-2000:] + r.stderr)
    return r.stdout


def natural(ofreq, case):
    log = run([ofreq, "-case", case])
    d = foamdict.parse_file(os.path.join(case, "postProcessing", "naturalFrequencies"))
    modes = [d[k] for k in sorted((k for k in d if k.startswith("mode")), key=lambda k: int(k[4:]))]
    return modes, d, log


def interp_matrices(grid, mats, w):
    """Linear interpolation in omega of a list of matrices given at the increasing grid."""
    k = int(np.clip(np.searchsorted(grid, w) - 1, 0, len(grid) - 2))
    t = (w - grid[k]) / (grid[k + 1] - grid[k])
    return (1 - t) * mats[k] + t * mats[k + 1]


def det_roots(K, Mfun, grid, sub=40):
    """Every sign change of det(K - w^2 M(w)) on [grid[0], grid[-1]], bisected."""
    f = lambda w: np.linalg.det(K - w * w * Mfun(w))  # noqa: E731
    ws = np.unique(np.concatenate([np.linspace(grid[k], grid[k + 1], sub + 1) for k in range(len(grid) - 1)]))
    fs = [f(w) for w in ws]
    roots = []
    for k in range(len(ws) - 1):
        a, b, fa, fb = ws[k], ws[k + 1], fs[k], fs[k + 1]
        if fa == 0:
            roots.append(a)
            continue
        if fa * fb > 0:
            continue
        for _ in range(200):
            m = 0.5 * (a + b)
            fm = f(m)
            if fm == 0 or b - a <= 1e-15 * b:
                break
            if (fm > 0) == (fa > 0):
                a, fa = m, fm
            else:
                b = m
        roots.append(0.5 * (a + b))
    return roots


def mode_of(K, M, B, w, labels):
    """Null vector of K - w^2 M, normalised so that its largest entry is 1; damping ratio; dominant DOF."""
    v = np.linalg.svd(K - w * w * M)[2][-1]
    v = v / v[np.argmax(np.abs(v))]
    share = v * (K @ v) / (v @ K @ v)
    return v, (v @ B @ v) / (2 * w * (v @ M @ v)), labels[int(np.argmax(share))]


def shape_of(mode):
    return np.concatenate([np.array(b["value"], float) for b in mode["shape"].values()])


def compare(check, label, modes, roots, K, Mfun, Bfun, labels, rtol=1e-6):
    conv = [m for m in modes if m["converged"] == "true"]
    check(len(conv) == len(roots), "%s: %d converged modes, numpy finds %d roots %s (oFreq %s)"
          % (label, len(conv), len(roots), np.round(roots, 6).tolist(), [m["frequency"] for m in conv]))
    for m, w in zip(conv, roots):
        v, zeta, dom = mode_of(K, Mfun(w), Bfun(w), w, labels)
        check(abs(m["frequency"] - w) <= rtol * w, "%s: omega = %.10g (oFreq %r)" % (label, w, m["frequency"]))
        check(abs(m["dampingRatio"] - zeta) <= 1e-6 * abs(zeta) + 1e-12,
              "%s: damping ratio at %.6g = %.8g (oFreq %r)" % (label, w, zeta, m["dampingRatio"]))
        check(m["dominantDof"] == dom, "%s: mode at %.6g dominated by %s (oFreq %s)" % (label, w, dom, m["dominantDof"]))
        err = np.abs(shape_of(m) - v).max()
        check(err <= 1e-5, "%s: shape at %.6g (largest difference %.2e)" % (label, w, err))


def tanker(a, tmp, check):
    sys.path.insert(0, os.path.join(HERE, "..", "importers", "wamit"))
    import validate_tanker  # noqa: E402  (its reader of the WAMIT files, written from the WAMIT manual)
    A, B, _X, _R, C, M, Bext, Cext = validate_tanker.wamit_files(TANKER)
    periods = sorted(A, key=lambda T: 2 * math.pi / T)
    grid = np.array([2 * math.pi / T for T in periods])
    Am = [A[T] for T in periods]
    Bm = [B[T] for T in periods]
    K = C + Cext
    case = os.path.join(tmp, "tanker")
    write(case, "system/controlDict", "frequencies (0.5); directions (0); outputs (motion naturalFrequencies);\n"
                                      "writePrecision 15;\n")
    run([a.wamit, "-case", case, os.path.join(TANKER, "tanker"), "-frc", os.path.join(TANKER, "tanker.frc")])
    modes, d, _ = natural(a.ofreq, case)
    Mfun = lambda w: M + interp_matrices(grid, Am, w)  # noqa: E731
    Bfun = lambda w: Bext + interp_matrices(grid, Bm, w)  # noqa: E731
    roots = det_roots(K, Mfun, grid)
    check(d["freeModes"] == 3, "tanker: 3 free modes (surge, sway, yaw), oFreq %r" % d["freeModes"])
    compare(check, "tanker", modes, roots, K, Mfun, Bfun, ["body1:" + x for x in DOFS])
    labels = sorted(m["dominantDof"] for m in modes if m["converged"] == "true")
    check(labels == ["body1:heave", "body1:pitch", "body1:roll"], "tanker: modes heave, roll, pitch (%s)" % labels)

    # The zero- and infinite-frequency rows of tanker.1 (PER -1: omega = 0, PER 0: omega -> infinity), times
    # rho ULEN^k as every other added mass, are the database's addedMassZero and addedMassInfinite.
    limits = {}
    for T, i, j, abar in (r[:4] for r in validate_tanker.rows(os.path.join(TANKER, "tanker.1")) if r[0] <= 0):
        k = 3 + (i > 3) + (j > 3)
        limits.setdefault(T, np.zeros((6, 6)))[int(i) - 1, int(j) - 1] = abar * validate_tanker.RHO * validate_tanker.ULEN ** k
    db = foamdict.parse_file(os.path.join(case, "constant", "hydroData", "body1"))
    for key, T in (("addedMassZero", -1.0), ("addedMassInfinite", 0.0)):
        ours = np.array(db.get(key, np.zeros((6, 6))), float)
        err = np.abs(ours - limits[T]).max() / np.abs(limits[T]).max()
        check(key in db and err <= 1e-15, "tanker: %s = the PER %g rows of tanker.1 x rho (relative error %.1e)"
              % (key, T, err))

    # Soft moorings in surge, sway and yaw put three roots below the lowest period's frequency (0.0383 rad/s):
    # with A(0), A linear between A(0) at omega = 0 and the lowest frequency, B from 0, they are found.
    mooring = np.zeros((6, 6))
    mooring[0, 0] = mooring[1, 1] = 3.95e4
    mooring[5, 5] = 3.7e8
    with open(os.path.join(case, "constant", "forces"), "a") as f:
        f.write("\nbody1Mooring { type reactive; stiffness (%s); }\n"
                % " ".join("(" + " ".join(repr(float(x)) for x in row) + ")" for row in mooring))
    bodies = os.path.join(case, "constant", "bodies")
    with open(bodies) as f:
        text = f.read()
    with open(bodies, "w") as f:
        f.write(text.replace("forces          (body1ExternalDamping", "forces          (body1Mooring body1ExternalDamping"))
    modes, d, _ = natural(a.ofreq, case)
    grid0 = np.concatenate([[0.0], grid])
    Mfun = lambda w: M + interp_matrices(grid0, [limits[-1.0]] + Am, w)  # noqa: E731
    Bfun = lambda w: Bext + interp_matrices(grid0, [np.zeros((6, 6))] + Bm, w)  # noqa: E731
    roots = det_roots(K + mooring, Mfun, grid0)
    check(d["freeModes"] == 0 and len([w for w in roots if w < grid[0]]) == 3,
          "moored tanker: no free modes (oFreq %r), numpy finds 3 roots below %.4g rad/s (%s)"
          % (d["freeModes"], grid[0], np.round(roots, 6).tolist()))
    compare(check, "moored tanker", modes, roots, K + mooring, Mfun, Bfun, ["body1:" + x for x in DOFS])


# The constructed surge-pitch body.
GRID = np.round(np.arange(0.1, 2.0001, 0.05), 10)
MASS, IYY, ZG = 1000.0, 2000.0, -1.0
C55 = 1500.0


def surge_pitch_added(w):
    a11 = 500 + 2500 / (1 + math.exp((w - 0.43) / 0.01))  # drops by 2500 kg across three surge roots
    a55 = 800 + 400 * math.exp(-w)
    a15 = -300 + 200 * w
    return np.array([[a11, a15], [a15, a55]])


def surge_pitch_damping(w):
    return np.array([[40 * w, 5 * w], [5 * w, 90 * w]])


def surge_pitch_case(case, mooring, zero=None):
    write(case, "system/controlDict", "frequencies (1); directions (0); outputs (motion naturalFrequencies);\n"
                                      "writePrecision 15;\n")
    write(case, "constant/bodies", "hull { mass %r; centreOfMass (0 0 %r); referencePoint (0 0 0);\n"
                                   "  inertia (1 0 0 %r 0 1); dofs (surge pitch); hydroBody hull; forces (mooring); }\n"
          % (MASS, ZG, IYY))
    write(case, "constant/forces", "mooring { type reactive; stiffness ((%r 0) (0 0)); }\n" % mooring)
    mat = lambda m: "(" + " ".join("(" + " ".join(repr(float(x)) for x in row) + ")" for row in m) + ")"  # noqa
    ex = "(" + " ".join("((1 0) (0 0))" for _ in GRID) + ")"
    extra = "" if zero is None else "addedMassZero %s;\n" % mat(zero)
    write(case, "constant/hydroData/hull", """dofs (surge pitch); referencePoint (0 0 0);
frequencies (%s); directions (0);
hydrostaticStiffness ((0 0) (0 %r));
addedMass (%s);
damping (%s);
excitation (%s);
%s""" % (" ".join(repr(float(w)) for w in GRID), C55, " ".join(mat(surge_pitch_added(w)) for w in GRID),
         " ".join(mat(surge_pitch_damping(w)) for w in GRID), ex, extra), cls="hydroData")
    M6 = rigid_body_mass_matrix(MASS, np.diag([1.0, IYY, 1.0]), np.array([0, 0, ZG]), np.zeros(3))
    M = M6[np.ix_([0, 4], [0, 4])]
    K = np.array([[mooring, 0], [0, C55]])
    Am = [surge_pitch_added(w) for w in GRID]
    Bm = [surge_pitch_damping(w) for w in GRID]
    return K, M, Am, Bm


def surge_pitch(a, tmp, check):
    case = os.path.join(tmp, "surgePitch")
    K, M, Am, Bm = surge_pitch_case(case, 600.0)
    modes, d, _ = natural(a.ofreq, case)
    Mfun = lambda w: M + interp_matrices(GRID, Am, w)  # noqa: E731
    Bfun = lambda w: interp_matrices(GRID, Bm, w)  # noqa: E731
    roots = det_roots(K, Mfun, GRID)
    # The lowest branch crosses omega^2 three times (below, inside and above the added-mass drop), the upper once.
    check(len(roots) == 4, "surge-pitch: numpy finds 4 roots (%s)" % roots)
    check(len(modes) == 4 and d["freeModes"] == 0, "surge-pitch: 4 modes, no free mode (oFreq %d, %r)"
          % (len(modes), d["freeModes"]))
    compare(check, "surge-pitch", modes, roots, K, Mfun, Bfun, ["hull:surge", "hull:pitch"])


def soft_mooring_below(a, tmp, check):
    case = os.path.join(tmp, "softBelow")
    K, M, Am, _ = surge_pitch_case(case, 2.0)
    modes, _, _ = natural(a.ofreq, case)
    below = [m for m in modes if m["converged"] != "true"]
    check(len(below) == 1 and below[0]["dominantDof"] == "hull:surge",
          "soft mooring without A(0): one surge mode not converged (%s)" % [m.get("note") for m in modes])
    note = below[0].get("note", "") if below else ""
    check(note.startswith("below the database's lowest frequency 0.1 rad/s; A(0) not available"),
          "soft mooring without A(0): the note says so plainly (%r)" % note)
    # its estimate: the eigenvalue with A at the lowest frequency, surge branch
    lam = np.sort(np.linalg.eigvals(np.linalg.solve(M + Am[0], K)).real)
    check(below and abs(below[0]["frequency"] - math.sqrt(lam[0])) <= 1e-9 * math.sqrt(lam[0]),
          "soft mooring without A(0): estimate sqrt(lambda(0.1)) = %.8g" % math.sqrt(lam[0]))
    conv = [m for m in modes if m["converged"] == "true"]
    check(len(conv) == 1 and conv[0]["dominantDof"] == "hull:pitch", "soft mooring: the pitch mode converged")


def soft_mooring_with_zero(a, tmp, check):
    case = os.path.join(tmp, "softZero")
    zero = np.array([[3400.0, -350.0], [-350.0, 1300.0]])
    K, M, Am, Bm = surge_pitch_case(case, 2.0, zero)
    modes, d, _ = natural(a.ofreq, case)
    grid0 = np.concatenate([[0.0], GRID])
    Mfun = lambda w: M + interp_matrices(grid0, [zero] + Am, w)  # noqa: E731
    Bfun = lambda w: interp_matrices(grid0, [np.zeros((2, 2))] + Bm, w)  # noqa: E731
    roots = det_roots(K, Mfun, grid0)
    check(len(roots) >= 2 and roots[0] < GRID[0], "soft mooring with A(0): numpy finds a root below %g (%s)"
          % (GRID[0], roots))
    check(all(m["converged"] == "true" for m in modes), "soft mooring with A(0): every mode converged (%s)"
          % [m.get("note") for m in modes])
    compare(check, "soft mooring with A(0)", modes, roots, K, Mfun, Bfun, ["hull:surge", "hull:pitch"])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--ofreq", required=True)
    ap.add_argument("--wamit", required=True)
    a = ap.parse_args()
    check = Checks()

    with tempfile.TemporaryDirectory(prefix="oFreq-modes-") as tmp:
        for test in (tanker, surge_pitch, soft_mooring_below, soft_mooring_with_zero):
            try:
                test(a, tmp, check)
            except Exception as e:  # a failing program is a failed check, and the others still run
                check(False, "%s: %s" % (test.__name__, e))
    return check.summary()


if __name__ == "__main__":
    sys.exit(main())
