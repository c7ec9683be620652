"""The one -case rule of every importer and its one all-or-nothing write (docs/importers/README.md).

For each importer (WAMIT, NEMOH, AQWA, Capytaine), on its test run:
  - a missing -case folder (two levels deep) is created, the import written into it, and the log says so;
  - an import that fails on its input creates no folder;
  - a write that fails in a folder it created (the case path so long that the files below it exceed the
    system's path limit, which even root cannot write) leaves no folder behind: one message, exit status 1;
  - a write that fails in an existing case (a file where constant/hydroData must be a folder) leaves the case
    exactly as it was, every path and every byte;
  - a -case that is a file is refused before anything is read.
On the base commit, WAMIT, NEMOH and AQWA refused a missing case and capytaineToOFreq left the folders it made
behind when its write failed.
"""
import argparse
import os
import shutil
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
