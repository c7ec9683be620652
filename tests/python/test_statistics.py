#!/usr/bin/env python3
"""Response statistics in sea states, against computations written here from the definitions.

On the twoBody tutorial with two sea states (a long-crested JONSWAP with a duration, a short-crested
Pierson-Moskowitz with cos^2s spreading):
1. The spectral moments m0 m1 m2 m4, rms, significant amplitude, Tz and the most probable maximum of every body
   DOF (motion, velocity, acceleration) agree to 1e-8 with this file's own: the wave spectra written out from
   DNV-RP-C205 (JONSWAP normalised numerically here to 4 sqrt(m0) = Hs), the cos^2s weights normalised over the
   case's directions, the motions of the numpy implementation of the seed's equations, and numpy's trapezoid.
2. A time-domain realisation: a 3-hour random-phase record of the barge's heave in the long-crested sea,
   x(t) = sum_i a_i |X_i| cos(omega_i t + phi_i + arg X_i) with a_i = sqrt(2 S_i d omega_i) at the case's
   frequencies (d omega_i its trapezoid weights), is sampled every 0.25 s. Its standard deviation must match
   oFreq's rms to 3 %: the cross terms between components decay like 1 / (T d omega) = 1 / (10800 s * 0.049 rad/s)
   = 0.2 %, and the sampling adds less. Its significant amplitude from zero up-crossings (the mean of the highest
   third of the crest-to-trough heights, halved) must match 2 sqrt(m0) to 10 %: that is the Rayleigh
   (narrow-band) estimate, and a heave response this narrow sits within a few per cent of it; 10 % also covers
   the sampling error of ~1300 waves.

    test_statistics.py --ofreq BUILD/oFreq
Ends with 'N passed, M failed'.
"""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "..", "python"))
import eom_reference as ref  # noqa: E402
from ofreq import foamdict  # noqa: E402

TOP = os.path.dirname(os.path.dirname(HERE))
WAVES = """FoamFile { version 2.0; format ascii; class dictionary; object waves; }
storm { spectrum JONSWAP; Hs 4.0; Tp 10.0; gamma 3.3; heading 0; duration 10800; }
swell { spectrum PiersonMoskowitz; Hs 2; Tp 14; heading 60; spreading 2; }
"""


def pm(w, hs, tp):
    """DNV-RP-C205 3.5.5.1: 5/16 Hs^2 wp^4 w^-5 exp(-5/4 (w/wp)^-4)."""
    wp = 2 * np.pi / tp
    w = np.asarray(w, float)
    return 5.0 / 16.0 * hs ** 2 * wp ** 4 * w ** -5 * np.exp(-1.25 * (w / wp) ** -4)


def jonswap(w, hs, tp, gamma):
    """DNV-RP-C205 3.5.5.2 with sigma 0.07 / 0.09, normalised here so that 4 sqrt(m0) = Hs."""
    wp = 2 * np.pi / tp

    def shape(x):
        sigma = np.where(x <= wp, 0.07, 0.09)
        return pm(x, hs, tp) * gamma ** np.exp(-0.5 * ((x - wp) / (sigma * wp)) ** 2)

    # to 200 omega_p: the omega^-5 tail beyond holds 5/4 200^-4 = 8e-10 of m0
    fine = np.geomspace(0.05 * wp, 200 * wp, 2000001)
    norm = (hs ** 2 / 16) / np.trapezoid(shape(fine), fine)
    return norm * shape(np.asarray(w, float))


