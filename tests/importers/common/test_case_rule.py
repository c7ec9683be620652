"""The one -case rule of every importer and its one all-or-nothing write (docs/importers/README.md).

For each importer (WAMIT, NEMOH, AQWA, Capytaine), on its test run:
  - a missing -case folder (two levels deep) is created, the import written into it, and the log says so;
  - an import that fails on its input creates no folder;
  - a write that fails in a folder it created (the case path so long that the files below it exceed the
    system's path limit, which even root cannot write) leaves no folder behind: one message, exit status 1;
  - a write that fails in an existing case (a file where constant/hydroData must be a folder) leaves the case
    exactly as it was, every path and every byte;
  - a -case that is a file is refused before anything is read;
  - a case folder that cannot be made leaves none of the parents it made, a failed write into 'A/../B' removes
    A and B, and a folder of the path that was there is never removed (review of issue 8);
  - SIGTERM during the write into a created case: the folder is gone and the log, redirected, says so.
  - the leftovers of the review of importerMain (review_leftovers): empty values and arguments, a -case through
    a dangling link, -rho, -g and -referencePoint bounds, -body named as typed, the created/replaced lines.
On the base commit, WAMIT, NEMOH and AQWA refused a missing case and capytaineToOFreq left the folders it made
behind when its write failed.
"""
import argparse
import os
import shutil
import signal
import subprocess
import sys

import importer_runs as ir
from test_file_access import IMPORTERS

FAILURES = []


def check(name, ok, detail=""):
    print(("ok   " if ok else "FAIL ") + name + ("" if ok else ": " + detail))
    if not ok:
        FAILURES.append(name)


def run(exe, case, inputs, cwd):
    return subprocess.run([exe, "-case", case] + inputs, cwd=cwd, capture_output=True, text=True, timeout=120)


def one_error(p, tool):
    lines = p.stderr.strip().split("\n")
    return p.returncode == 1 and len(lines) == 1 and lines[0].startswith(tool + ": error: ")


def long_case():
    """A relative case path of 4080 bytes (folders of 200 characters): its lock file fits the system's 4096-byte
    path limit, the transaction's staging folder beside it (.oFreq-staging-<pid>) does not."""
    parts = ["long"]
    length = len("long")
    while length < 4080:
        n = min(200, 4080 - length - 1)
        parts.append("d" * n)
        length += n + 1
    return os.path.join(*parts)


def signal_during_write(tool, exe, inputs, base):
    """SIGTERM while the import is written into a case it created: the process ends by the signal, the folder it
    created is gone, and the log (redirected to a file, as Allrun scripts do) says so. The write is short, so an
    attempt counts only when the signal came during it (a staging folder was seen, and no finished case)."""
    counted = 0
    for k in range(40):
        case = os.path.join(base, "sig%d" % k, "case")
        with open(os.path.join(base, "sig%d.log" % k), "w") as log:
            p = subprocess.Popen([exe, "-case", case] + inputs, cwd=base, stdout=log, stderr=subprocess.STDOUT)
            full = os.path.join(base, case)
            while p.poll() is None:
                try:
                    if any(n.startswith(".oFreq-staging-") for n in os.listdir(full)):
                        break
                except OSError:
                    pass
            if p.poll() is None:
                p.send_signal(signal.SIGTERM)
            code = p.wait(timeout=120)
        if code != -signal.SIGTERM:
            continue  # it had finished (or ended otherwise) before the signal: not counted
        with open(os.path.join(base, "sig%d.log" % k)) as f:
            text = f.read()
        if "the write had been committed" in text:
            continue  # the signal came after the commit: the case is complete and stays
        counted += 1
        check(f"{tool}: SIGTERM during the write into a created case leaves no folder ({k})",
              not os.path.exists(os.path.join(base, "sig%d" % k)) and "stopped by signal 15" in text,
              text[-400:] + " / " + str(os.path.exists(os.path.join(base, "sig%d" % k))))
        if counted >= 3:
            break
    check(f"{tool}: SIGTERM came during the write at least once in 40 attempts", counted > 0)


# The options each importer takes beyond -case (its -help).
TAKES = {"wamitToOFreq": {"-rho", "-g", "-body", "-bodies", "-referencePoint", "-frc", "-out", "-ulen"},
         "nemohToOFreq": {"-body", "-bodies", "-referencePoint"},
         "aqwaToOFreq": {"-body", "-bodies"},
         "capytaineToOFreq": {"-body", "-bodies", "-referencePoint"}}
