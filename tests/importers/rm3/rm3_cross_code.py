#!/usr/bin/env python3
"""RM3 cross-code test: the WAMIT and the Capytaine RM3 tutorials, imported and solved, against physics and
against each other where the reference data say the two BEM codes agree (issue 3).

    rm3_cross_code.py --bin BUILD_DIR [--tutorials DIR] [--keep DIR]

Copies tutorials/oFreq/RM3wamit and RM3capytaine into a temporary folder, runs in each the importer and the
oFreq commands of its Allrun (taken from the Allrun itself, so the two stay in step; the tutorials' own
checking steps are left to ctest wamitRM3Tutorial and the tutorial runs), then checks:

  conversions  WAMIT: the database's float A33, B33 and X3 against rm3.1 and rm3.3 worked by hand (rho, rho omega,
               rho g, and .3's phase in degrees); Capytaine: its phase as written (exp(-i omega t)) is not WAMIT's,
               its conjugate is (the check tells the conventions apart);
  physics      the float's Haskind relation in each database; the float (and spar) heave RAO -> 1 and the surge
               RAO phase -> -90 degrees in long waves, in both cases;
  cross-code   the float's heave added mass, damping, excitation amplitude and phase, and its heave RAO, to the
               1-5 % shared/refdata/wecsim_rm3_*/SOURCE.txt quotes; the spar heave and the cross-body heave
               terms (20-40 % apart per SOURCE.txt) only for sign and order of magnitude.

Every tolerance is next to the measured value it was chosen from (constants below). One line per check, then
`N passed, M failed`; exit status 1 on any failure. Needs python3 and numpy (tests/python/foamdict.py parses
the dictionaries). Runs in about 5 s.
"""

from __future__ import annotations

import argparse
import math
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.abspath(os.path.join(HERE, "..", "..", ".."))
sys.dont_write_bytecode = True  # leave no __pycache__ in the source tree
sys.path.insert(0, os.path.join(SOURCE, "python"))
from ofreq import foamdict  # noqa: E402

CASES = {"wamit": "RM3wamit", "capytaine": "RM3capytaine"}
IMPORTERS = {"wamit": "wamitToOFreq", "capytaine": "capytaineToOFreq"}
BODIES = ("float", "spar")

