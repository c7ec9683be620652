#!/usr/bin/env python3
"""What the solver reports about the answers it gives: finite results, resonance, conditioning, backward error.

Every expected number is computed here independently (numpy, exact fractions) from the case as written, not
from the C++:

1. Non-finite results are errors naming the quantity, body, DOF and frequency, exit status 1, nothing written:
   derivative99 at 1e5 rad/s; the statistics (m0) of a point at (1 2 1e300).
2. Non-finite coefficients name the input (file, line, keyword): centreOfMass (0 0 1e200); a frequency of 1e300.
3. A singular solve never prints nan (two springs locked at omega = 0).
4. The componentwise condition with respect to the coefficient terms (docs/mathematics.md, section 7):
   - the singleBody tutorial at exactly its heave natural frequency sqrt(4/5) (undamped): an error naming
     block:heave, nothing written; 1e-9 away from it: a warning naming the frequency and block:heave;
   - the twoBody reference case (damped) and singleBody at 1 rad/s: no warning;
   - a small system with two stiffnesses that partly cancel, a damper and cross-body terms: the logged value
     equals max_i (|A^-1| E |x|)_i / max|x|, E = sum over the terms of |A_t|, computed here with numpy's inverse.
5. The ill-conditioning warning: two heaves locked by a stiff spring (1e-14 < rcond < 1e-8) warn.
6. The backward error: a system whose solution has no exact binary representation; the logged value is above
   zero and within a factor 3 of |A x - b|_inf / (|A|_inf |x|_inf + |b|_inf) computed in exact rational
   arithmetic from the written motions (17 digits: the doubles themselves) and the exactly representable inputs.

    test_solver_diagnostics.py --ofreq BUILD/oFreq
Ends with 'N passed, M failed'.
"""
import os
import re
import shutil
import sys
import tempfile
from fractions import Fraction

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "..", "python"))
from ofreq import foamdict  # noqa: E402
from smallcase import Checks, log_values, ofreq_argument, run, write, written  # noqa: E402

TOP = os.path.dirname(os.path.dirname(HERE))

# singleBody's inputs (cases/singleBody): mass 5, heave stiffness 4, forces on every DOF.
SINGLE = os.path.join(TOP, "cases", "singleBody")


def single_body(tmp, name, frequencies, outputs="motion"):
    case = os.path.join(tmp, name)
    for part in ("system", "constant"):
        shutil.copytree(os.path.join(SINGLE, part), os.path.join(case, part))
    cd = os.path.join(case, "system", "controlDict")
    text = open(cd).read()
    text = text.replace("frequencies     (1);", "frequencies     (%s);" % frequencies)
    text = text.replace("outputs         (motion velocity acceleration);", "outputs         (%s);" % outputs)
    open(cd, "w").write(text)
    return case


def line_of(path, needle):
    """1-based line of the first line of path containing needle."""
    with open(path) as f:
        for k, line in enumerate(f, 1):
            if needle in line:
                return k
    raise ValueError(needle)


