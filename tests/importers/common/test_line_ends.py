#!/usr/bin/env python3
"""Every importer's text files read alike whatever wrote them: a UTF-8 byte-order mark is skipped, LF, CRLF and
lone-CR (old Mac) line ends are accepted, and line numbers in messages are the editor's.

    test_line_ends.py --bin BUILD_DIR --work DIR

For each text input of a complete run (WAMIT: the tanker's .1 .3 .hst .cfg .frc .out and the RM3 form-1 .frc
with its .mmx; NEMOH: Nemoh.cal, Mechanics/*.dat, results/*.tec; AQWA: the .LIS), two variants of that one file
(a byte-order mark with CRLF line ends; CR-only line ends) must import to exactly the bytes the plain run writes.
Then a damaged number in a CR-only file must be reported at its own line, and running out of memory while
reading a file must name it. The last line is `N passed, M failed`.
"""
import argparse
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fuzz_importers as fz  # noqa: E402  (the seed runs)
import importer_runs as ir  # noqa: E402

DATA = ir.IMPORTERS_TESTS
RM3 = os.path.join(ir.ROOT, "tutorials", "oFreq", "RM3wamit", "wamit")
RM3_FRC = os.path.join(DATA, "wamit", "data", "wecsim_rm3_wamit")


def seed_wamit_out(run):
    """The tanker seed with its run log (.out, read for rho, g and ULEN when it is there)."""
    args, files = fz.seed_wamit(run)
    shutil.copy(os.path.join(fz.TANKER, "tanker.out"), run)
    return args, files + ["tanker.out"]


def seed_wamit_form1(run):
    """The RM3 run with an alternative form 1 .frc and its .mmx (the masses)."""
    os.makedirs(run)
    for f in ("rm3.1", "rm3.3", "rm3.hst", "rm3.cfg"):
        shutil.copy(os.path.join(RM3, f), run)
    for f in ("rm3.frc", "rm3.mmx"):
        shutil.copy(os.path.join(RM3_FRC, f), run)
    return (["run/rm3", "-rho", "1000", "-g", "9.81", "-bodies", "(float spar)", "-referencePoint",
             "((0 0 -0.72) (0 0 -21.29))", "-frc", "run/rm3.frc"], ["rm3.frc", "rm3.mmx"])


SEEDS = [("wamitToOFreq", "wamit tanker", seed_wamit_out),
         ("wamitToOFreq", "wamit RM3 form 1", seed_wamit_form1),
         ("nemohToOFreq", "nemoh twoBodies", fz.seed_nemoh),
         ("aqwaToOFreq", "aqwa", fz.seed_aqwa)]


def lf(data: bytes) -> bytes:
    return data.replace(b"\r\n", b"\n").replace(b"\r", b"\n")


VARIANTS = [("BOM + CRLF", lambda d: b"\xef\xbb\xbf" + lf(d).replace(b"\n", b"\r\n")),
            ("CR only", lambda d: lf(d).replace(b"\n", b"\r"))]


def imported(exe, seed, base, change=None):
    """(exit status, stderr, the case's files) of importing the seed run in base/, `change(run)` applied first."""
    shutil.rmtree(base, ignore_errors=True)
    os.makedirs(base)
    run, case = os.path.join(base, "run"), os.path.join(base, "case")
    args, files = seed(run)
    os.makedirs(case)
    if change:
        change(run)
    r = subprocess.run([exe, "-case", "case"] + args, cwd=base, capture_output=True)
    out = {k: v for k, v in ir.tree(case).items() if not k.startswith(".oFreq-")}
    return r.returncode, r.stderr.decode("utf-8", "replace").strip(), out, files


def rewrite(rel, fn):
    def change(run):
        p = os.path.join(run, rel)
        with open(p, "rb") as f:
            data = f.read()
        with open(p, "wb") as f:
            f.write(fn(data))
    return change


