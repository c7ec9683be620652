#!/usr/bin/env python3
"""nemohToOFreq on the command line: the log, -help, options, and bad input (issue 3, "Bad input").

Usage: test_nemoh_cli.py --importer BUILD/nemohToOFreq --ofreq BUILD/oFreq --data tests/importers/nemoh/data

Every broken run is a copy of a hand-built run of data/ with one edit whose line is known, and must give: exit
status 1, one line on stderr "nemohToOFreq: error: FILE:LINE: found ..., expected ...", no crash, and nothing
written into the case (a snapshot of the case tree, bytes and mtimes, is unchanged: a previous import survives).
"""

from __future__ import annotations

import argparse
import hashlib
import os
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from nemoh_layout import write_run  # noqa: E402

FAILURES = []


def snapshot(root):
    out = {}
    for d, dirs, files in os.walk(root):
        out[d] = ("dir", os.stat(d).st_mtime_ns)
        for f in files:
            p = os.path.join(d, f)
            with open(p, "rb") as fh:
                out[p] = (hashlib.sha1(fh.read()).hexdigest(), os.stat(p).st_mtime_ns)
    return out


def check(name, ok, detail=""):
    print(f"{'ok  ' if ok else 'FAIL'} {name}" + (f": {detail}" if detail and not ok else ""))
    if not ok:
        FAILURES.append(name)


def run(cmd, cwd=None):
    return subprocess.run(cmd, capture_output=True, text=True, cwd=cwd)


def expect_error(name, importer, case, run_dir, expected, extra=(), cwd=None):
    before = snapshot(case)
    p = run([importer, "-case", case, *extra, run_dir], cwd=cwd)
    lines = p.stderr.strip().split("\n") if p.stderr.strip() else []
    crashed = p.returncode < 0 or re.search(r"terminate called|Segmentation|Aborted|core dumped", p.stderr)
    prefix = "nemohToOFreq: error: "
    ok = (p.returncode == 1 and not crashed and len(lines) == 1 and lines[0].startswith(prefix)
          and re.search(expected, lines[0][len(prefix):]) is not None)
    check(name, ok, f"exit {p.returncode}, stderr {p.stderr!r}, expected /{expected}/")
    check(name + " (nothing written)", snapshot(case) == before)


def edit(path, old, new, count=1):
    with open(path) as f:
        s = f.read()
    assert old in s, (path, old)
    with open(path, "w") as f:
        f.write(s.replace(old, new, count))