def main():
    ofreq = ofreq_argument()
    check = Checks()

    def refused(case, what, needles, no_nan=False):
        rc, out, err = run(ofreq, case)
        check(rc == 1, what + ": exit status 1", "got %d, stderr %r" % (rc, err))
        for n in needles:
            check(n in err, what + ": the message names %r" % n, err.strip())
        if no_nan:
            check(re.search(r"\bnan\b", err + out, re.I) is None, what + ": no nan in the log", err.strip())
        check(written(case) == [], what + ": nothing written", str(written(case)))
        return err

    with tempfile.TemporaryDirectory(prefix="oFreq-diagnostics-") as tmp:
        # 1. non-finite results
        case = single_body(tmp, "derivative99", "100000", "motion derivative99")
        refused(case, "derivative99 at 1e5 rad/s", ["derivative99", "body block, DOF surge", "100000 rad/s"])

        case = single_body(tmp, "farPoint", "0.5 1 1.5", "motion points statistics")
        write(case, "constant/points", "far { body block; position (1 2 1e300); }\n")
        write(case, "constant/waves", "sea { spectrum PiersonMoskowitz; Hs 2; Tp 8; heading 0; }\n")
        refused(case, "statistics of a point at (1 2 1e300)", ["m0", "point far", "sea state sea"])

        # 2. non-finite coefficients name their input
        case = single_body(tmp, "farCentre", "1")
        bodies = os.path.join(case, "constant", "bodies")
        text = open(bodies).read().replace("centreOfMass    (0 0 0);", "centreOfMass    (0 0 1e200);")
        open(bodies, "w").write(text)
        refused(case, "centreOfMass 1e200",
                ["constant/bodies:%d" % line_of(bodies, "centreOfMass"), "centreOfMass"])

        case = single_body(tmp, "hugeFrequency", "1e300")
        cd = os.path.join(case, "system", "controlDict")
        refused(case, "frequency 1e300", ["system/controlDict:%d" % line_of(cd, "frequencies"), "frequencies",
                                          "1e+300 rad/s"])

        # 3. a singular solve: two springs in series with nothing else at omega = 0
        case = os.path.join(tmp, "locked")
        write(case, "system/controlDict", "frequencies (0);\n")
        write(case, "constant/bodies", """
a { mass 1; centreOfMass (0 0 0); dofs (heave); forces (k push); crossBodyForces { minusK b; } }
b { mass 1; centreOfMass (1 0 0); dofs (heave); forces (k); crossBodyForces { minusK a; } }
""")
        write(case, "constant/forces", """
k      { type reactive; stiffness ((1)); }
minusK { type crossBody; stiffness ((-1)); }
push   { type active; values { heave (1 0); } }
""")
        refused(case, "a singular system", ["singular", "0 rad/s"], no_nan=True)

        # 4. resonance
        case = single_body(tmp, "resonance", repr(float(np.sqrt(4.0 / 5.0))))
        refused(case, "exact undamped heave resonance", ["block:heave", "condition"], no_nan=True)

        case = single_body(tmp, "nearResonance", repr(float(np.sqrt(4.0 / 5.0) * (1 + 1e-9))))
        rc, out, err = run(ofreq, case)
        warn = [l for l in out.splitlines() if l.startswith("warning:") and "condition" in l]
        check(rc == 0 and len(warn) == 1 and "block:heave" in warn[0] and "0.894427191" in warn[0],
              "1e-9 from the heave resonance: one warning naming the frequency and block:heave", out + err)
        values = log_values(out)
        check(len(values) == 1 and 1e8 < values[0][2] < 1e14 and values[0][1] > 0.1,
              "near resonance: condition between 1e8 and 1e14 while rcond stays near 1 (%s)" % (values,))

        for label, case in (("singleBody at 1 rad/s", single_body(tmp, "plain", "1")),
                            ("twoBody", os.path.join(tmp, "twoBody"))):
            if label == "twoBody":
                for part in ("system", "constant"):
                    shutil.copytree(os.path.join(TOP, "cases", "twoBody", part), os.path.join(case, part))
            rc, out, err = run(ofreq, case)
            values = log_values(out)
            check(rc == 0 and "warning: the motions" not in out and values and max(v[2] for v in values) < 1e4,
                  "%s (well damped or away from resonance): no condition warning" % label, out[-2000:] + err)

        # the measure itself on a small system, against numpy
        case = os.path.join(tmp, "measure")
        w = 0.9
        write(case, "system/controlDict", "frequencies (%r); directions (0 30); writePrecision 17;\n" % w)
        write(case, "constant/bodies", """
a { mass 2; centreOfMass (0 0 0); dofs (heave); forces (k1 k2 damper pushA); crossBodyForces { ab b; } }
b { mass 1; centreOfMass (1 0 0); dofs (heave); forces (k3 pushB); crossBodyForces { ba a; } }
""")
        write(case, "constant/forces", """
k1     { type reactive; stiffness ((5)); }
k2     { type reactive; stiffness ((-3.5)); }
damper { type reactive; damping ((0.02)); }
k3     { type reactive; stiffness ((2.5)); mass ((0.25)); }
ab     { type crossBody; stiffness ((-1)); damping ((0.3)); }
ba     { type crossBody; stiffness ((-0.5)); }
pushA  { type active; values { heave (1 0.5); } }
pushB  { type active; values { heave (0 -2); } }
""")
        iw = 1j * w
        terms = [  # (row, column, term A_t): every force, every order, and the masses, on their own
            (0, 0, 5.0), (0, 0, -3.5), (0, 0, iw * 0.02), (0, 0, iw ** 2 * 2.0),
            (1, 1, 2.5), (1, 1, iw ** 2 * 0.25), (1, 1, iw ** 2 * 1.0),
            (0, 1, -1.0), (0, 1, iw * 0.3), (1, 0, -0.5)]
        A = np.zeros((2, 2), complex)
        E = np.zeros((2, 2))
        for i, j, t in terms:
            A[i, j] += t
            E[i, j] += abs(t)
        b = np.array([1 + 0.5j, -2j])
        x = np.linalg.solve(A, b)
        want = (np.abs(np.linalg.inv(A)) @ E @ np.abs(x)).max() / np.abs(x).max()
        rc, out, err = run(ofreq, case)
        values = log_values(out)
        got = values[0][2] if values else float("nan")
        check(rc == 0 and abs(got - want) <= 1e-3 * want,
              "componentwise condition of a small system: numpy %.6g, oFreq %.6g" % (want, got), err)
        # and it differs from Skeel's cond(A, x) on the summed matrix: the cancelling stiffnesses count
        skeel = (np.abs(np.linalg.inv(A)) @ np.abs(A) @ np.abs(x)).max() / np.abs(x).max()
        check(want > 1.5 * skeel, "the measure sees the cancelling terms (%.4g against %.4g summed)" % (want, skeel))

        # 5. rcond between 1e-14 and 1e-8: two heaves locked by a stiff spring
        case = os.path.join(tmp, "stiff")
        write(case, "system/controlDict", "frequencies (0.5);\n")
        write(case, "constant/bodies", """
a { mass 1; centreOfMass (0 0 0); dofs (heave); forces (ground link push); crossBodyForces { minusLink b; } }
b { mass 1; centreOfMass (1 0 0); dofs (heave); forces (ground link push); crossBodyForces { minusLink a; } }
""")
        write(case, "constant/forces", """
ground    { type reactive; stiffness ((1)); }
link      { type reactive; stiffness ((1e9)); }
minusLink { type crossBody; stiffness ((-1e9)); }
push      { type active; values { heave (1 0); } }
""")
        rc, out, err = run(ofreq, case)
        values = log_values(out)
        rcond = values[0][1] if values else float("nan")
        check(rc == 0 and 1e-14 < rcond < 1e-8, "stiff link: rcond %g between 1e-14 and 1e-8" % rcond, out + err)
        check("warning: the equation of motion at omega = 0.5 rad/s is ill-conditioned" in out,
              "stiff link: the ill-conditioning warning", out)

        # 6. the backward error, against exact arithmetic
        case = os.path.join(tmp, "backward")
        write(case, "system/controlDict", "frequencies (0.5); writePrecision 17;\n")
        write(case, "constant/bodies", """
a { mass 3; centreOfMass (0 0 0); dofs (heave pitch); inertia (1 0 0 7 0 1); forces (ka pushA);
    crossBodyForces { ab b; } }
b { mass 5; centreOfMass (1 0 0); dofs (heave); forces (kb pushB); crossBodyForces { ba a; } }
""")
        write(case, "constant/forces", """
ka    { type reactive; stiffness ((11 3) (-2 13)); damping ((1 0) (0 3)); }
kb    { type reactive; stiffness ((17)); damping ((5)); }
ab    { type crossBody; stiffness ((-3) (1)); }
ba    { type crossBody; stiffness ((-7 2)); damping ((1 0)); }
pushA { type active; values { heave (1 0); pitch (0 3); } }
pushB { type active; values { heave (-2 1); } }
""")
        rc, out, err = run(ofreq, case)
        values = log_values(out)
        logged = values[0][3] if values else 0.0
        # omega = 1/2: every product (i omega)^v K is exact in binary, so A is the exact matrix of the inputs
        F = Fraction
        w = F(1, 2)
        are = [[11 - w * w * 3, 3, -3], [-2, 13 - w * w * 7, 1], [-7, 2, 17 - w * w * 5]]
        im = [[w * 1, 0, 0], [0, w * 3, 0], [w * 1, 0, w * 5]]
        bre, bim = [F(1), F(0), F(-2)], [F(0), F(3), F(1)]
        x = []
        if rc == 0:
            motion = foamdict.parse_file(os.path.join(case, "0.5", "motion"))
            x = [tuple(map(F, v)) for v in motion["a"]["value"][0] + motion["b"]["value"][0]]
        if len(x) == 3:
            r = []
            for i in range(3):
                sr = sum(are[i][j] * x[j][0] - im[i][j] * x[j][1] for j in range(3)) - bre[i]
                si = sum(are[i][j] * x[j][1] + im[i][j] * x[j][0] for j in range(3)) - bim[i]
                r.append(float(sr) ** 2 + float(si) ** 2)
            absA = max(sum(np.hypot(float(are[i][j]), float(im[i][j])) for j in range(3)) for i in range(3))
            exact = np.sqrt(max(r)) / (absA * max(np.hypot(float(u), float(v)) for u, v in x) +
                                       max(np.hypot(float(u), float(v)) for u, v in zip(bre, bim)))
        else:
            exact = float("nan")
        check(rc == 0 and logged > 0 and exact / 3 <= logged <= 3 * exact,
              "backward error: logged %.3g, exact computation %.3g" % (logged, exact), out + err)
    return check.summary()


if __name__ == "__main__":
    sys.exit(main())
