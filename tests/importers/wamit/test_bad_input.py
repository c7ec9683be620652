#!/usr/bin/env python3
"""Bad input for wamitToOFreq: every broken WAMIT file or option gives one message on stderr of the form
`wamitToOFreq: error: FILE:LINE: found X, expected Y` (or `wamitToOFreq: error: OPTION: found ...`), exit
status 1, and leaves the case exactly as it was.

    test_bad_input.py --bin BUILD_DIR --work DIR

Each case starts from a good copy of the tanker run (data/mss_tanker_wamit), breaks one thing, and runs the
importer into a case that already holds a file (so that "nothing written" is checked against a case that is
not empty). The last line is `N passed, M failed`.
"""
import argparse
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "data", "mss_tanker_wamit")


def lines_of(path):
    with open(path) as f:
        return f.read().splitlines(True)


def write(path, lines):
    with open(path, "w") as f:
        f.writelines(lines)


def edit(name, fn):
    """A case modifier: replaces the lines of run/NAME by fn(lines)."""
    def apply(run):
        p = os.path.join(run, name)
        write(p, fn(lines_of(p)))
    return apply


def replace_field(line, k, text):
    p = line.split()
    p[k] = text
    return "  " + "  ".join(p) + "\n"


def swap_period_blocks(lines, ncol=0):
    """Swaps the rows of the 3rd and 4th positive periods (non-monotonic, but each period still one block)."""
    periods = []
    for l in lines:
        v = l.split()[ncol]
        if float(v) > 0 and v not in periods:
            periods.append(v)
    a, b = periods[2], periods[3]
    pa = [l for l in lines if l.split()[ncol] == a]
    pb = [l for l in lines if l.split()[ncol] == b]
    i = lines.index(pa[0])
    return lines[:i] + pb + pa + lines[i + len(pa) + len(pb):]