def keep_lines(path, n):
    with open(path) as f:
        lines = f.read().split("\n")
    with open(path, "w") as f:
        f.write("\n".join(lines[:n]) + "\n")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--importer", required=True)
    ap.add_argument("--ofreq", required=True)
    ap.add_argument("--data", required=True)
    args = ap.parse_args()
    imp = args.importer

    with tempfile.TemporaryDirectory() as tmp:
        case = os.path.join(tmp, "case")
        os.makedirs(case)
        p = run([imp, "-help"])
        check("-help exits 0 with the usage", p.returncode == 0 and "Usage: nemohToOFreq" in p.stdout)

        # A good import, run from the data folder so that files are named relative to what the user typed.
        p = run([imp, "-case", case, "twoBodies"], cwd=args.data)
        check("imports the two-body run", p.returncode == 0, p.stderr)
        for needle in ("reading twoBodies", "body 1 'float'", "body 2 'spar'", "dofs (surge heave pitch)",
                       "reference point (0 0 -21.29) from Nemoh.cal", "2 frequencies (column \"T (s)\")",
                       "(listed in decreasing omega, sorted)", "2 directions (degrees): 0 90", "with the cross-body blocks",
                       "spar: mass 3000 kg, centre of mass (0 0 -22.29)", "reactive force sparKm",
                       "wrote constant/hydroData/float", "wrote constant/hydroData/spar", "wrote constant/bodies",
                       "wrote constant/forces", "End"):
            check(f"the log says '{needle}'", needle in p.stdout, p.stdout)
        # oFreq reads what was written (both databases, the bodies with a DOF subset, the forces).
        os.makedirs(os.path.join(case, "system"), exist_ok=True)  # the import wrote a starter
        with open(os.path.join(case, "system", "controlDict"), "w") as f:
            f.write("application oFreq;\nfrequencies (0.6 0.8);\ndirections (0 45 90);\n")
        p = run([args.ofreq, "-case", case])
        check("oFreq solves the imported case", p.returncode == 0, p.stderr)

        p = run([imp, "-case", case, "-bodies", "(a b)", "twoBodies"], cwd=args.data)
        check("-bodies names the databases", p.returncode == 0 and os.path.isfile(os.path.join(case, "constant/hydroData/b")))
        check("a re-run says it replaces constant/bodies", "replaced constant/bodies" in p.stdout)
        # NEMOH v2 wrote Results/ (capital R).
        v2 = os.path.join(tmp, "v2")
        shutil.copytree(os.path.join(args.data, "singleBody"), v2)
        os.rename(os.path.join(v2, "results"), os.path.join(v2, "Results"))
        p = run([imp, "-case", case, v2])
        check("reads Results/ as NEMOH v2 named it", p.returncode == 0, p.stderr)

        runs = os.path.join(tmp, "runs")

        def broken(source="singleBody"):
            d = os.path.join(runs, "run")
            shutil.rmtree(d, ignore_errors=True)
            shutil.copytree(os.path.join(args.data, source), d)
            return d

        def bad(name, expected, extra=()):
            expect_error(name, imp, case, "run", expected, extra=extra, cwd=runs)

        rad, exc, kh = "results/RadiationCoefficients.tec", "results/ExcitationForce.tec", "Mechanics/Kh.dat"
        for missing in ("Nemoh.cal", rad, exc, kh):
            d = broken()
            os.remove(os.path.join(d, missing))
            bad(f"missing {missing}", r"cannot find the file run/" + re.escape(missing))
        d = broken()
        keep_lines(os.path.join(d, rad), 24)
        bad("truncated RadiationCoefficients.tec", r"run/results/RadiationCoefficients\.tec:24: found the end of the file in row 2 of zone")
        d = broken()
        keep_lines(os.path.join(d, exc), 10)
        bad("truncated ExcitationForce.tec (a zone missing)",
            r"run/results/ExcitationForce\.tec:8: found 1 zones, expected 2 \(one per wave direction of Nemoh\.cal, line 28\)")
        d = broken()
        keep_lines(os.path.join(d, kh), 5)
        bad("truncated Kh.dat", r"run/Mechanics/Kh\.dat:5: found 5 rows of 6 numbers, expected 6 rows")
        d = broken()
        keep_lines(os.path.join(d, "Nemoh.cal"), 20)
        bad("truncated Nemoh.cal", r"run/Nemoh\.cal:20: found the end of the file, expected generalised force 3 of body 1")
        d = broken()
        edit(os.path.join(d, rad), "0.1100000E+04", "0.11OOOOOE+04")
        bad("a malformed number", r"run/results/RadiationCoefficients\.tec:12: found '0\.11OOOOOE\+04' in field 4, expected a finite number")
        d = broken()
        edit(os.path.join(d, exc), "0.2000000E+05", "NaN")
        bad("NaN in the excitation", r"run/results/ExcitationForce\.tec:9: found 'NaN' in field 6, expected a finite number")
        d = broken()
        edit(os.path.join(d, kh), "0.3000000E+05", "        -nan")
        bad("NaN in Kh.dat", r"run/Mechanics/Kh\.dat:3: found '-nan' in field 3, expected a finite number")
        d = broken()
        edit(os.path.join(d, rad), '"A   1   6" "B   1   6"\n', "")
        bad("a label missing (a mode count that does not fit)",
            r"run/results/RadiationCoefficients\.tec:8: found 13 numbers in row 1 of zone 'Motion of body    1 in DoF   1', "
            r"expected 11 \(the frequency and 2 per generalised force: 5 labels\)")
        d = broken()
        edit(os.path.join(d, "Nemoh.cal"), "6\t\t\t\t! Number of degrees of freedom", "5\t\t\t\t! Number of degrees of freedom")
        bad("Nemoh.cal with 5 DOFs for 6 forces (a mode count that does not fit)",
            r"run/Nemoh\.cal:17: found 2 generalised forces, expected 5, one per degree of freedom of body 1")
        d = broken()
        with open(os.path.join(d, kh), "w") as f:
            f.write("".join(" 0.1000000E+01" * 1 + " 0.0000000E+00" * 4 + "\n" for _ in range(5)))
        bad("a 5 x 5 Kh.dat for a 6-DOF body", r"run/Mechanics/Kh\.dat:5: found a 5 x 5 matrix, expected 6 x 6")
        # Finite in the file, not once converted (review finding 4): 1e308 as the roll inertia about the reference
        # point; I_G = J - m (|r|^2 I - r r^T) symmetrised, 0.5 (J + J^T), overflows. Nothing written.
        d = broken()
        edit(os.path.join(d, "Mechanics/Inertia.dat"), "-0.5000000E+03  0.0000000E+00  0.1125000E+04",
             "-0.5000000E+03  0.0000000E+00  0.1000000E+309")
        bad("1e308 in Inertia.dat (an inertia that overflows)",
            r"run/Mechanics/Inertia\.dat:1: found \w+'s block \(largest entry 1e\+308\), whose mass, centre of mass "
            r"or inertia about it is not finite, expected finite mass, centreOfMass and inertia of constant/bodies")
        d = broken("twoBodies")
        edit(os.path.join(d, "Mechanics/Inertia.dat"), " 0.1000000E+04  0.0000000E+00  0.0000000E+00  0.0000000E+00",
             " 0.1000000E+04  0.0000000E+00  0.0000000E+00  0.5000000E+03")
        bad("a mass matrix that is not a rigid body's",
            r"run/Mechanics/Inertia\.dat:1: found float's block of Mechanics/Inertia\.dat: the coupling blocks")

        # A non-monotonic frequency grid: three frequencies 0.5, 1.0, 0.75 rad/s in a NEMOH-layout run.
        d = os.path.join(runs, "run")
        shutil.rmtree(d, ignore_errors=True)
        modes = [(1, (0, 0, 1), (0, 0, 0))]
        write_run(d, dict(rho=1025.0, g=9.81, depth=0.0, xeff=0.0, yeff=0.0, bodies=[("buoy.dat", modes)], nfreq=3,
                          wmin=0.5, wmax=1.0, ndir=1, bmin=0.0, bmax=0.0),
                  [(1, 1)], [0.5, 1.0, 0.75], [[[1.0]]] * 3, [[[2.0]]] * 3, [0.0], [[[3.0]] * 3], [[[0.1]] * 3], [[1.0]])
        bad("a non-monotonic frequency grid",
            r"run/results/RadiationCoefficients\.tec:6: found omega = 0\.75 rad/s after 1, expected a strictly increasing \(monotonic\) frequency grid")
        edit(os.path.join(d, "results/ExcitationForce.tec"), "  0.7500000E+00", "  0.8000000E+00")
        bad("excitation frequencies that are not the radiation's",
            r"run/results/ExcitationForce\.tec:6: found the frequency value 0\.8, expected 0\.75")

        d = broken()
        edit(os.path.join(d, exc), "beta =  90.000", "beta =  45.000")
        bad("an excitation zone that is not Nemoh.cal's direction",
            r"run/results/ExcitationForce\.tec:11: found beta = 45 deg, expected 90 \(direction 2 of Nemoh\.cal, line 28\)")
        d = broken()
        edit(os.path.join(d, "Nemoh.cal"), "1 0.0 0.0\t1.0 0.000000 0.000000 -0.500000\t\t! Heave",
             "1 0.0 0.5\t1.0 0.000000 0.000000 -0.500000\t\t! Heave")
        bad("a mode that is not along an axis", r"run/Nemoh\.cal:14: found the direction \(0 0\.5 1\), expected a coordinate axis")

        d = broken()
        bad("-bodies of the wrong length", r"found 2 names in -bodies, expected 1", extra=("-bodies", "(a b)"))
        # -bodies names follow the one rule for names that become paths (core/Names: checkPathName): never a
        # name that leaves constant/hydroData, and the message quotes at most 80 characters of it.
        victim = os.path.join(tmp, "victim")
        for label, name, why in (("..", "..", r"it starts with '\.'"), ("a slash", "a/b", r"it holds '/'"),
                                 ("an absolute path", victim, r"it holds '/'"),
                                 ("a 300-character name", "x" * 300, r"it has 300 characters")):
            bad(f"-bodies with {label}", r"^-bodies: found the body name '[^']{0,80}(\.\.\. \(\d+ bytes\))?', "
                r"expected letters, digits, '_', '-' and '\.' \(not first\), at most 100 characters, since it names "
                r"a file or folder; " + why + "$", extra=("-bodies", f"({name})"))
        check("-bodies with an absolute path wrote nothing there", not os.path.exists(victim + ".dat")
              and not os.path.exists(victim))
        bad("-bodies with a name that reads as a number", r"^-bodies: found the body name '9lives', expected a name "
            r"that starts with a letter or '_'", extra=("-bodies", "(9lives)"))
        bad("-referencePoint that is not Nemoh.cal's rotation centre",
            r"run/Nemoh\.cal:9: found the -referencePoint point \(0 0 0\) for barge, expected Nemoh\.cal's rotation centre \(0 0 -0\.5\)",
            extra=("-referencePoints", "((0 0 0))"))
        bad("-referencePoint with 4 numbers", r"^-referencePoint: found 4 numbers in '\(0 0 0 1\)', expected x y z per body",
            extra=("-referencePoint", "(0 0 0 1)"))
        bad("an unknown option", r"found the unknown option -rho", extra=("-rho", "1025"))
        # Every option once (review finding 10: a repeat was silently last-wins), both spellings of -referencePoint.
        bad("-bodies twice", r"^-bodies: found it twice \(\(a\), \(b\)\), expected it once$",
            extra=("-bodies", "(a)", "-bodies", "(b)"))
        bad("-referencePoint and -referencePoints", r"^-referencePoint: found it twice \(-referencePoint \(0 0 0\), "
            r"-referencePoints \(1 1 1\)\), expected it once$",
            extra=("-referencePoint", "(0 0 0)", "-referencePoints", "(1 1 1)"))
        p = run([imp, "-version"])
        check("-version prints the version", p.returncode == 0 and re.fullmatch(r"nemohToOFreq \S+\n", p.stdout) is not None,
              repr(p.stdout + p.stderr))
        p = run([imp, "-case", case, os.path.join(tmp, "nowhere")])
        check("a missing NEMOH directory", p.returncode == 1 and "found no directory" in p.stderr)
        p = run([imp, "-case", os.path.join(tmp, "nocase"), os.path.join(args.data, "singleBody")])
        # A missing -case folder is created (docs/importers/README.md, test_case_rule.py).
        check("a missing case directory is created", p.returncode == 0
              and os.path.isfile(os.path.join(tmp, "nocase", "constant", "hydroData", "barge")), p.stderr)

    print(f"{'FAILED: ' + ', '.join(FAILURES) if FAILURES else 'all passed'}")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
