#!/usr/bin/env python3
"""Checks the RM3capytaine result (postProcessing/motion/{float,spar}.dat) against physics and Capytaine.

    python3 checkRM3.py [CASE]

Physics (no reference numbers needed; exp(+i omega t), head seas travelling along +x):
  1. long waves lift both bodies with the surface: |heave| within 2 % of 1 m/m, phase within 2 deg of 0;
  2. long waves carry free-floating bodies along the water particles' orbit: |surge| within 2 % of 1 m/m and
     phase within 2 deg of -90 deg (the horizontal excursion lags the elevation by a quarter period in
     exp(+i omega t); without the importer's conjugation it would be +90);
  3. long waves tilt both bodies with the surface slope: |pitch| within 5 % of k = omega^2 / g rad/m, phase
     within 2 deg of +90 deg;
     (1-3 at the three lowest frequencies, omega <= 0.06 rad/s, wavelength >= 17 km);
  4. a head sea on an axisymmetric pair: |sway|, |roll|, |yaw| below 1e-6 at every frequency;
  5. the PTO absorbs no more than a heaving axisymmetric system can: P = c omega^2 |X3f - X3s|^2 / 2 at most
     J lambda / (2 pi) = rho g^3 / (4 omega^3) per unit wave amplitude squared, at every frequency.
Independent code:
  6. Capytaine's own RAO of the same inputs (reference/capytaineRAO.csv, makeReference.py), conjugated to
     exp(+i omega t): every DOF of both bodies at 52 frequencies, to 1e-8 relative on entries above 1e-3 of the
     body's largest motion at that frequency (below: 1e-11 of it). The solve agrees to round-off (the ctest
     capytaineValidation shows 1e-14); the bound is set by the 10 significant digits oFreq writes by default
     (up to 5e-10 of each part, 1e-9 of an entry whose parts differ much in size).
  7. the PTO's mean absorbed power, the wave energy flux and the capture width in the operational sea state of
     constant/waves, against P = int 2 S 1/2 c omega^2 |X3f - X3s|^2 d omega with the JONSWAP spectrum written out
     here (DNV-RP-C205), to 1e-6.
"""
import csv
import os
import sys

import numpy as np

RHO, G = 1000.0, 9.81  # the dataset's rho and g
PTO = 1.2e6            # N s/m, constant/forces
BODIES = {"float": "rm3_float", "spar": "rm3_spar"}
DOFS = ["surge", "sway", "heave", "roll", "pitch", "yaw"]


def read_motion(case, body):
    """omega -> {dof: complex} from postProcessing/motion/<body>.dat (one heading)."""
    out = {}
    with open(os.path.join(case, "postProcessing", "motion", body + ".dat")) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            w, beta, dof, amp, phase, re, im = line.split()
            if float(beta) != 0:
                raise SystemExit(f"{body}.dat: heading {beta}, expected only 0")
            out.setdefault(float(w), {})[dof] = complex(float(re), float(im))
    return out


