#!/usr/bin/env python3
"""aqwaToOFreq on the command line: the log, -help, options, and bad input (issue 3, "Bad input").

Usage: test_aqwa_cli.py --importer BUILD/aqwaToOFreq --lis data/ANALYSIS.LIS

Every broken listing is made from the good one (data/ANALYSIS.LIS) by one edit whose line is known, and must give:
exit status 1, one line on stderr "aqwaToOFreq: error: FILE:LINE: found ..., expected ...", no crash, and nothing
written into the case (a snapshot of the case tree, bytes and mtimes, is unchanged; a previous import survives).
"""

from __future__ import annotations

import argparse
import hashlib
import os
import re
import subprocess
import sys
import tempfile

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


def run(cmd):
    return subprocess.run(cmd, capture_output=True, text=True)


def expect_error(name, importer, case, lis, expected, extra=()):
    """expected: a regular expression the single stderr line must match after 'aqwaToOFreq: error: '."""
    before = snapshot(case)
    p = run([importer, "-case", case, *extra, lis])
    lines = p.stderr.strip().split("\n") if p.stderr.strip() else []
    crashed = p.returncode < 0 or re.search(r"terminate called|Segmentation|Aborted|core dumped", p.stderr)
    ok = (p.returncode == 1 and not crashed and len(lines) == 1 and lines[0].startswith("aqwaToOFreq: error: ")
          and re.search(expected, lines[0][len("aqwaToOFreq: error: "):]) is not None)
    check(name, ok, f"exit {p.returncode}, stderr {p.stderr!r}, expected /{expected}/")
    check(name + " (nothing written)", snapshot(case) == before)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--importer", required=True)
    ap.add_argument("--lis", required=True)
    args = ap.parse_args()
    imp = args.importer
    with open(args.lis, encoding="latin-1") as f:
        good = f.read()
    lines = good.split("\n")

    with tempfile.TemporaryDirectory() as tmp:
        case = os.path.join(tmp, "case")
        os.makedirs(case)

        p = run([imp, "-help"])
        check("-help exits 0 with the usage", p.returncode == 0 and "Usage: aqwaToOFreq" in p.stdout)
        p = run([imp, "-case", case, args.lis])
        check("imports the listing", p.returncode == 0, p.stderr)
        for needle in ("reading ", "rho 1025", "water depth 70 m", "mass 8200 kg", "4 frequencies from 0.1 to 1 rad/s",
                       "5 directions (degrees): -180 -90 0 90 180", "wrote constant/hydroData/ANALYSIS",
                       "wrote constant/bodies", "End"):
            check(f"the log says '{needle}'", needle in p.stdout, p.stdout)
        check("the default name is the file's stem",
              os.path.isfile(os.path.join(case, "constant", "hydroData", "ANALYSIS")))
        p = run([imp, "-case", case, "-body", "box", args.lis])
        check("-body names the database and the body", p.returncode == 0 and
              os.path.isfile(os.path.join(case, "constant", "hydroData", "box")) and
              "\nbox\n{" in open(os.path.join(case, "constant", "bodies")).read())
        check("a re-run says it replaces constant/bodies", "replaced constant/bodies" in p.stdout)

        # From here on the case holds a good import, which every failing run must leave as it is.
        def variant(name, text, expected, fname="box.LIS"):
            path = os.path.join(tmp, fname)
            with open(path, "w", encoding="latin-1") as f:
                f.write(text)
            expect_error(name, imp, case, path, expected)

        def cut(n):  # lines 1..n
            return "\n".join(lines[:n]) + "\n"

        def edit(old, new, count=1):
            assert good.count(old) >= 1, old
            return good.replace(old, new, count)

        expect_error("a missing file", imp, case, os.path.join(tmp, "missing.LIS"),
                     r"cannot find the file .*missing\.LIS")
        variant("an empty file", "", r"box\.LIS: found an empty file")
        variant("truncated in the damping matrix", cut(1598),
                r"box\.LIS:1598: found the end of the file, expected row RX of the damping matrix at 1 rad/s")
        variant("truncated in the excitation table", cut(1745),
                r"box\.LIS:1745: found 2 rows for direction 0, expected 4")
        variant("truncated before the hydrodynamic parameters", cut(1300),
                r"box\.LIS: found no STIFFNESS MATRIX")
        variant("truncated in the mass properties", cut(255),
                r"box\.LIS:255: found the end of the mass and inertia properties, expected their INERTIA MATRIX")
        variant("a malformed number", edit("5.3538E+00   -2.2806E-05", "5.3538E+00   -2.28O6E-05"),
                r"box\.LIS:1546: found '-2\.28O6E-05' in field 3, expected a finite number \(damping matrix at 0\.7 rad/s\)")
        variant("NaN in the added mass", edit("3.7426E+03", "NaN"),
                r"box\.LIS:1434: found 'NaN' in field 4, expected a finite number \(added mass matrix at 0\.1 rad/s\)")
        variant("inf in the excitation", edit("1.49E+04   90.21  5.94E-03", "inf        90.21  5.94E-03"),
                r"box\.LIS:1737: found 'inf' in field 3, expected a finite number \(total excitation amplitude\)")
        variant("NaN in the water depth", edit("=     70.0000", "=     NaN"),
                r"box\.LIS:224: found 'NaN' in field 1, expected a finite number \(water depth\)")
        variant("a 6x5 added mass matrix (a mode count that does not fit)",
                edit("   RZ      9.1645E-04   -1.3365E-04   -1.4797E-03   -8.8304E-05   -6.6824E-05    1.5212E+03",
                     "   RZ      9.1645E-04   -1.3365E-04   -1.4797E-03   -8.8304E-05   -6.6824E-05"),
                r"box\.LIS:1440: found 5 numbers in row RZ, expected 6 \(added mass matrix at 0\.1 rad/s\)")
        variant("a missing row of the stiffness matrix",
                edit("            Y      0.0000E+00    0.0000E+00    0.0000E+00    0.0000E+00    0.0000E+00    0.0000E+00\n\n            Z      0.0000E+00",
                     "            Z      0.0000E+00"),
                r"box\.LIS:1404: found 'Z', expected row Y of the stiffness matrix")
        variant("an excitation row with 13 fields", edit("    8.98   0.700            7.58E+03",
                                                          "    8.98   0.700            "),
                r"box\.LIS:1736: found 13 fields, expected 15 \(period, frequency, direction and 6 amplitude/phase pairs\) or 14")

        # A non-monotonic frequency grid: 0.7 rad/s (8.976 s) becomes 0.3 rad/s (20.944 s) everywhere it is printed,
        # so that every section agrees and only the grid's order is wrong.
        bad = good.replace("            3   0.70000   0.11141    8.98", "            3   0.30000   0.04775   20.94")
        bad = bad.replace("WAVE PERIOD =   8.976   WAVE FREQUENCY =  0.7000", "WAVE PERIOD =  20.944   WAVE FREQUENCY =  0.3000")
        bad = bad.replace("    8.98   0.700 ", "   20.94   0.300 ")
        variant("a non-monotonic frequency grid", bad,
                r"box\.LIS:348: found frequency 0\.3 after 0\.4, expected a strictly increasing \(monotonic\) frequency grid")
        variant("a frequency page out of order", edit("WAVE FREQUENCY =  0.4000", "WAVE FREQUENCY =  0.7000"),
                r"box\.LIS:1468: found wave frequency 0\.7, expected 0\.4")
        variant("a second structure", edit("F O R   S T R U C T U R E   1", "F O R   S T R U C T U R E   2"),
                r"box\.LIS:\d+: found structure 2, expected a listing of one structure")
        variant("the same direction twice", edit("-180.00  -90.00    0.00   90.00  180.00",
                                                 "-180.00  -90.00    0.00   90.00  -90.00").replace(
                    "   62.83   0.100    180.00", "   62.83   0.100    -90.00"),
                r"box\.LIS:353: found the direction -90 twice, expected distinct directions")

        expect_error("an unknown option", imp, case, args.lis, r"found the unknown option -rho", extra=("-rho", "1"))
        # Every option once (review finding 10: a repeat was silently last-wins).
        expect_error("-body twice", imp, case, args.lis, r"^-body: found it twice \(a, b\), expected it once$",
                     extra=("-body", "a", "-body", "b"))
        expect_error("-symmetry twice", imp, case, args.lis, r"^-symmetry: found it twice \(xz, none\), expected it once$",
                     extra=("-symmetry", "xz", "-symmetry", "none"))
        p = run([imp, "-version"])
        check("-version prints the version", p.returncode == 0 and re.fullmatch(r"aqwaToOFreq \S+\n", p.stdout) is not None,
              repr(p.stdout + p.stderr))
        expect_error("a bad body name", imp, case, args.lis, r"found the body name '1box'", extra=("-body", "1box"))
        # -body follows the one rule for names that become paths (core/Names: checkPathName): never a name that
        # leaves constant/hydroData, and the message quotes at most 80 characters of it.
        victim = os.path.join(tmp, "victim")
        for label, name, why in (("..", "..", r"it starts with '\.'"), ("a slash", "a/b", r"it holds '/'"),
                                 ("an absolute path", victim, r"it holds '/'"),
                                 ("a 300-character name", "x" * 300, r"it has 300 characters")):
            expect_error(f"-body with {label}", imp, case, args.lis,
                         r"^-body: found the body name '[^']{0,80}(\.\.\. \(\d+ bytes\))?', expected letters, "
                         r"digits, '_', '-' and '\.' \(not first\), at most 100 characters, since it names a file or "
                         r"folder; " + why + "$", extra=("-body", name))
        check("-body with an absolute path wrote nothing there", not os.path.exists(victim))
        p = run([imp, "-case", os.path.join(tmp, "nocase"), args.lis])
        # A missing -case folder is created (docs/importers/README.md, test_case_rule.py).
        check("a missing case directory is created", p.returncode == 0
              and os.path.isfile(os.path.join(tmp, "nocase", "constant", "bodies")), p.stderr)
        p = run([imp, "-case", case])
        check("no listing", p.returncode == 1 and "found no listing, expected FILE.LIS" in p.stderr)

    print(f"{'FAILED: ' + ', '.join(FAILURES) if FAILURES else 'all passed'}")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