def weights(directions, heading, s):
    d = np.radians((np.asarray(directions) - heading + 180) % 360 - 180)
    if s == 0:
        return (np.abs(d) < 1e-9).astype(float)
    w = np.where(np.abs(d) < np.pi / 2, np.cos(d) ** (2 * s), 0.0)
    return w / w.sum()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--ofreq", required=True)
    a = ap.parse_args()
    passed = failed = 0

    def check(ok, what):
        nonlocal passed, failed
        if not ok:
            print("FAIL " + what)
        passed, failed = passed + bool(ok), failed + (not ok)

    with tempfile.TemporaryDirectory(prefix="oFreq-stats-") as tmp:
        case_dir = os.path.join(tmp, "twoBody")
        src = os.path.join(TOP, "tutorials", "oFreq", "twoBody")
        for part in ("constant", "system"):
            shutil.copytree(os.path.join(src, part), os.path.join(case_dir, part))
        cd = os.path.join(case_dir, "system", "controlDict")
        text = open(cd).read().replace("writePrecision  10;", "writePrecision  17;")
        open(cd, "w").write(text.replace("(motion velocity acceleration)", "(motion velocity acceleration statistics)"))
        open(os.path.join(case_dir, "constant", "waves"), "w").write(WAVES)
        r = subprocess.run([a.ofreq, "-case", case_dir], capture_output=True, text=True)
        if r.returncode != 0:
            print("FAIL oFreq: " + r.stderr)
            print("0 passed, 1 failed")
            return 1
        open(cd, "w").write(text)
        case = ref.read_case(case_dir)
        solved = ref.solve_case(case)
        w = np.array([s["frequency"] for s in solved])
        order = np.argsort(w)
        seas = {"storm": (jonswap(w, 4.0, 10.0, 3.3), weights(case.directions, 0, 0), 10800.0),
                "swell": (pm(w, 2.0, 14.0), weights(case.directions, 60, 2), 0.0)}
        for sea, (S, wt, duration) in seas.items():
            for q in ("motion", "velocity", "acceleration"):
                got = foamdict.parse_file(os.path.join(case_dir, "postProcessing", "statistics", sea, q))
                for body in case.bodies:
                    x = np.array([s[q][body.name] for s in solved])  # (Nf, Nd, n)
                    sx = np.einsum("d,fdn->fn", wt, np.abs(x) ** 2) * S[:, None]
                    m = {k: np.trapezoid((w[order] ** k)[:, None] * sx[order], w[order], axis=0) for k in (0, 1, 2, 4)}
                    want = {"m0": m[0], "m1": m[1], "m2": m[2], "m4": m[4], "rms": np.sqrt(m[0]),
                            "significantAmplitude": 2 * np.sqrt(m[0]),
                            "Tz": np.where(m[2] > 0, 2 * np.pi * np.sqrt(m[0] / np.where(m[2] > 0, m[2], 1)), 0)}
                    if duration:
                        tz = np.where(want["Tz"] > 0, want["Tz"], 1.0)  # no response: Tz and the maximum are 0
                        want["mostProbableMaximum"] = np.where(want["Tz"] > 0, np.sqrt(2 * m[0] * np.log(duration / tz)), 0)
                    for key, value in want.items():
                        g = np.array(got[body.name][key])
                        scale = np.abs(value).max()
                        check(np.abs(g - value).max() <= 1e-8 * max(scale, 1e-300),
                              "%s %s %s %s: expected %s, oFreq %s" % (sea, q, body.name, key, value, g))
        # 2. the time-domain realisation of the barge's heave in the storm
        S, wt, _ = seas["storm"]
        heave = np.array([s["motion"]["barge"][0, 2] for s in solved])  # heading 0 is direction 0
        ws, xs, Ss = w[order], heave[order], S[order]
        dw = np.diff(np.concatenate([[ws[0]], (ws[1:] + ws[:-1]) / 2, [ws[-1]]]))
        amp = np.sqrt(2 * Ss * dw)
        rng = np.random.default_rng(20261214)
        phase = rng.uniform(0, 2 * np.pi, len(ws))
        t = np.arange(0, 10800, 0.25)
        record = np.zeros_like(t)
        for k in range(len(ws)):
            record += amp[k] * np.abs(xs[k]) * np.cos(ws[k] * t + phase[k] + np.angle(xs[k]))
        stats = foamdict.parse_file(os.path.join(case_dir, "postProcessing", "statistics", "storm", "motion"))
        rms = stats["barge"]["rms"][2]
        sig = stats["barge"]["significantAmplitude"][2]
        check(abs(record.std() - rms) <= 0.03 * rms, "time domain: record std %.4f vs oFreq rms %.4f" % (record.std(), rms))
        up = np.where((record[:-1] < 0) & (record[1:] >= 0))[0]
        heights = np.array([record[i:j].max() - record[i:j].min() for i, j in zip(up[:-1], up[1:])])
        third = np.sort(heights)[-len(heights) // 3:].mean() / 2
        check(abs(third - sig) <= 0.10 * sig,
              "time domain: significant amplitude of %d waves %.4f vs oFreq %.4f" % (len(heights), third, sig))
        print("time domain: std %.4f (oFreq rms %.4f), H1/3/2 %.4f (oFreq %.4f) over %d waves"
              % (record.std(), rms, third, sig, len(heights)))
    print("%d passed, %d failed" % (passed, failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