def main(case):
    x = {b: read_motion(case, b) for b in BODIES}
    omegas = np.array(sorted(x["float"]))
    failures = []
    print(f"RM3capytaine: {len(omegas)} frequencies from {omegas[0]:g} to {omegas[-1]:g} rad/s, heading 0\n")

    def check(ok, text):
        print(("  ok    " if ok else "  FAIL  ") + text)
        if not ok:
            failures.append(text)

    low = omegas[:3]
    print(f"long-wave limits at omega = {', '.join(f'{w:g}' for w in low)} rad/s:")
    for b in BODIES:
        for w in low:
            h, s, p = x[b][w]["heave"], x[b][w]["surge"], x[b][w]["pitch"]
            k = w * w / G
            check(abs(abs(h) - 1) <= 0.02 and abs(np.degrees(np.angle(h))) <= 2,
                  f"{b:5s} heave |X3| = {abs(h):.5f} (1 +- 2 %), phase {np.degrees(np.angle(h)):+.3f} deg (0 +- 2)")
            check(abs(abs(s) - 1) <= 0.02 and abs(np.degrees(np.angle(s)) + 90) <= 2,
                  f"{b:5s} surge |X1| = {abs(s):.5f} (1 +- 2 %), phase {np.degrees(np.angle(s)):+.3f} deg (-90 +- 2)")
            check(abs(abs(p) / k - 1) <= 0.05 and abs(np.degrees(np.angle(p)) - 90) <= 2,
                  f"{b:5s} pitch |X5| / k = {abs(p) / k:.5f} (1 +- 5 %), phase {np.degrees(np.angle(p)):+.3f} deg (+90 +- 2)")

    print("\nhead seas on axisymmetric bodies:")
    for b in BODIES:
        worst = max(abs(x[b][w][d]) for w in omegas for d in ("sway", "roll", "yaw"))
        check(worst < 1e-6, f"{b:5s} largest |sway|, |roll|, |yaw| = {worst:.2e} (< 1e-6)")

    print("\nPTO power against the heave capture-width limit lambda / (2 pi):")
    ratio = np.array([0.5 * PTO * w * w * abs(x["float"][w]["heave"] - x["spar"][w]["heave"]) ** 2
                      / (RHO * G ** 3 / (4 * w ** 3)) for w in omegas])
    k = int(np.argmax(ratio))
    check(ratio.max() <= 1.0, f"largest P / P_max = {ratio.max():.3f} at omega = {omegas[k]:g} rad/s (<= 1)")

    print("\nCapytaine's own RAO (reference/capytaineRAO.csv, conjugated):")
    ref = {}
    with open(os.path.join(case, "reference", "capytaineRAO.csv")) as f:
        for r in csv.DictReader(line for line in f if not line.startswith("#")):
            ref.setdefault(float(r["omega"]), {})[r["dof"]] = complex(float(r["re"]), float(r["im"]))
    worst, where, compared = 0.0, "", 0
    for w, values in sorted(ref.items()):
        k = int(np.argmin(abs(omegas - w)))
        if abs(omegas[k] - w) > 1e-9 * w:
            check(False, f"no oFreq frequency at omega = {w!r}")
            continue
        for b, prefix in BODIES.items():
            mine = np.array([x[b][omegas[k]][d] for d in DOFS])
            theirs = np.conj([values[f"{prefix}__{d.capitalize()}"] for d in DOFS])
            scale = np.max(np.abs(theirs))
            for d, a, c in zip(DOFS, mine, theirs):
                err = abs(a - c) / max(abs(c), 1e-3 * scale)
                compared += 1
                if err > worst:
                    worst, where = err, f"omega {w:g}, {b} {d}: oFreq {a:.10g}, Capytaine {c:.10g}"
    check(worst <= 1e-8, f"{compared} entries, worst relative difference {worst:.1e} (<= 1e-8) at {where}")

    print("\nabsorbed power in the operational sea state (constant/waves: JONSWAP Hs 2.5 m, Tp 8 s, gamma 3.3):")
    # Independent of oFreq's power code: DNV-RP-C205's JONSWAP written out here, normalised numerically to
    # 4 sqrt(m0) = Hs, and P = int 2 S(omega) 1/2 c omega^2 |X3f - X3s|^2 d omega by the trapezoidal rule over
    # the case's frequencies, with the RAOs oFreq wrote (checked above against Capytaine's own).
    wp, hs, gamma = 2 * np.pi / 8.0, 2.5, 3.3

    def jonswap(w):
        w = np.asarray(w, float)
        sigma = np.where(w <= wp, 0.07, 0.09)
        pm = 5 / 16 * hs ** 2 * wp ** 4 * w ** -5 * np.exp(-1.25 * (w / wp) ** -4)
        return pm * gamma ** np.exp(-0.5 * ((w - wp) / (sigma * wp)) ** 2)

    fine = np.geomspace(0.05 * wp, 200 * wp, 2000001)
    norm = hs ** 2 / 16 / np.trapezoid(jonswap(fine), fine)
    p1 = np.array([0.5 * PTO * w * w * abs(x["float"][w]["heave"] - x["spar"][w]["heave"]) ** 2 for w in omegas])
    expected = np.trapezoid(2 * norm * jonswap(omegas) * p1, omegas)
    flux = np.trapezoid(RHO * G * G * norm * jonswap(omegas) / (2 * omegas), omegas)
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "python"))
    from ofreq import foamdict
    d = foamdict.parse_file(os.path.join(case, "postProcessing", "statistics", "operational", "power"))
    got = {"energyFlux": d["energyFlux"], "power": d["pto"]["power"], "captureWidth": d["pto"]["captureWidth"]}
    check(abs(got["power"] - expected) <= 1e-6 * expected,
          f"mean absorbed power {got['power'] / 1e3:.3f} kW (independent: {expected / 1e3:.3f} kW)")
    check(abs(got["energyFlux"] - flux) <= 1e-6 * flux,
          f"wave energy flux {got['energyFlux'] / 1e3:.3f} kW/m (independent: {flux / 1e3:.3f} kW/m)")
    check(abs(got["captureWidth"] - expected / flux) <= 1e-6 * expected / flux,
          f"capture width {got['captureWidth']:.4f} m (independent: {expected / flux:.4f} m)")

    print(f"\n{'all checks passed' if not failures else f'{len(failures)} checks failed'}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "."))
