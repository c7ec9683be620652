#!/usr/bin/env python3
"""The starter system/controlDict of the importers (issue 7, item 6): an import into an empty folder writes one
(`frequencies database; directions database; outputs (motion);` under a FoamFile header), `oFreq` then runs on
it and solves at the database's own frequencies and directions; an import into a case that has a controlDict
leaves it byte-identical, and the log says which.

    test_starter_control.py --wamit BIN --aqwa BIN --nemoh BIN --ofreq BIN --data tests/importers --work DIR

The WAMIT run's frequencies are checked against its own tanker.1 periods (omega = 2 pi / T, period rows > 0) and
headings against tanker.3; for AQWA and NEMOH against the frequencies and directions the database file lists.
"""
import argparse
import math
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "python"))
sys.path.insert(0, os.path.join(HERE, "..", "..", "..", "python"))
from ofreq import foamdict  # noqa: E402
import random_cases  # noqa: E402

FAILURES = []


def check(name, ok, detail=""):
    print(("ok   " if ok else "FAIL ") + name + ("" if ok or not detail else ": " + str(detail)))
    if not ok:
        FAILURES.append(name)


def run(cmd):
    return subprocess.run(cmd, capture_output=True, text=True)


def wamit_grid(data):
    periods, headings = set(), set()
    with open(os.path.join(data, "tanker.1")) as f:
        for line in f:
            w = line.split()
            if w and float(w[0]) > 0:
                periods.add(float(w[0]))
    with open(os.path.join(data, "tanker.3")) as f:
        for line in f:
            w = line.split()
            if w:
                headings.add(float(w[1]))
    return sorted(2 * math.pi / T for T in periods), sorted(headings)


def database_grid(case):
    folder = os.path.join(case, "constant", "hydroData")
    d = foamdict.parse_file(os.path.join(folder, sorted(os.listdir(folder))[0]))
    return [float(x) for x in d["frequencies"]], [float(x) for x in d["directions"]]


def one_importer(name, cmd_for, ofreq, work, expected):
    case = os.path.join(work, name)
    shutil.rmtree(case, ignore_errors=True)
    os.makedirs(case)
    p = run(cmd_for(case))
    check(name + ": imports into an empty folder", p.returncode == 0, p.stderr)
    control = os.path.join(case, "system", "controlDict")
    check(name + ": writes system/controlDict", os.path.isfile(control))
    if not os.path.isfile(control):
        return
    check(name + ": logs the starter", "wrote a starter system/controlDict" in p.stdout, p.stdout[-500:])
    d = foamdict.parse_file(control)
    check(name + ": a FoamFile header, class dictionary, object controlDict",
          d.get("FoamFile", {}).get("class") == "dictionary" and d["FoamFile"].get("object") == "controlDict")
    check(name + ": database grid, motion", d.get("frequencies") == "database" and d.get("directions") == "database"
          and d.get("outputs") == ["motion"], d)
    with open(control) as f:
        check(name + ": says the importer wrote it", "written by the importer" in f.read())
    p = run([ofreq, "-case", case])
    check(name + ": oFreq runs on the starter", p.returncode == 0, p.stderr)
    freqs, dirs = expected(case)
    got = sorted(float(m["motion"]["frequency"]) for _n, _v, m in random_cases.read_output(case))
    check(name + ": solved at the database's %d frequencies" % len(freqs),
          len(got) == len(freqs) and all(abs(a - b) <= 1e-12 * b for a, b in zip(got, freqs)), (got, freqs))
    outs = random_cases.read_output(case)
    if outs:
        got_dirs = [float(b) for b in outs[0][2]["motion"]["directions"]]
        check(name + ": and its %d directions" % len(dirs),
              len(got_dirs) == len(dirs) and all(abs(a - b) <= 1e-12 * max(1, abs(b)) for a, b in zip(got_dirs, dirs)),
              (got_dirs, dirs))

    # A controlDict of the user's is never touched.
    mine = b'FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }\n' \
           b'// mine\r\nfrequencies (0.5);   \n'
    with open(control, "wb") as f:
        f.write(mine)
    p = run(cmd_for(case))
    with open(control, "rb") as f:
        check(name + ": a second import leaves the user's controlDict byte-identical", p.returncode == 0
              and f.read() == mine, p.stderr)
    check(name + ": logs that it kept it", "kept the existing system/controlDict" in p.stdout, p.stdout[-500:])
    check(name + ": does not list it as written", "wrote system/controlDict" not in p.stdout)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    for k in ("wamit", "aqwa", "nemoh", "ofreq", "data", "work"):
        ap.add_argument("--" + k, required=True)
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    tanker = os.path.join(a.data, "wamit", "data", "mss_tanker_wamit")
    one_importer("wamitToOFreq", lambda case: [a.wamit, "-case", case, os.path.join(tanker, "tanker"),
                                                "-frc", os.path.join(tanker, "tanker.frc")],
                 a.ofreq, a.work, lambda case: wamit_grid(tanker))
    one_importer("aqwaToOFreq", lambda case: [a.aqwa, "-case", case, os.path.join(a.data, "aqwa", "data",
                                                                                    "ANALYSIS.LIS")],
                 a.ofreq, a.work, database_grid)
    one_importer("nemohToOFreq", lambda case: [a.nemoh, "-case", case, os.path.join(a.data, "nemoh", "data",
                                                                                      "singleBody")],
                 a.ofreq, a.work, database_grid)
    print("%d failure(s)" % len(FAILURES) if FAILURES else "all passed")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