# Two-body runs, for the message that names -body when one name is given for two bodies.
TWO_BODIES = {"wamitToOFreq": os.path.join(ir.ROOT, "tutorials", "oFreq", "RM3wamit", "wamit", "rm3"),
              "nemohToOFreq": os.path.join(ir.IMPORTERS_TESTS, "nemoh", "data", "twoBodies")}


def review_leftovers(tool, exe, inputs, base):
    """Leftovers of the review of importerMain (issue 8), each refused at once with one message naming the option,
    nothing written: an empty value of any option (-case '' failed late, -frc '' and -out '' were ignored), an
    empty argument (silently dropped), a -case through a link to a missing destination (said "File exists"),
    -rho, -g and -referencePoint beyond physical bounds (1e-320, 1e300, 1e308 were taken); -body named as typed
    (WAMIT and NEMOH said -bodies); the "created"/"replacing" lines only after the write committed."""
    def refused(what, args, *expected, case="refused"):
        p = subprocess.run([exe, "-case", case] + args, cwd=base, capture_output=True, text=True, timeout=120)
        check(f"{tool}: {what} is refused at once",
              one_error(p, tool) and all(e in p.stderr for e in expected)
              and not os.path.exists(os.path.join(base, "refused")), p.stderr[:300])

    p = subprocess.run([exe, "-case", ""] + inputs, cwd=base, capture_output=True, text=True, timeout=120)
    check(f"{tool}: -case '' is refused at once", one_error(p, tool) and "-case: found an empty value" in p.stderr
          and "read" not in p.stdout, p.stderr[:300] + p.stdout[-200:])
    for option in sorted(TAKES[tool]):
        refused(f"{option} ''", [option, ""] + inputs, f"{option}: found an empty value, expected")
    refused("an empty argument", [""] + inputs, "found an empty argument, expected the")
    refused("an empty argument after the input", inputs + [""], "found an empty argument, expected the")
    os.symlink("nowhere", os.path.join(base, "dangling"))
    for case in ("dangling", os.path.join("dangling", "case")):
        refused(f"-case {case} (a link to a missing folder)", inputs,
                "-case: found dangling, a link to the missing nowhere", case=case)
    if "-rho" in TAKES[tool]:
        for value in ("1e-320", "0.5", "1e6"):
            refused(f"-rho {value}", ["-rho", value] + inputs, f"-rho: found '{value}', expected a water density "
                    "from 1 to 1e5 kg/m^3")
        for value in ("1e300", "0.01", "101"):
            refused(f"-g {value}", ["-g", value] + inputs, f"-g: found '{value}', expected a gravity from 0.1 to "
                    "100 m/s^2")
    if "-referencePoint" in TAKES[tool]:
        for value in ("1e308 0 0", "(0 -2e6 0)"):
            refused(f"-referencePoint '{value}'", ["-referencePoint", value] + inputs,
                    "-referencePoint: found '", "', expected a coordinate from -1e6 to 1e6 m")
    if tool in TWO_BODIES:
        refused("-body NAME for a two-body run", ["-body", "a", TWO_BODIES[tool]], "-body")
        p = subprocess.run([exe, "-case", "refused", "-body", "a", TWO_BODIES[tool]], cwd=base, capture_output=True,
                           text=True, timeout=120)
        check(f"{tool}: -body NAME for a two-body run is not called -bodies", "-bodies" not in p.stderr, p.stderr)

    # A failed write into a case it would create, and into a case with constant/bodies: no line says it created
    # or replaced anything.
    p = run(exe, long_case(), inputs, base)
    check(f"{tool}: a failed write does not say it created the case",
          one_error(p, tool) and "created the case directory" not in p.stdout, p.stdout[-300:])
    case = os.path.join(base, "inTheWay")
    ir.fresh_case(case)
    with open(os.path.join(case, "constant", "hydroData"), "w") as f:
        f.write("a file in the way of the folder constant/hydroData\n")
    p = run(exe, "inTheWay", inputs, base)
    check(f"{tool}: a failed write does not say it replaced constant/bodies",
          one_error(p, tool) and "replac" not in p.stdout, p.stdout[-300:])
    # A folder of the user's at constant/hydroData/<body> is replaced, and the log says so.
    p = run(exe, "again", inputs, base)
    hydro = os.path.join(base, "again", "constant", "hydroData")
    body = sorted(os.listdir(hydro))[0]
    os.remove(os.path.join(hydro, body))
    os.makedirs(os.path.join(hydro, body))
    with open(os.path.join(hydro, body, "notes"), "w") as f:
        f.write("the user's\n")
    p = run(exe, "again", inputs, base)
    check(f"{tool}: a folder at constant/hydroData/{body} is replaced with a line that says so",
          p.returncode == 0 and f"replaced constant/hydroData/{body} (a folder, with all it held)" in p.stdout
          and os.path.isfile(os.path.join(hydro, body)), p.stderr + p.stdout[-300:])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bin", required=True, help="the folder of the importers")
    ap.add_argument("--work", required=True)
    a = ap.parse_args()
    for tool, setup in IMPORTERS:
        exe = os.path.join(a.bin, tool)
        base = os.path.join(a.work, tool)
        shutil.rmtree(base, ignore_errors=True)
        os.makedirs(base)
        inputs, files = setup(os.path.join(base, "run"))

        p = run(exe, "new/case", inputs, base)
        made = os.path.join(base, "new", "case")
        check(f"{tool}: a missing -case folder is created and written", p.returncode == 0
              and os.path.isfile(os.path.join(made, "system", "controlDict"))
              and os.path.isdir(os.path.join(made, "constant", "hydroData"))
              and "created the case directory new/case" in p.stdout, p.stderr + p.stdout[-300:])

        p = run(exe, "bad/case", [inputs[0] + ".missing"], base)
        check(f"{tool}: an import that fails on its input creates no folder",
              one_error(p, tool) and not os.path.exists(os.path.join(base, "bad")), p.stderr)

        p = run(exe, long_case(), inputs, base)
        check(f"{tool}: a write that fails in the folder it created leaves no folder",
              one_error(p, tool) and "writing the imported case failed" in p.stderr
              and not os.path.exists(os.path.join(base, "long")), p.stderr[:300])

        # Found by the review of issue 8's importerMain: a folder creation that failed part-way left the parents
        # it had made, and a '..' in the path made the removal miss the folders it had made.
        p = run(exe, os.path.join("newdir", "sub", "x" * 300), inputs, base)
        check(f"{tool}: a case folder that cannot be made leaves none of the parents it made",
              one_error(p, tool) and "cannot create the case folder" in p.stderr
              and not os.path.exists(os.path.join(base, "newdir")), p.stderr[:300])
        p = run(exe, os.path.join("dotA", "..", long_case()), inputs, base)
        check(f"{tool}: a failed write into 'A/../B' removes the folders it made, A and B",
              one_error(p, tool) and not os.path.exists(os.path.join(base, "dotA"))
              and not os.path.exists(os.path.join(base, "long")), p.stderr[:300])
        # A folder of the path that was there (another process's, or the user's) is never removed.
        os.makedirs(os.path.join(base, "theirs"))
        p = run(exe, os.path.join("theirs", long_case()), inputs, base)
        check(f"{tool}: a failed write keeps the folders of the path it did not make",
              one_error(p, tool) and os.path.isdir(os.path.join(base, "theirs"))
              and os.listdir(os.path.join(base, "theirs")) == [], p.stderr[:300])
        signal_during_write(tool, exe, inputs, base)
        review_leftovers(tool, exe, inputs, base)
        # The input's path is written into the case files: a newline or a quote in it is refused (review of issue 8:
        # a newline put raw lines into constant/bodies).
        for what, bad in (("a newline", "inj\nFoamFile { bogus 1; }\nx"), ("a quote", 'a"b')):
            p = run(exe, "injected", [bad], base)
            check(f"{tool}: an input path with {what} is refused",
                  one_error(p, tool) and "with a control character, a quote or a backslash" in p.stderr
                  and not os.path.exists(os.path.join(base, "injected")), p.stderr[:300])

        case = os.path.join(base, "case")
        ir.fresh_case(case)
        with open(os.path.join(case, "constant", "hydroData"), "w") as f:
            f.write("a file in the way of the folder constant/hydroData\n")
        before = ir.tree(case)
        p = run(exe, "case", inputs, base)
        after = ir.tree(case)
        after.pop(".oFreq-lock", None)  # the case's lock file, which every writer leaves (docs/output.md)
        check(f"{tool}: a write that fails in an existing case leaves it exactly as it was",
              one_error(p, tool) and after == before, p.stderr[:300])

        p = run(exe, files[0], inputs, base)
        check(f"{tool}: a -case that is a file is refused",
              one_error(p, tool) and "-case: found the file" in p.stderr and "expected a case directory" in p.stderr,
              p.stderr)
    print(f"{'FAILED: ' + ', '.join(FAILURES) if FAILURES else 'all passed'}")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
