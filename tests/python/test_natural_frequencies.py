#!/usr/bin/env python3
"""Natural frequencies against analytic answers.

1. Two masses on springs (heave only): m1 = 1 kg, k1 N/m from mass 1 to the ground, k2 = 1 N/m between
   the masses (reactive k2 on each, cross-body -k2 each way), a damper c = 0.05 N s/m on mass 2; once with
   m2 = 1 kg, k1 = 1 N/m (M = I), once with m2 = 3 kg, k1 = 2 N/m (M != I). K = [[k1 + 1, -1], [-1, 1]],
   M = diag(1, m2): omega^2 and the shapes are numpy's eigenpairs of M^-1 K (right eigenvectors of
   K v = omega^2 M v; eig(K M^-1) would give other shapes), damping ratio c v2^2 / (2 omega v' M v).
2. One heave body with a database: m = 5 kg, C = 32 N/m, added mass A(omega) = 3 + omega kg (exactly linear, so
   linear interpolation reproduces it), damping B(omega) = 2 omega N s/m: the fixed point
   omega^2 (8 + omega) = 32, found here with numpy's polynomial roots; damping ratio B / (2 omega (8 + omega)).
3. The same body with constant added mass 3 kg: omega = sqrt(32 / 8) = 2 rad/s.

    test_natural_frequencies.py --ofreq BUILD/oFreq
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
from ofreq import foamdict  # noqa: E402
from smallcase import Checks  # noqa: E402

HEADER = "FoamFile { version 2.0; format ascii; class dictionary; object %s; }\n"


def write(case, rel, text, cls="dictionary"):
    path = os.path.join(case, rel)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(HEADER.replace("dictionary", cls) % os.path.basename(rel) + text)


def run(ofreq, case):
    r = subprocess.run([ofreq, "-case", case], capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(r.stderr)
    d = foamdict.parse_file(os.path.join(case, "postProcessing", "naturalFrequencies"))
    return [d[k] for k in sorted((k for k in d if k.startswith("mode")), key=lambda k: int(k[4:]))], d


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--ofreq", required=True)
    a = ap.parse_args()
    check = Checks()

    with tempfile.TemporaryDirectory(prefix="oFreq-natural-") as tmp:
        # 1. two masses on springs, equal and unequal (M != I: eig(K M^-1) in place of eig(M^-1 K) changes the shapes)
        for label, m2, kg in (("two masses", 1.0, 1.0), ("unequal masses", 3.0, 2.0)):
            case = os.path.join(tmp, label.replace(" ", "_"))
            write(case, "system/controlDict", "frequencies (0.5); outputs (motion naturalFrequencies);\nwritePrecision 15;\n")
            write(case, "constant/bodies", """
a { mass 1; centreOfMass (0 0 0); dofs (heave); forces (ground coupling); crossBodyForces { toB b; } }
b { mass %r; centreOfMass (5 0 0); dofs (heave); forces (coupling damper); crossBodyForces { toA a; } }
""" % m2)
            write(case, "constant/forces", """
ground   { type reactive; stiffness ((%r)); }
coupling { type reactive; stiffness ((1)); }
damper   { type reactive; damping ((0.05)); }
toB      { type crossBody; stiffness ((-1)); }
toA      { type crossBody; stiffness ((-1)); }
""" % kg)
            modes, _ = run(a.ofreq, case)
            K = np.array([[kg + 1, -1.0], [-1.0, 1.0]])
            M = np.diag([1.0, m2])
            lam, vec = np.linalg.eig(np.linalg.solve(M, K))
            order = np.argsort(lam)
            check(len(modes) == 2, "%s: two modes" % label)
            for k, i in enumerate(order[:len(modes)]):
                w = np.sqrt(lam[i])
                v = vec[:, i] / vec[np.argmax(np.abs(vec[:, i])), i]
                zeta = 0.05 * v[1] ** 2 / (2 * w * (v @ M @ v))
                m = modes[k]
                check(abs(m["frequency"] - w) <= 1e-9 * w, "%s: omega_%d = %.12g (oFreq %r)" % (label, k + 1, w, m["frequency"]))
                check(abs(m["dampingRatio"] - zeta) <= 1e-9 * zeta,
                      "%s: damping ratio %d = %.6g (oFreq %r)" % (label, k + 1, zeta, m["dampingRatio"]))
                shape = np.array(m["shape"]["a"]["value"] + m["shape"]["b"]["value"])
                check(np.abs(shape - v).max() <= 1e-9, "%s: shape %d = %s (oFreq %s)" % (label, k + 1, v, shape))

        # 2. and 3. one body, frequency-dependent and constant added mass
        for label, added in (("dependent", lambda w: 3 + w), ("constant", lambda w: 3 + 0 * w)):
            case = os.path.join(tmp, label)
            freqs = np.linspace(0.5, 4.0, 8)
            write(case, "system/controlDict", "frequencies (1); outputs (motion naturalFrequencies);\nwritePrecision 15;\n")
            write(case, "constant/bodies", "buoy { mass 5; centreOfMass (0 0 0); dofs (heave); hydroBody buoy; }\n")
            am = " ".join("((%r))" % float(added(w)) for w in freqs)
            bd = " ".join("((%r))" % float(2 * w) for w in freqs)
            ex = "(" + " ".join("((1 0))" for _ in freqs) + ")"
            write(case, "constant/hydroData/buoy", """dofs (heave); referencePoint (0 0 0);
frequencies (%s); directions (0);
hydrostaticStiffness ((32)); addedMass (%s); damping (%s); excitation (%s);
""" % (" ".join(repr(float(w)) for w in freqs), am, bd, ex), cls="hydroData")
            modes, _ = run(a.ofreq, case)
            if label == "dependent":
                roots = np.roots([1, 8, 0, -32])
                w = float(max(r.real for r in roots if abs(r.imag) < 1e-12 and r.real > 0))
            else:
                w = 2.0
            zeta = 2 * w / (2 * w * (5 + added(w)))
            check(len(modes) == 1, "%s added mass: one mode" % label)
            check(abs(modes[0]["frequency"] - w) <= 1e-9 * w,
                  "%s added mass: omega = %.12g (oFreq %r)" % (label, w, modes[0]["frequency"]))
            check(abs(modes[0]["dampingRatio"] - zeta) <= 1e-9 * zeta,
                  "%s added mass: damping ratio %.6g (oFreq %r)" % (label, zeta, modes[0]["dampingRatio"]))
    return check.summary()


if __name__ == "__main__":
    sys.exit(main())