def damage_line(line_no, field, text):
    """LF text with field `field` of line `line_no` (from 1) replaced by `text`."""
    def fn(data):
        lines = lf(data).split(b"\n")
        parts = lines[line_no - 1].split()
        parts[field] = text
        lines[line_no - 1] = b"  " + b"  ".join(parts)
        return b"\n".join(lines)
    return fn


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--bin", required=True)
    ap.add_argument("--work", required=True)
    a = ap.parse_args()
    passed = failed = 0

    def result(name, problems, err=""):
        nonlocal passed, failed
        if problems:
            failed += 1
            print("FAIL %s: %s\n     stderr: %s" % (name, "; ".join(problems), err))
        else:
            passed += 1
            print("ok   %s" % name)

    for k, (tool, label, seed) in enumerate(SEEDS):
        exe = os.path.join(a.bin, tool)
        rc, err, plain, files = imported(exe, seed, os.path.join(a.work, "plain%d" % k))
        result("%s: the plain run imports" % label, [] if rc == 0 and plain else ["exit status %d" % rc], err)
        for rel in files:
            for v, (vname, fn) in enumerate(VARIANTS):
                name = "%s: %s with %s" % (label, rel, vname)
                base = os.path.join(a.work, "run%d_%s_%d" % (k, rel.replace("/", "_"), v))
                rc, err, out, _ = imported(exe, seed, base, rewrite(rel, fn))
                problems = [] if rc == 0 else ["exit status %d, expected 0" % rc]
                if rc == 0:
                    differ = sorted(set(out) ^ set(plain)) + sorted(q for q in out if q in plain and out[q] != plain[q])
                    if differ:
                        problems.append("the case differs from the plain run's in %s" % ", ".join(differ))
                result(name, problems, err)

    # A damaged number in a CR-only file (a lone CR ends each line) is reported at its own line.
    damaged = [("wamitToOFreq", fz.seed_wamit, "tanker.3", 10, 5, "run/tanker.3:10: found '1.2E+0X'"),
               ("wamitToOFreq", fz.seed_wamit, "tanker.hst", 4, 2, "run/tanker.hst:4: found '1.2E+0X'"),
               ("nemohToOFreq", fz.seed_nemoh, "Mechanics/Kh.dat", 3, 2, "Mechanics/Kh.dat:3: found '1.2E+0X'")]
    for k, (tool, seed, rel, line_no, field, expected) in enumerate(damaged):
        for v, (vname, fn) in enumerate(VARIANTS):
            change = rewrite(rel, lambda d, fn=fn: fn(damage_line(line_no, field, b"1.2E+0X")(d)))
            rc, err, _, _ = imported(os.path.join(a.bin, tool), seed, os.path.join(a.work, "damaged%d_%d" % (k, v)),
                                     change)
            problems = [] if rc == 1 else ["exit status %d, expected 1" % rc]
            if expected not in err:
                problems.append("the message lacks %r" % expected)
            result("%s with %s: a damaged number at line %d is reported there" % (rel, vname, line_no), problems, err)
    # Running out of memory while reading a text file names it (a 200 MB .1 in a 150 MB address space; not
    # under sanitizers, which reserve terabytes of shadow memory).
    if "ASAN_OPTIONS" not in os.environ:
        def small_address_space():
            import resource
            resource.setrlimit(resource.RLIMIT_AS, (150 << 20, 150 << 20))

        def huge(run):
            with open(os.path.join(run, "tanker.1"), "ab") as f:
                f.write(b"x" * (200 << 20))
        base = os.path.join(a.work, "outOfMemory")
        shutil.rmtree(base, ignore_errors=True)
        os.makedirs(os.path.join(base, "case"))
        fz.seed_wamit(os.path.join(base, "run"))
        huge(os.path.join(base, "run"))
        r = subprocess.run([os.path.join(a.bin, "wamitToOFreq"), "-case", "case", "run/tanker"], cwd=base,
                           capture_output=True, preexec_fn=small_address_space)
        err = r.stderr.decode("utf-8", "replace").strip()
        expected = "run/tanker.1: out of memory while reading run/tanker.1"
        problems = [] if r.returncode == 1 else ["exit status %d, expected 1" % r.returncode]
        if expected not in err:
            problems.append("the message lacks %r" % expected)
        result("a 200 MB tanker.1 in a 150 MB address space: out of memory, naming the file", problems, err)
        shutil.rmtree(base, ignore_errors=True)
    print("%d passed, %d failed" % (passed, failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
