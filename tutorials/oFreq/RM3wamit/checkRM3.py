#!/usr/bin/env python3
"""The RM3wamit tutorial's own check: physics that holds whatever the mesh, read from the case's output.

    python3 checkRM3.py CASE

1. Long waves: both bodies heave with the wave, |X3| within 2 % of 1 and its phase within 2 degrees of 0 at
   the frequencies up to 0.1 rad/s.
2. The power the PTO absorbs, P = 1/2 c omega^2 |X3_float - X3_spar|^2 per unit wave amplitude squared, is
   positive and at most the bound of a heaving axisymmetric system, rho g^3 / (4 omega^3) (capture width
   lambda / 2 pi), at every frequency.
3. The database: the float's heave radiation damping and excitation satisfy the Haskind energy relation of an
   axisymmetric body in deep water, B33 = omega^3 |X3|^2 / (2 rho g^3), within 2 % up to 3 rad/s. This ties the
   importer's two conversions, B = Bbar rho omega and X = Xbar rho g, to each other.
4. Head seas on axisymmetric bodies: the largest sway, roll and yaw over the frequencies stay below 1 % of
   the largest surge (translations) and pitch (rotations); what remains is the meshes' small asymmetry.
Exit status 0 when every check passes; the last line sums up.
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "tests", "python"))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "python"))
from ofreq import foamdict  # noqa: E402
import random_cases  # noqa: E402

RHO, G, C_PTO = 1000.0, 9.81, 1.2e6


def main():
    case = sys.argv[1] if len(sys.argv) > 1 else "."
    runs = []
    for _name, _value, files in random_cases.read_output(case):
        m = files["motion"]
        body = lambda b: np.array([complex(*c) for c in m[b]["value"][0]])  # noqa: E731  heading 0
        runs.append((float(m["frequency"]), body("float"), body("spar")))
    runs.sort(key=lambda r: r[0])
    w = np.array([r[0] for r in runs])
    xf = np.array([r[1] for r in runs])
    xs = np.array([r[2] for r in runs])
    failures = []

    def check(ok, text):
        print(("ok    " if ok else "FAIL  ") + text)
        if not ok:
            failures.append(text)

    check(len(w) == 260, "%d frequencies solved, %.4g to %.4g rad/s" % (len(w), w[0], w[-1]))
    low = w <= 0.1 + 1e-9
    for name, x in (("float", xf), ("spar", xs)):
        amp, pha = np.abs(x[low, 2]), np.degrees(np.angle(x[low, 2]))
        check(np.all(np.abs(amp - 1) <= 0.02) and np.all(np.abs(pha) <= 2),
              "%s heave in long waves (omega <= 0.1 rad/s): |X3| %.4f to %.4f, phase %.2f to %.2f deg" %
              (name, amp.min(), amp.max(), pha.min(), pha.max()))

    power = 0.5 * C_PTO * w ** 2 * np.abs(xf[:, 2] - xs[:, 2]) ** 2
    bound = RHO * G ** 3 / (4 * w ** 3)
    k = int(np.argmax(power / bound))
    check(np.all(power >= 0) and np.all(power <= bound),
          "PTO power at most the heave bound rho g^3/(4 omega^3): largest fraction %.3f at %.3g rad/s (%.4g kW/m^2)"
          % (power[k] / bound[k], w[k], power[k] / 1e3))

    d = foamdict.parse_file(os.path.join(case, "constant", "hydroData", "float"))
    dw = np.array(d["frequencies"], float)
    b33 = np.array(d["damping"], float)[:, 2, 2]
    x3 = np.array(d["excitation"], float)[0, :, 2, :]
    haskind = dw ** 3 * (x3[:, 0] ** 2 + x3[:, 1] ** 2) / (2 * RHO * G ** 3)
    band = dw <= 3 + 1e-9
    rel = np.abs(haskind[band] / b33[band] - 1)
    check(rel.max() <= 0.02, "float heave Haskind relation up to 3 rad/s: worst %.2e at %.3g rad/s"
          % (rel.max(), dw[band][np.argmax(rel)]))

    worst = 0.0
    for x in (xf, xs):
        a = np.abs(x).max(axis=0)  # each DOF's largest response over the frequencies
        worst = max(worst, a[1] / a[0], max(a[3], a[5]) / a[4])
    check(worst <= 0.01, "head seas: the largest sway, roll and yaw at most %.1e of the largest surge and pitch"
          % worst)

    if failures:
        print("checkRM3: %d check(s) FAILED" % len(failures))
        return 1
    print("checkRM3: all checks passed (float heave %.4f at %.3g rad/s, PTO at most %.2f of the heave bound)"
          % (abs(xf[0, 2]), w[0], power[k] / bound[k]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