# ---- Tolerances, each chosen from the measured value (in brackets) on these data -------------------------------
# The comparison band: frequencies where the float's heave excitation is at least 10 % of its largest
# (0.02-1.84 rad/s, wavelengths of 18 m and more, the float's heave RAO 0.08 and more). Above it the two meshes
# part (WEC-Sim's WAMIT panels are 20 m long in the .cfg; Capytaine's damping has a bump at 3-4 rad/s where
# WAMIT's is 1 % of its peak): A33 differs by up to 11 % at 5.2 rad/s, B33 by a factor 18: not physics to test.
BAND_FRACTION = 0.10
# Float heave added mass, pointwise over the band [1.8 % at 0.22 rad/s; SOURCE.txt: A33 1.899e6 vs 1.915e6].
TOL_A33 = 0.03
# Float heave damping. B33 vanishes like omega^k in long waves and again in short ones, so a pointwise relative
# difference is only meaningful near its peak: within 5 % (SOURCE.txt's upper end) where B33 is at least half of
# its peak (0.52-1.74 rad/s) [4.4 %], and within 3 % of the peak over the whole band [2.3 %]. Below 0.5 rad/s
# Capytaine's B33 is 4-6 % above WAMIT's, and it is Capytaine's: its own B33 breaks the Haskind relation with its
# own excitation by 4.3 % there, WAMIT's by 1e-5 (checked below).
TOL_B33_NEAR_PEAK, B33_PEAK_FRACTION = 0.05, 0.5
TOL_B33_OF_PEAK = 0.03
# Float heave excitation over the band: amplitude within 5 % [4.4 % at 1.84 rad/s] and phase within 3 degrees
# [1.27 degrees at 1.56 rad/s] (0.05 rad: the phase error that a 5 % complex difference allows). Over the band the
# phase turns from 0 to 163 degrees, so a conjugation forgotten or done twice (twice the phase) or a degree/radian
# slip is far outside it: the unconjugated Capytaine excitation is asserted to miss by more than 10x the tolerance.
TOL_X3_AMPLITUDE = 0.05
TOL_X3_PHASE_DEG = 3.0
# The Haskind energy relation B33 = omega^3 |X3|^2 / (2 rho g^3) (deep water, axisymmetric heave) where B33 is at
# least 20 % of its peak in the band: it ties the damping (WAMIT: rho omega Bbar) to the excitation (rho g Xbar).
# WAMIT [0.43 %]: 1 %; Capytaine [7.2 %, 4.3 % already in long waves]: 8 %, its own numerical consistency.
HASKIND_FRACTION = 0.2
TOL_HASKIND = {"wamit": 0.01, "capytaine": 0.08}
# WAMIT's files against the database: rm3.1 and rm3.3 print 7 significant digits (5e-7 relative), the database
# carries them exactly; 1e-6 (A, B) and 1e-5 (X from Mod and Pha, each rounded) leave room for the rounding only.
TOL_WAMIT_AB = 1e-6
TOL_WAMIT_X = 1e-5
# Long waves: omega <= 0.1 rad/s (wavelength >= 6 km) the float's heave RAO is within 1 % of 1 and 1 degree of 0
# [4e-4, 0.04 degrees in both cases]; the inertia term omega^2 (m + A33) / C33 is itself 1 % at 0.1 rad/s. The
# spar (C33 ten times smaller, A33 ten times larger) only at omega <= 0.06 rad/s [2.6e-3]. Surge: phase -90 degrees
# within 2 (the orbit lags the elevation by a quarter period in exp(+i omega t); +90 in exp(-i omega t)) [0.02].
LONG_WAVE_FLOAT, LONG_WAVE_SPAR = 0.1, 0.06
TOL_LONG_AMPLITUDE, TOL_LONG_PHASE_DEG = 0.01, 1.0
TOL_SURGE_PHASE_DEG = 2.0
# Float heave RAO across codes (complex difference) where |X3| >= 0.2 m/m, 0.02-1.46 rad/s [3.1 % at 1.46 rad/s;
# 2.0 % at the float's damped heave resonance, about 1 rad/s]. The RAO inherits the float's terms (up to 4.4 %
# apart) and, through the PTO, a little of the spar's motion (20-30 % apart but small there): 5 %, loosely.
# Below |X3| = 0.2 the difference grows (4.9 % at 0.05 m/m, 14 % at 2.8 rad/s): not asserted.
RAO_MIN = 0.2
TOL_RAO = 0.05
# Spar heave and cross-body heave terms: SOURCE.txt says 20-40 % apart, measured 26-41 % (spar A33), ratios up to
# 4 (spar B33, cross B39). Asserted only: the same sign wherever WAMIT's term is at least 10 % of its peak, and the
# two codes' peaks within a factor 3. That catches a wrong body block, a transposition onto another DOF, a sign
# or a unit error (rho, omega: factors of 1000 or more), not the mesh differences.
SIGN_FRACTION = 0.1
PEAK_FACTOR = 3.0
# SOURCE.txt's numbers at omega = 0.5 rad/s (WAMIT vs Capytaine), to the digits it quotes.
QUOTED = [  # (label, body, row dof, column body, column dof, WAMIT, Capytaine, relative precision of the quote)
    ("float A33", "float", "heave", "float", "heave", 1.899e6, 1.915e6, 5e-4),
    ("spar A99", "spar", "heave", "spar", "heave", 9.06e6, 1.16e7, 5e-3),
    ("cross A39", "float", "heave", "spar", "heave", -4.4e5, -6.2e5, 2e-2),
]


class Checks:
    def __init__(self):
        self.passed = 0
        self.failed = 0

    def __call__(self, ok: bool, text: str):
        print(("PASS  " if ok else "FAIL  ") + text, flush=True)
        if ok:
            self.passed += 1
        else:
            self.failed += 1


# ---- Running the tutorials ----------------------------------------------------------------------------------------

def allrun_commands(allrun: str, apps: list[str]) -> list[str]:
    """The `runApplication APP ...` lines of an Allrun (continuations joined) for the given apps, in order."""
    with open(allrun) as f:
        text = f.read().replace("\\\n", " ")
    lines = [ln.strip() for ln in text.splitlines()]
    out = [ln for ln in lines if ln.split()[:1] == ["runApplication"] and len(ln.split()) > 1
           and ln.split()[1] in apps]
    found = [ln.split()[1] for ln in out]
    if found != apps:
        raise SystemExit(f"{allrun}: found runApplication steps {found}, expected {apps}")
    return out


