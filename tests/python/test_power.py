#!/usr/bin/env python3
"""Absorbed power of a relative heave damper against P = 1/2 c omega^2 |X1 - X2|^2.

Two heave bodies, each on a spring to the ground, pushed by different active forces, with a relative damper
c = 300 N s/m between them (reactive damping c on each heave, crossBody -c each way) and a second absorber made of
a damper on body 1 alone (P = 1/2 c1 omega^2 |X1|^2). The motions come from the numpy implementation of the
seed's equations; the power formula is applied here. Also the capture width P / (rho g^2 / (4 omega)).

    test_power.py --ofreq BUILD/oFreq
Ends with 'N passed, M failed'.
"""
import argparse
import os
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "..", "python"))
import eom_reference as ref  # noqa: E402
from ofreq import foamdict  # noqa: E402

H = "FoamFile { version 2.0; format ascii; class dictionary; object %s; }\n"
C, C1, RHO, G = 300.0, 40.0, 1000.0, 9.81


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--ofreq", required=True)
    a = ap.parse_args()
    passed = failed = 0
    with tempfile.TemporaryDirectory(prefix="oFreq-power-") as case:
        files = {
            "system/controlDict": "frequencies (0.5 1 1.5 2.5); directions (0 30); writePrecision 17;\n"
                                  "outputs (motion power);\n",
            "constant/bodies": "one { mass 100; inertia (1 0 0 1 0 1); centreOfMass (0 0 0); dofs (heave); forces (k1 push1 pto own); "
                               "crossBodyForces { ptoToTwo two; } }\n"
                               "two { mass 60; inertia (1 0 0 1 0 1); centreOfMass (3 0 0); dofs (heave); forces (k2 push2 pto); "
                               "crossBodyForces { ptoToOne one; } }\n",
            "constant/forces": "k1 { type reactive; stiffness ((900)); }\nk2 { type reactive; stiffness ((250)); }\n"
                               "push1 { type active; values { heave (100 20); } }\n"
                               "push2 { type active; values { heave (-30 70); } }\n"
                               "pto { type reactive; damping ((%r)); }\n"
                               "ptoToTwo { type crossBody; damping ((%r)); }\nptoToOne { type crossBody; damping ((%r)); }\n"
                               "own { type reactive; damping ((%r)); }\n" % (C, -C, -C, C1),
            "constant/power": "rho %r; g %r;\nrelative { forces (pto ptoToTwo ptoToOne); }\nsingle { forces (own); }\n" % (RHO, G),
        }
        for rel, text in files.items():
            os.makedirs(os.path.dirname(os.path.join(case, rel)), exist_ok=True)
            with open(os.path.join(case, rel), "w") as f:
                f.write(H % os.path.basename(rel) + text)
        r = subprocess.run([a.ofreq, "-case", case], capture_output=True, text=True)
        if r.returncode != 0:
            print("FAIL oFreq: " + r.stderr)
            print("0 passed, 1 failed")
            return 1
        # the numpy implementation reads the case without the power output
        cd = os.path.join(case, "system", "controlDict")
        open(cd, "w").write(H % "controlDict" + files["system/controlDict"].replace("motion power", "motion"))
        solved = ref.solve_case(ref.read_case(case))
        folders = {}
        for name in os.listdir(case):
            try:
                float(name)
            except ValueError:
                continue
            folders[foamdict.parse_file(os.path.join(case, name, "power"))["frequency"]] = name
        for res in solved:
            w = res["frequency"]
            x1, x2 = res["motion"]["one"][:, 0], res["motion"]["two"][:, 0]
            p = foamdict.parse_file(os.path.join(case, folders[w], "power"))
            want = {"relative": 0.5 * C * w * w * np.abs(x1 - x2) ** 2, "single": 0.5 * C1 * w * w * np.abs(x1) ** 2}
            for name, expected in want.items():
                got = np.array(p[name]["power"])
                ok = np.abs(got - expected).max() <= 1e-9 * expected.max()
                cw = np.array(p[name]["captureWidth"])
                expected_cw = expected / (RHO * G * G / (4 * w))
                ok_cw = np.abs(cw - expected_cw).max() <= 1e-9 * expected_cw.max()
                for good, what, e, g in ((ok, "power", expected, got), (ok_cw, "capture width", expected_cw, cw)):
                    print(("ok   " if good else "FAIL ") + "%s %s at omega %g: expected %s, oFreq %s" % (name, what, w, e, g))
                    passed, failed = passed + good, failed + (not good)
    print("%d passed, %d failed" % (passed, failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
