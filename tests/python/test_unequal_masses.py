#!/usr/bin/env python3
"""Natural mode shapes and damping ratios with unequal, coupled masses, against numpy.

Two bodies, three DOFs, M != I and not diagonal: body a (heave, pitch) has its centre of mass 0.5 m forward of its
reference point, so that M couples heave and pitch (eq. 4.1: M_heave,pitch = -m r_x); body b (heave) is heavier.
Springs couple everything, dampers are light, there is no database (so A = 0 and the modes need no iteration).

The reference solves the generalised eigenproblem K v = omega^2 M v with numpy through the Cholesky factor of M
(M = L L', eigh of L^-1 K L^-T, v = L^-T y), with K, B and M from the numpy implementation of the seed's
equations (eom_reference.global_reactive). Every mode: omega, the shape normalised so that its largest entry is
+1, and the damping ratio v' B v / (2 omega v' M v), to 1e-9. A solver that took the eigenvectors of K M^-1 for
those of M^-1 K (the same eigenvalues, other vectors: M v) gives other shapes and damping ratios.

    test_unequal_masses.py --ofreq BUILD/oFreq
Ends with 'N passed, M failed'.
"""
import os
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "..", "python"))
import eom_reference as ref  # noqa: E402
from ofreq import foamdict  # noqa: E402
from smallcase import Checks, ofreq_argument, run, write  # noqa: E402


def main():
    ofreq = ofreq_argument()
    check = Checks()

    with tempfile.TemporaryDirectory(prefix="oFreq-modes-") as tmp:
        case = os.path.join(tmp, "unequalMasses")
        write(case, "system/controlDict", "frequencies (0.5); outputs (motion naturalFrequencies); writePrecision 17;\n")
        write(case, "constant/bodies", """
a { mass 2; inertia (1 0 0 3 0 1); centreOfMass (0.5 0 0); referencePoint (0 0 0); dofs (heave pitch);
    forces (springA damperA push); crossBodyForces { toB b; } }
b { mass 7; inertia (1 0 0 1 0 1); centreOfMass (4 0 0); dofs (heave); forces (springB damperB); crossBodyForces { toA a; } }
""")
        write(case, "constant/forces", """
springA  { type reactive; stiffness ((10 2) (2 20)); }
damperA  { type reactive; damping ((0.3 0) (0 0.1)); }
springB  { type reactive; stiffness ((7)); }
damperB  { type reactive; damping ((0.5)); }
toB      { type crossBody; stiffness ((-3) (0)); }
toA      { type crossBody; stiffness ((-3 0)); }
push     { type active; values { heave (1 0); } }
""")
        rc, out, err = run(ofreq, case)
        if rc != 0:
            print("FAIL oFreq: " + err)
            print("0 passed, 1 failed")
            return 1
        d = foamdict.parse_file(os.path.join(case, "postProcessing", "naturalFrequencies"))
        modes = [d[k] for k in sorted((k for k in d if k.startswith("mode")), key=lambda k: int(k[4:]))]

        # the numpy implementation knows the response quantities only
        write(case, "system/controlDict", "frequencies (0.5); outputs (motion);\n")
        k = ref.global_reactive(ref.read_case(case), 0.5)
        K, B, M = k[0], k[1], k[2]
        check(abs(M[0, 1]) > 0.5 and abs(M[0, 0] - M[2, 2]) > 1, "the case's M is coupled and unequal")
        L = np.linalg.cholesky(M)
        Li = np.linalg.inv(L)
        lam, y = np.linalg.eigh(Li @ K @ Li.T)
        vectors = Li.T @ y
        check(len(modes) == 3, "three modes (oFreq %d)" % len(modes))
        for n in range(min(3, len(modes))):
            w = np.sqrt(lam[n])
            v = vectors[:, n]
            v = v / v[np.argmax(np.abs(v))]
            zeta = (v @ B @ v) / (2 * w * (v @ M @ v))
            m = modes[n]
            shape = np.array(m["shape"]["a"]["value"] + m["shape"]["b"]["value"], float)
            check(abs(m["frequency"] - w) <= 1e-9 * w, "mode %d: omega %.12g (oFreq %r)" % (n + 1, w, m["frequency"]))
            check(np.abs(shape - v).max() <= 1e-9, "mode %d: shape %s (oFreq %s)" % (n + 1, v, shape))
            check(abs(m["dampingRatio"] - zeta) <= 1e-9 * abs(zeta),
                  "mode %d: damping ratio %.10g (oFreq %r)" % (n + 1, zeta, m["dampingRatio"]))
    return check.summary()


if __name__ == "__main__":
    sys.exit(main())