def run_case(src: str, dst: str, bindir: str, importer: str) -> None:
    shutil.copytree(src, dst, ignore=shutil.ignore_patterns("log.*", "hydroData", "postProcessing", "[0-9]*",
                                                             "__pycache__"))
    commands = allrun_commands(os.path.join(dst, "Allrun"), [importer, "oFreq"])
    script = "\n".join([
        "set -e",
        'runApplication() { app="$1"; shift; if ! "$app" "$@" > "log.$app" 2>&1; then',
        '  echo "FAILED: $app (log.$app):"; tail -n 15 "log.$app"; exit 1; fi; }',
        *commands])
    env = dict(os.environ, PATH=os.path.abspath(bindir) + os.pathsep + os.environ.get("PATH", ""))
    r = subprocess.run(["bash", "-c", script], cwd=dst, env=env, capture_output=True, text=True, timeout=120)
    if r.returncode != 0:
        raise SystemExit(f"{os.path.basename(src)}: the Allrun commands failed:\n{r.stdout}{r.stderr}")


# ---- Reading ------------------------------------------------------------------------------------------------------

class Hydro:
    """One constant/hydroData/<body>, as numpy arrays, DOFs looked up by name."""

    def __init__(self, path: str):
        d = foamdict.parse_file(path)
        self.meta = d.get("metadata", {})
        self.dofs = list(d["dofs"])
        self.omega = np.array(d["frequencies"], dtype=float)
        self.directions = np.array(d["directions"], dtype=float)
        self.A = np.array(d["addedMass"], dtype=float)
        self.B = np.array(d["damping"], dtype=float)
        self.K = np.array(d["hydrostaticStiffness"], dtype=float)
        x = np.array(d["excitation"], dtype=float)
        self.X = x[..., 0] + 1j * x[..., 1]  # (direction, omega, dof)
        self.cross = {}
        for other, blk in d.get("crossBody", {}).items():
            self.cross[other] = (np.array(blk["addedMass"], dtype=float), np.array(blk["damping"], dtype=float))

    def i(self, dof: str) -> int:
        return self.dofs.index(dof)


def read_motion(case: str, body: str):
    """(omega array, {dof: complex array}) from postProcessing/motion/<body>.dat (one heading), and the largest
    difference between its phase column and arg(re + i im) in degrees."""
    rows = {}
    worst_phase = 0.0
    with open(os.path.join(case, "postProcessing", "motion", body + ".dat")) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            w, beta, dof, amp, phase, re, im = line.split()
            z = complex(float(re), float(im))
            rows.setdefault(float(w), {})[dof] = z
            if abs(z) > 0:
                d = (float(phase) - math.degrees(math.atan2(z.imag, z.real)) + 180) % 360 - 180
                worst_phase = max(worst_phase, abs(d))
    omegas = np.array(sorted(rows))
    return omegas, {d: np.array([rows[w][d] for w in omegas]) for d in rows[omegas[0]]}, worst_phase


def read_wamit_numeric(path: str) -> list[list[float]]:
    """Rows of numbers of a WAMIT numeric file, skipping its header line (NUMHDR=1)."""
    out = []
    with open(path) as f:
        for k, line in enumerate(f):
            parts = line.split()
            try:
                out.append([float(p.replace("D", "E")) for p in parts])
            except ValueError:
                if k == 0:
                    continue
                raise SystemExit(f"{path}:{k + 1}: not a row of numbers")
    return out


def bodies_of(case: str) -> dict:
    b = foamdict.parse_file(os.path.join(case, "constant", "bodies"))
    f = foamdict.parse_file(os.path.join(case, "constant", "forces"))
    out = {}
    for name in BODIES:
        d = b[name]
        forces = [f[n] for n in d.get("forces", [])]
        cross = [f[n] for n in d.get("crossBodyForces", {})]  # force name -> the body it links to
        out[name] = dict(mass=d["mass"], inertia=d["inertia"], cog=d["centreOfMass"], ref=d["referencePoint"],
                         forces=[(x["type"], x.get("damping"), x.get("stiffness")) for x in forces],
                         cross=[(x["type"], x.get("damping"), x.get("stiffness")) for x in cross],
                         linked=list(d.get("crossBodyForces", {}).values()))
    return out