# (name, modifier(run dir) or None, extra arguments, expected parts of the message)
CASES = [
    ("truncated .1 (last period cut short)", edit("tanker.1", lambda l: l[:-5]), [],
     ["tanker.1:1075: found no (I,J) = (5,3) row for period 0.163880E+03 s", "truncated"]),
    ("truncated .1 (last line cut mid-row)", edit("tanker.1", lambda l: l[:-1] + [l[-1][:30] + "\n"]), [],
     ["tanker.1:1080: found 4 fields, expected 5 (PER I J Abar(I,J) Bbar(I,J))"]),
    ("malformed number in .3", edit("tanker.3", lambda l: l[:99] + [replace_field(l[99], 5, "1.2E+0X")] + l[100:]), [],
     ["tanker.3:100: found '1.2E+0X' in field 6, expected a finite number"]),
    ("NaN in .1", edit("tanker.1", lambda l: l[:40] + [replace_field(l[40], 4, "NaN")] + l[41:]), [],
     ["tanker.1:41: found 'NaN' in field 5, expected a finite number"]),
    ("NaN in .hst", edit("tanker.hst", lambda l: l[:14] + [replace_field(l[14], 2, "nan")] + l[15:]), [],
     ["tanker.hst:15: found 'nan' in field 3, expected a finite number"]),
    ("Inf in .frc", edit("tanker.frc", lambda l: l[:12] + ["Inf 0 0 0 0 0\n"] + l[13:]), ["-frc", "tanker.frc"],
     ["tanker.frc:13: found 'Inf', expected EXDAMP(1,1)"]),
    # A first row whose first number is damaged is not WAMIT's NUMHDR header line (text): an error at line 1,
    # never the row dropped (the reviewer's finding 5: A(0) surge-surge silently 0).
    ("Fortran 1.#INF in the first row of .1", edit("tanker.1", lambda l: [l[0].replace("-0.100000E+01", "1.#INF")] + l[1:]),
     [], ["tanker.1:1: found '1.#INF' in field 1 of the first line, expected a number (PER I J Abar(I,J) Bbar(I,J)) "
          "or a header line of text (NUMHDR=1)"]),
    ("C hexadecimal 0x1p3 in the first row of .1", edit("tanker.1", lambda l: [l[0].replace("-0.100000E+01", "0x1p3")] + l[1:]),
     [], ["tanker.1:1: found '0x1p3' in field 1 of the first line"]),
    ("1e400 in the first row of .3", edit("tanker.3", lambda l: [replace_field(l[0], 0, "1e400")] + l[1:]),
     [], ["tanker.3:1: found '1e400' in field 1 of the first line"]),
    ("-Infinity in the first row of .hst", edit("tanker.hst", lambda l: [replace_field(l[0], 0, "-Infinity")] + l[1:]),
     [], ["tanker.hst:1: found '-Infinity' in field 1"]),
    # Finite in the file but not in SI units (review finding 4): the conversion by rho, g and ULEN overflows.
    ("1e308 in .1 (inf after rho ULEN^3)", edit("tanker.1", lambda l: [" -0.100000E+01     1     1  1.0E+308\n"] + l[1:]), [],
     ["tanker.1:1: found Abar(1,1) 1.0E+308, which times rho ULEN^3 (1025) is inf in SI units",
      "finite addedMassZero of body body1"]),
    ("1e308 in .3 (inf after rho g ULEN^3)", edit("tanker.3", lambda l: l[:99] + [replace_field(l[99], 5, "1.0E+308")] + l[100:]), [],
     ["tanker.3:100: found Re(X4) 1.0E+308", "is inf in SI units", "finite excitation of body body1"]),
    ("1e308 in .hst (inf after rho g ULEN^2)", edit("tanker.hst", lambda l: l[:14] + [replace_field(l[14], 2, "1.0E+308")] + l[15:]), [],
     ["tanker.hst:15: found Cbar(3,3) 1.0E+308", "is inf in SI units", "finite hydrostaticStiffness of body body1"]),
    # -rho 1e306 (B = Bbar rho omega ULEN^3 would overflow) is refused by the bounds of -rho (README.md).
    ("-rho 1e306 (beyond the bounds of -rho)", None, ["-rho", "1e306"],
     ["-rho: found '1e306', expected a water density from 1 to 1e5 kg/m^3"]),
    ("mode 7 in a one-body .1", edit("tanker.1", lambda l: [replace_field(l[0], 2, "7")] + l[1:]), [],
     ["tanker.1:1: found modes up to 7, expected a multiple of 6"]),
    ("two -bodies for a one-body run", None, ["-bodies", "(a b)"],
     ["tanker.1:", "found modes up to 6, expected 12 (6 per body for the 2 bodies of -bodies)"]),
    ("a .3 with fewer modes than the .1", edit("tanker.3", lambda l: [x for x in l if x.split()[2] != "6"]), [],
     ["tanker.3:", "found modes up to 5, expected the 6 modes of"]),
    ("missing .hst", lambda run: os.remove(os.path.join(run, "tanker.hst")), [],
     ["run/tanker.hst: found no file run/tanker.hst, expected WAMIT's hydrostatic restoring output (PREFIX.hst)"]),
    ("missing .1", lambda run: os.remove(os.path.join(run, "tanker.1")), [],
     ["run/tanker.1: found no file run/tanker.1, expected WAMIT's added mass and damping output (PREFIX.1)"]),
    ("missing .3 and .2", lambda run: os.remove(os.path.join(run, "tanker.3")), [],
     ["run/tanker.3: found neither run/tanker.3 nor run/tanker.2, expected WAMIT's excitation output"]),
    ("missing -frc file", None, ["-frc", "nowhere.frc"], ["nowhere.frc: found no file nowhere.frc, expected the Force Control File of -frc"]),
    ("non-monotonic periods", lambda run: (edit("tanker.1", swap_period_blocks)(run),
                                          edit("tanker.3", swap_period_blocks)(run)), [],
     ["tanker.1:", "expected a monotonic grid (periods strictly increasing like the first two)"]),
    ("a period twice in .1", edit("tanker.1", lambda l: l + l[36:54]), [],
     ["tanker.1:1081: found period 0.105000E+01 s again (its rows began at line 37)"]),
    ("inconsistent grids: a .3 period differs", edit("tanker.3", lambda l: [
        replace_field(x, 0, "0.111000E+01") if x.split()[0] == "0.110000E+01" else x for x in l]), [],
     ["tanker.3:115: found period 0.111000E+01 s as the 2nd period, expected 0.110000E+01 as in run/tanker.1:55"]),
    ("inconsistent grids: the .3 lacks the last period", edit("tanker.3", lambda l: l[:-114]), [],
     ["tanker.3:6498: found 57 periods, expected the 58 of"]),
    ("a .3 heading missing in one period", edit("tanker.3", lambda l: l[:114 + 6] + l[114 + 12:]), [],
     ["tanker.3:121: found heading 0.200000E+02 for period 0.110000E+01 s, expected heading 0.100000E+02"]),
    ("truncated .frc", edit("tanker.frc", lambda l: l[:15]), ["-frc", "tanker.frc"],
     ["tanker.frc:15: found the end of the file, expected EXDAMP(4,1) of the 6x6 matrix (a truncated file?)"]),
    # Neither the .mmx nor the run's .out (whose volumes give the mass, test_out_file.py) is there.
    ("an .frc in alternative form 1 without .mmx or .out",
     lambda run: (write(os.path.join(run, "form1.frc"),
                        ["form 1\n", "1 0 1 1 0 0 0 0 0\n", "2.5 VCG\n", "10 0 0\n", "0 70 0\n", "0 0 70\n", "0\n", "0\n"]),
                  os.remove(os.path.join(run, "tanker.out")),
                  edit("tanker.cfg", lambda l: [x for x in l if not x.startswith("IALTFRC")])(run)),
     ["-frc", "form1.frc"], ["form1.frc:3: found alternative form 1", "expected run/form1.mmx, where WAMIT writes "
                                                                         "the mass matrix it used"]),
    ("IPEROUT=4 (finite-depth wavenumbers)", edit("tanker.cfg", lambda l: l + ["\nIPEROUT=4\n"]), [],
     ["tanker.cfg:9: found IPEROUT=4 (finite-depth wavenumbers), expected 1, 2 or 3"]),
    ("IPEROUT not a number", edit("tanker.cfg", lambda l: l + ["\nIPEROUT=x\n"]), [],
     ["tanker.cfg:9: found IPEROUT=x, expected an integer value"]),
    ("-referencePoints for two bodies", None, ["-referencePoints", "((0 0 0) (1 1 1))"],
     ["-referencePoint: found 2 points, expected one per body (NBODY 1 from"]),
    # Every option once (review finding 10: a repeat was silently last-wins), both spellings of -referencePoint.
    ("-g twice", None, ["-g", "9.7", "-g", "9.9"], ["-g: found it twice (9.7, 9.9), expected it once"]),
    ("-referencePoint and -referencePoints", None, ["-referencePoint", "((0 0 0))", "-referencePoints", "((1 1 1))"],
     ["-referencePoint: found it twice (-referencePoint ((0 0 0)), -referencePoints ((1 1 1))), expected it once"]),
    ("-rho not a number", None, ["-rho", "heavy"], ["-rho: found 'heavy', expected a positive number"]),
    ("unknown option", None, ["-depth", "70"], ["found the unknown option -depth, expected one of -case -rho -g -bodies -body -referencePoint -ulen -frc -out -symmetry -help -version (wamitToOFreq -help lists them)"]),
    # A missing -case folder is created (docs/importers/README.md); a file in its place is an error.
    ("-case that is a file", None, ["-case", "run/tanker.1"], ["-case: found the file run/tanker.1, expected a case directory"]),
    ("a named point for a body that is not there", None, ["-referencePoint", "hull (0 0 0)"],
     ["-referencePoint: found the body hull, expected one of (body1)"]),
]