def deg(z):
    return np.degrees(np.angle(z))


def wrap(d):
    return (np.asarray(d) + 180.0) % 360.0 - 180.0


# ---- The checks ---------------------------------------------------------------------------------------------------

def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--bin", required=True, help="the folder with oFreq, wamitToOFreq and capytaineToOFreq")
    ap.add_argument("--tutorials", default=os.path.join(SOURCE, "tutorials", "oFreq"))
    ap.add_argument("--keep", help="run in this folder (replaced) and keep it, instead of a temporary one")
    a = ap.parse_args()

    if a.keep:
        shutil.rmtree(a.keep, ignore_errors=True)
        os.makedirs(a.keep)
        work = a.keep
    else:
        work = tempfile.mkdtemp(prefix="rm3CrossCode-")
    try:
        return run_checks(a, work)
    finally:
        if not a.keep:
            shutil.rmtree(work, ignore_errors=True)


def run_checks(a, work: str) -> int:
    check = Checks()
    case = {}
    for code, name in CASES.items():
        case[code] = os.path.join(work, name)
        run_case(os.path.join(a.tutorials, name), case[code], a.bin, IMPORTERS[code])
    print(f"ran the import and oFreq steps of {', '.join(CASES.values())}'s Allrun in {work}")

    H = {c: {b: Hydro(os.path.join(case[c], "constant", "hydroData", b)) for b in BODIES} for c in CASES}
    R = {c: {b: read_motion(case[c], b) for b in BODIES} for c in CASES}
    hw, hc = H["wamit"]["float"], H["capytaine"]["float"]

    # -- The two cases compare hydrodynamics only: same bodies, same PTO, same grid ------------------------------
    bw, bc = bodies_of(case["wamit"]), bodies_of(case["capytaine"])
    check(bw == bc, "setup: both cases have the same mass, inertia, centre of mass, reference point and PTO "
          f"(float {bw['float']['mass']:g} kg, spar {bw['spar']['mass']:g} kg, relative heave damper)")
    n = len(hw.omega)
    same_grid = all(len(H[c][b].omega) == n and np.max(np.abs(H[c][b].omega - hw.omega)) <= 1e-5
                    for c in CASES for b in BODIES)
    same_dirs = all(list(H[c][b].directions) == [0.0] for c in CASES for b in BODIES)
    dw = np.max(np.abs(hc.omega - hw.omega)) if len(hc.omega) == n else float("inf")
    check(same_grid and same_dirs and n == 260,
          f"setup: all four databases hold the same {n} frequencies (WAMIT's 2 pi / T within {dw:.1e} rad/s of "
          f"Capytaine's) and one heading, 0 degrees (Capytaine's 0 rad)")
    omegas_ok = all(len(R[c][b][0]) == n and np.max(np.abs(R[c][b][0] - hw.omega)) <= 1e-5
                    for c in CASES for b in BODIES)
    phase_col = max(R[c][b][2] for c in CASES for b in BODIES)
    check(omegas_ok and phase_col <= 1e-6,
          f"setup: both cases solved the {n} frequencies; the motion files' phase column is arg(re + i im) in "
          f"degrees (worst {phase_col:.1e} deg)")
    if not (same_grid and omegas_ok):
        print(f"{check.passed} passed, {check.failed} failed")
        return 1
    w = hw.omega
    h3 = hw.i("heave")

    # -- WAMIT's conversion, against its files worked by hand ---------------------------------------------------
    rho, g = float(hw.meta.get("rho")), float(hw.meta.get("g"))
    ulen = float(hw.meta.get("ulen", 1.0))
    wam = os.path.join(case["wamit"], "wamit")
    worst_ab, count = 0.0, 0
    for row in read_wamit_numeric(os.path.join(wam, "rm3.1")):
        per, i, j = row[0], int(row[1]), int(row[2])
        if per <= 0 or (i, j) != (3, 3):
            continue
        om = 2 * math.pi / per
        k = int(np.argmin(np.abs(w - om)))
        a33 = row[3] * rho * ulen ** 3
        b33 = row[4] * rho * om * ulen ** 3
        worst_ab = max(worst_ab, abs(hw.A[k, h3, h3] - a33) / abs(a33), abs(hw.B[k, h3, h3] - b33) / abs(b33))
        count += 1
    check(count == n and worst_ab <= TOL_WAMIT_AB,
          f"WAMIT conversion: float A33 = rho Abar33, B33 = rho omega Bbar33 (rm3.1, omega = 2 pi / T) at "
          f"{count} periods, worst {worst_ab:.1e} (<= {TOL_WAMIT_AB:g})")
    worst_x, count = 0.0, 0
    for row in read_wamit_numeric(os.path.join(wam, "rm3.3")):
        per, beta, i, mod, pha = row[0], row[1], int(row[2]), row[3], row[4]
        if i != 3 or beta != 0.0:
            continue
        k = int(np.argmin(np.abs(w - 2 * math.pi / per)))
        x3 = rho * g * ulen ** 2 * mod * np.exp(1j * math.radians(pha))
        worst_x = max(worst_x, abs(hw.X[0, k, h3] - x3) / abs(x3))
        count += 1
    check(count == n and worst_x <= TOL_WAMIT_X,
          f"WAMIT conversion: float X3 = rho g Mod exp(i Pha pi/180) (rm3.3's phase in degrees, exp(+i omega t) "
          f"kept) at {count} periods, worst {worst_x:.1e} (<= {TOL_WAMIT_X:g})")

    # -- The comparison band ----------------------------------------------------------------------------------------
    xw, xc = hw.X[0, :, h3], hc.X[0, :, hc.i("heave")]
    band = np.abs(xw) >= BAND_FRACTION * np.max(np.abs(xw))
    lo, hi = w[band].min(), w[band].max()
    bandtxt = f"{lo:.2f}-{hi:.2f} rad/s"

    # -- Physics in each database: Haskind -------------------------------------------------------------------------
    for c in CASES:
        hb = H[c]["float"]
        i3 = hb.i("heave")
        b33 = hb.B[:, i3, i3]
        x3 = hb.X[0, :, i3]
        m = band & (b33 >= HASKIND_FRACTION * b33[band].max())
        rel = np.abs(w ** 3 * np.abs(x3) ** 2 / (2 * rho * g ** 3) / b33 - 1)
        k = int(np.argmax(np.where(m, rel, -1)))
        check(rel[m].max() <= TOL_HASKIND[c],
              f"physics ({c}): float Haskind relation B33 = omega^3 |X3|^2 / (2 rho g^3) where B33 >= "
              f"{HASKIND_FRACTION:.0%} of its peak ({w[m].min():.2f}-{w[m].max():.2f} rad/s): worst {rel[m].max():.2%} "
              f"at {w[k]:.2f} rad/s (<= {TOL_HASKIND[c]:.0%})")

    # -- Cross-code: the float's heave terms ---------------------------------------------------------------------
    i3c = hc.i("heave")
    aw, ac = hw.A[:, h3, h3], hc.A[:, i3c, i3c]
    e = np.abs(ac - aw) / np.abs(aw)
    k = int(np.argmax(np.where(band, e, -1)))
    check(e[band].max() <= TOL_A33,
          f"cross-code float A33 over {bandtxt} (|X3| >= {BAND_FRACTION:.0%} of peak): worst {e[band].max():.2%} at "
          f"{w[k]:.2f} rad/s, median {np.median(e[band]):.2%} (<= {TOL_A33:.0%}); not asserted above: "
          f"{e.max():.1%} at {w[int(np.argmax(e))]:.2f}")

    bw3, bc3 = hw.B[:, h3, h3], hc.B[:, i3c, i3c]
    peak = bw3[band].max()
    near = band & (bw3 >= B33_PEAK_FRACTION * peak)
    e = np.abs(bc3 - bw3) / bw3
    k = int(np.argmax(np.where(near, e, -1)))
    check(e[near].max() <= TOL_B33_NEAR_PEAK,
          f"cross-code float B33 where >= {B33_PEAK_FRACTION:.0%} of its peak {peak:.3e} N s/m "
          f"({w[near].min():.2f}-{w[near].max():.2f} rad/s): worst {e[near].max():.2%} at {w[k]:.2f} rad/s "
          f"(<= {TOL_B33_NEAR_PEAK:.0%})")
    ep = np.abs(bc3 - bw3) / peak
    k = int(np.argmax(np.where(band, ep, -1)))
    check(ep[band].max() <= TOL_B33_OF_PEAK,
          f"cross-code float B33 over {bandtxt}: worst |difference| {ep[band].max():.2%} of the peak at "
          f"{w[k]:.2f} rad/s (<= {TOL_B33_OF_PEAK:.0%})")

    ea = np.abs(np.abs(xc) - np.abs(xw)) / np.abs(xw)
    k = int(np.argmax(np.where(band, ea, -1)))
    check(ea[band].max() <= TOL_X3_AMPLITUDE,
          f"cross-code float |X3| over {bandtxt}: worst {ea[band].max():.2%} at {w[k]:.2f} rad/s, median "
          f"{np.median(ea[band]):.2%} (<= {TOL_X3_AMPLITUDE:.0%})")
    ephase = np.abs(wrap(deg(xc) - deg(xw)))
    k = int(np.argmax(np.where(band, ephase, -1)))
    check(ephase[band].max() <= TOL_X3_PHASE_DEG,
          f"cross-code float X3 phase (WAMIT as written, Capytaine conjugated) over {bandtxt}, where it turns from "
          f"{deg(xw[band]).min():.1f} to {deg(xw[band]).max():.1f} deg: worst {ephase[band].max():.2f} deg at "
          f"{w[k]:.2f} rad/s (<= {TOL_X3_PHASE_DEG:g})")
    eun = np.abs(wrap(deg(np.conj(xc)) - deg(xw)))
    check(eun[band].max() >= 10 * TOL_X3_PHASE_DEG,
          f"cross-code float X3 phase without the conjugation (Capytaine's exp(-i omega t) as in the file): worst "
          f"{eun[band].max():.1f} deg (must exceed {10 * TOL_X3_PHASE_DEG:g}: the check tells the conventions apart)")

    # -- SOURCE.txt's quoted numbers ------------------------------------------------------------------------------
    k = int(np.argmin(np.abs(w - 0.5)))
    texts, ok = [], True
    for label, body, rdof, cbody, cdof, qw, qc, prec in QUOTED:
        got = []
        for c in CASES:
            hb = H[c][body]
            mat = hb.A if cbody == body else hb.cross[cbody][0]
            got.append(mat[k, hb.i(rdof), H[c][cbody].i(cdof)])
        good = abs(got[0] / qw - 1) <= prec and abs(got[1] / qc - 1) <= prec
        ok &= good
        texts.append(f"{label} {got[0]:.4g} vs {got[1]:.4g}")
    a15 = [H[c]["float"].A[k, H[c]["float"].i("surge"), H[c]["float"].i("pitch")] for c in CASES]
    d15 = abs(a15[1] - a15[0]) / abs(a15[0])
    ok &= 0.2 <= d15 <= 0.4
    texts.append(f"A15 {a15[0]:.4g} vs {a15[1]:.4g} ({d15:.0%} apart, '~30 %')")
    check(ok, "SOURCE.txt's numbers at omega = 0.5 rad/s (WAMIT vs Capytaine, as quoted): " + "; ".join(texts))

    # -- Spar and cross-body heave terms: sign and order of magnitude only ------------------------------------------
    terms = [("spar A33", lambda h, c: h["spar"].A[:, h["spar"].i("heave"), h["spar"].i("heave")]),
             ("spar B33", lambda h, c: h["spar"].B[:, h["spar"].i("heave"), h["spar"].i("heave")]),
             ("spar X3", lambda h, c: h["spar"].X[0, :, h["spar"].i("heave")]),
             ("cross A39 (float row)", lambda h, c: h["float"].cross["spar"][0][:, h["float"].i("heave"),
                                                                                h["spar"].i("heave")]),
             ("cross B39 (float row)", lambda h, c: h["float"].cross["spar"][1][:, h["float"].i("heave"),
                                                                                h["spar"].i("heave")]),
             ("cross A93 (spar row)", lambda h, c: h["spar"].cross["float"][0][:, h["spar"].i("heave"),
                                                                               h["float"].i("heave")]),
             ("cross B93 (spar row)", lambda h, c: h["spar"].cross["float"][1][:, h["spar"].i("heave"),
                                                                               h["float"].i("heave")])]
    for label, get in terms:
        tw, tc = get(H["wamit"], "wamit"), get(H["capytaine"], "capytaine")
        sig = np.abs(tw) >= SIGN_FRACTION * np.max(np.abs(tw))
        if np.iscomplexobj(tw):  # complex: "the same sign" = phases within 90 degrees
            same = np.all(np.abs(wrap(deg(tc[sig]) - deg(tw[sig]))) < 90)
            spread = f"phases within {np.abs(wrap(deg(tc[sig]) - deg(tw[sig]))).max():.1f} deg"
        else:
            same = np.all(np.sign(tc[sig]) == np.sign(tw[sig]))
            spread = f"pointwise ratio {np.min(tc[sig] / tw[sig]):.2f}-{np.max(tc[sig] / tw[sig]):.2f}"
        ratio = np.max(np.abs(tc)) / np.max(np.abs(tw))
        check(same and 1 / PEAK_FACTOR <= ratio <= PEAK_FACTOR,
              f"sign/magnitude {label}: sign {'agrees' if same else 'DIFFERS'} at the {sig.sum()} frequencies "
              f">= {SIGN_FRACTION:.0%} of peak, peak ratio Capytaine/WAMIT {ratio:.2f} (within a factor "
              f"{PEAK_FACTOR:g}); {spread}, not asserted")

    # -- RAOs -------------------------------------------------------------------------------------------------------
    for c in CASES:
        for body, wmax in (("float", LONG_WAVE_FLOAT), ("spar", LONG_WAVE_SPAR)):
            om, x, _ = R[c][body]
            m = om <= wmax + 1e-9
            amp = np.abs(np.abs(x["heave"][m]) - 1).max()
            ph = np.abs(deg(x["heave"][m])).max()
            check(amp <= TOL_LONG_AMPLITUDE and ph <= TOL_LONG_PHASE_DEG,
                  f"physics ({c}): {body} heave RAO in long waves (omega <= {wmax:g} rad/s, {m.sum()} frequencies): "
                  f"| |X3| - 1 | <= {amp:.1e} (<= {TOL_LONG_AMPLITUDE:g}), |phase| <= {ph:.3f} deg "
                  f"(<= {TOL_LONG_PHASE_DEG:g})")
        om, x, _ = R[c]["float"]
        m = om <= LONG_WAVE_SPAR + 1e-9
        ph = np.abs(wrap(deg(x["surge"][m]) + 90)).max()
        check(ph <= TOL_SURGE_PHASE_DEG,
              f"physics ({c}): float surge RAO phase in long waves (omega <= {LONG_WAVE_SPAR:g} rad/s) within "
              f"{ph:.3f} deg of -90 (<= {TOL_SURGE_PHASE_DEG:g}; +90 would be exp(-i omega t))")

    fw, fc = R["wamit"]["float"][1]["heave"], R["capytaine"]["float"][1]["heave"]
    m = np.abs(fw) >= RAO_MIN
    e = np.abs(fc - fw) / np.abs(fw)
    k = int(np.argmax(np.where(m, e, -1)))
    tail = (np.abs(fw) >= 0.05) & ~m
    check(e[m].max() <= TOL_RAO,
          f"cross-code float heave RAO where |X3| >= {RAO_MIN:g} m/m ({w[m].min():.2f}-{w[m].max():.2f} rad/s): "
          f"worst complex difference {e[m].max():.2%} at {w[k]:.2f} rad/s, median {np.median(e[m]):.2%} "
          f"(<= {TOL_RAO:.0%}); not asserted, 0.05 <= |X3| < {RAO_MIN:g}: {e[tail].max():.1%}")

    sw, sc = R["wamit"]["spar"][1]["heave"], R["capytaine"]["spar"][1]["heave"]
    m = np.abs(sw) >= 0.1
    r = np.abs(sc[m]) / np.abs(sw[m])
    check(np.all((r >= 1 / PEAK_FACTOR) & (r <= PEAK_FACTOR)),
          f"sign/magnitude spar heave RAO where |X3| >= 0.1 m/m ({w[m].min():.2f}-{w[m].max():.2f} rad/s): "
          f"|ratio| {r.min():.2f}-{r.max():.2f} (within a factor {PEAK_FACTOR:g}), phases within "
          f"{np.abs(wrap(deg(sc[m]) - deg(sw[m]))).max():.1f} deg, not asserted")

    print(f"{check.passed} passed, {check.failed} failed")
    return 1 if check.failed else 0


if __name__ == "__main__":
    sys.exit(main())