# (name, modifier, extra arguments, expected part of stdout): the import succeeds (exit 0) and warns.
WARNINGS = [
    ("IPEROUT=2 on a file of periods", edit("tanker.cfg", lambda l: l + ["\nIPEROUT=2\n"]), [],
     "warning: the heave excitation of body 1 is 0.00102545 C33 at the lowest frequency and 0.992925 C33 at the "
     "highest, where long waves give 1: is the first column really the frequency (IPEROUT=2 at run/tanker.cfg:9)?"),
    ("-rho other than the .frc's RHO", None, ["-rho", "1000", "-frc", "tanker.frc"],
     "warning: -rho 1000 differs from RHO 1025 of run/tanker.frc"),
]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--bin", required=True)
    ap.add_argument("--work", required=True)
    a = ap.parse_args()
    exe = os.path.join(a.bin, "wamitToOFreq")
    failed = 0
    for k, (name, modify, extra, expected) in enumerate(CASES):
        base = os.path.join(a.work, "case%02d" % k)
        shutil.rmtree(base, ignore_errors=True)
        run, case = os.path.join(base, "run"), os.path.join(base, "case")
        shutil.copytree(DATA, run)
        for f in os.listdir(run):
            os.chmod(os.path.join(run, f), 0o644)
        os.makedirs(os.path.join(case, "constant"))
        with open(os.path.join(case, "constant", "bodies"), "w") as f:
            f.write("// the user's own file: must survive\n")
        if modify:
            modify(run)
        before = sorted((d, tuple(sorted(fs))) for d, _, fs in os.walk(case))
        args = [exe, "-case", "case", "run/tanker"] + [x if x != "tanker.frc" and x != "form1.frc" else "run/" + x
                                                       for x in extra]
        if "-case" in extra:
            args = [exe, "run/tanker"] + extra
        r = subprocess.run(args, cwd=base, capture_output=True, text=True)
        after = sorted((d, tuple(sorted(fs))) for d, _, fs in os.walk(case))
        err = r.stderr.strip()
        problems = []
        if r.returncode != 1:
            problems.append("exit status %d, expected 1" % r.returncode)
        if len(err.splitlines()) != 1 or not err.startswith("wamitToOFreq: error: "):
            problems.append("stderr is not one 'wamitToOFreq: error: ' line")
        if "found" not in err or "expected" not in err:
            problems.append("the message does not say what was found and what was expected")
        for part in expected:
            if part not in err:
                problems.append("the message lacks %r" % part)
        if before != after:
            problems.append("the case changed: %s -> %s" % (before, after))
        with open(os.path.join(case, "constant", "bodies")) as f:
            if "must survive" not in f.read():
                problems.append("constant/bodies was overwritten")
        if problems:
            failed += 1
            print("FAIL %s: %s\n     stderr: %s" % (name, "; ".join(problems), err))
        else:
            print("ok   %s: %s" % (name, err))
    for k, (name, modify, extra, expected) in enumerate(WARNINGS):
        base = os.path.join(a.work, "warning%02d" % k)
        shutil.rmtree(base, ignore_errors=True)
        run = os.path.join(base, "run")
        shutil.copytree(DATA, run)
        for f in os.listdir(run):
            os.chmod(os.path.join(run, f), 0o644)
        os.makedirs(os.path.join(base, "case"))
        if modify:
            modify(run)
        args = [exe, "-case", "case", "run/tanker"] + ["run/" + x if x.endswith(".frc") else x for x in extra]
        r = subprocess.run(args, cwd=base, capture_output=True, text=True)
        if r.returncode != 0 or expected not in r.stdout:
            failed += 1
            print("FAIL %s: exit %d, stdout lacks %r\n%s%s" % (name, r.returncode, expected, r.stdout, r.stderr))
        else:
            print("ok   %s: warns" % name)
    # Alternative form 1 with its .mmx: the RM3 run (numeric files from the tutorial), rho 1000.
    base = os.path.join(a.work, "formOne")
    shutil.rmtree(base, ignore_errors=True)
    os.makedirs(os.path.join(base, "case"))
    rm3 = os.path.join(HERE, "..", "..", "..", "tutorials", "oFreq", "RM3wamit", "wamit", "rm3")
    r = subprocess.run([exe, "-case", "case", rm3, "-rho", "1000", "-g", "9.81", "-bodies", "(float spar)",
                        "-referencePoints", "((0 0 -0.72) (0 0 -21.29))",
                        "-frc", os.path.join(HERE, "data", "wecsim_rm3_wamit", "rm3.frc")],
                       cwd=base, capture_output=True, text=True)
    bodies = open(os.path.join(base, "case", "constant", "bodies")).read() if r.returncode == 0 else ""
    # rm3.mmx: MASS(1,1)/RHO = 725.8333 and 886.6873, times rho 1000; zero radii of gyration.
    if (r.returncode != 0 or "mass            725833.3" not in bodies or "mass            886687.3" not in bodies
            or "float has no inertia (zero radii of gyration)" not in r.stdout
            # the old spelling is accepted, with a note (every importer spells it -referencePoint)
            or "note: -referencePoints is spelt -referencePoint now" not in r.stdout):
        failed += 1
        print("FAIL alternative form 1 with rm3.mmx: exit %d\n%s%s%s" % (r.returncode, r.stdout, r.stderr, bodies))
    else:
        print("ok   alternative form 1 with rm3.mmx: masses 725833.3 and 886687.3 kg, warns of zero inertia")
    print("%d passed, %d failed" % (len(CASES) + len(WARNINGS) + 1 - failed, failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
