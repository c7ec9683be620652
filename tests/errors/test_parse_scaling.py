#!/usr/bin/env python3
"""Reading a case is linear in its size (issue 7, item 2: "100,000 forces read in about a second").

Usage: python3 tests/errors/test_parse_scaling.py --bin BUILD_DIR [--small 20000] [--large 100000]

Writes two cases that differ only in the number N of user forces (one heave body listing N reactive forces,
constant/forces defining them) and runs oFreq on each (one frequency: the solve is negligible). The CPU time of
a linear reader grows 5x from 20,000 to 100,000 forces, a quadratic one 25x (the reader before this test took
0.55 s and 28 s: 51x). The check is a ratio, not an absolute time, so that a loaded or slow machine does not
fail it: CPU time (user + system, not wall time) of the best of two runs, and the large case may take at most
12x the small one. Absolute speed is measured by bench/parserBenchmark (Google Benchmark).

Then the per-frequency setup (review finding 13: `frequencies { start 0.1; end 1; number 1e6; }` spent 21 s before
the solve): cases with 200,000 and 1,000,000 frequencies whose postProcessing is a link out of the case, so that
oFreq reads the case, names every frequency folder, checks the folders for links and stops there with its error
(exit 1), before solving. The 1e6 case may take at most 12x the 2e5 one (linear 5x), and at most the CPU time of
reading the large forces case above (the machine's calibration: the setup before this test took 6.5 times that,
an lstat and a std::set insert per frequency; now about a quarter).
"""

import argparse
import os
import resource
import shutil
import subprocess
import sys
import tempfile


def make_case(root: str, n: int) -> None:
    os.makedirs(os.path.join(root, "system"))
    os.makedirs(os.path.join(root, "constant"))
    with open(os.path.join(root, "system", "controlDict"), "w") as f:
        f.write("frequencies (1);\noutputs (motion);\n")
    with open(os.path.join(root, "constant", "bodies"), "w") as f:
        f.write("buoy\n{\n    mass 1;\n    centreOfMass (0 0 0);\n    dofs (heave);\n    forces (")
        f.write(" ".join("f%d" % i for i in range(n)))
        f.write(");\n}\n")
    with open(os.path.join(root, "constant", "forces"), "w") as f:
        for i in range(n):
            f.write("f%d\n{\n    type reactive;\n    stiffness { heave { heave 1; } }\n}\n" % i)


def make_frequency_case(root: str, n: int) -> None:
    """One heave body on n frequencies, postProcessing a link to a folder outside the case (oFreq's error)."""
    os.makedirs(os.path.join(root, "case", "system"))
    os.makedirs(os.path.join(root, "case", "constant"))
    os.makedirs(os.path.join(root, "outside"))
    os.symlink(os.path.join("..", "outside"), os.path.join(root, "case", "postProcessing"))
    with open(os.path.join(root, "case", "system", "controlDict"), "w") as f:
        f.write("frequencies { start 0.1; end 1; number %d; }\noutputs (motion);\n" % n)
    with open(os.path.join(root, "case", "constant", "bodies"), "w") as f:
        f.write("buoy\n{\n    mass 1;\n    centreOfMass (0 0 0);\n    dofs (heave);\n    forces (spring);\n}\n")
    with open(os.path.join(root, "case", "constant", "forces"), "w") as f:
        f.write("spring\n{\n    type reactive;\n    stiffness { heave { heave 1; } }\n}\n")


def cpu_seconds(cmd, timeout: float, expect_status: int = 0, expect_text: str = "") -> float:
    """CPU time of the run; inf when it takes longer than `timeout` seconds of wall time."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    try:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=timeout)
    except subprocess.TimeoutExpired:
        return float("inf")
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    err = p.stderr.decode(errors="replace")
    if p.returncode != expect_status or expect_text not in err:
        raise RuntimeError("oFreq exited with %d, expected %d%s: %s" % (
            p.returncode, expect_status, " and '%s'" % expect_text if expect_text else "", err))
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin", required=True)
    ap.add_argument("--small", type=int, default=20000)
    ap.add_argument("--large", type=int, default=100000)
    ap.add_argument("--max-ratio", type=float, default=12.0)
    args = ap.parse_args()
    ofreq = os.path.join(os.path.abspath(args.bin), "oFreq")
    tmp = tempfile.mkdtemp(prefix="ofreq_scaling_")
    try:
        times = {}
        for n in (args.small, args.large):
            case = os.path.join(tmp, "n%d" % n)
            make_case(case, n)
            # a quadratic reader would take hours on the large case: stop it well past the ratio allowed
            timeout = 120 if not times else 60 + 4 * args.max_ratio * max(times.values())
            times[n] = min(cpu_seconds([ofreq, "-case", case], timeout) for _ in range(2))
            print("%7d forces: %.3f s CPU" % (n, times[n]))
            shutil.rmtree(case)
        ratio = times[args.large] / max(times[args.small], 1e-3)
        expected = args.large / args.small
        ok = ratio <= args.max_ratio
        print("%s ratio %.1f for %.0fx the forces (linear %.0f, quadratic %.0f; limit %.0f)" %
              ("ok  " if ok else "FAIL", ratio, expected, expected, expected ** 2, args.max_ratio))
        results = [ok]

        setup = {}
        for n in (200000, 1000000):
            root = os.path.join(tmp, "f%d" % n)
            make_frequency_case(root, n)
            timeout = 120 if not setup else 60 + 4 * args.max_ratio * max(setup.values())
            setup[n] = min(cpu_seconds([ofreq, "-case", os.path.join(root, "case")], timeout, 1,
                                       "postProcessing in the case is a symbolic link") for _ in range(2))
            print("%7d frequencies: %.3f s CPU to the check before the solve" % (n, setup[n]))
            shutil.rmtree(root)
        ratio = setup[1000000] / max(setup[200000], 1e-3)
        ok = ratio <= args.max_ratio
        print("%s ratio %.1f for 5x the frequencies (linear 5, quadratic 25; limit %.0f)" %
              ("ok  " if ok else "FAIL", ratio, args.max_ratio))
        results.append(ok)
        ok = setup[1000000] <= times[args.large]
        print("%s 1e6 frequencies' setup %.3f s CPU, at most the %.3f s of reading %d forces" %
              ("ok  " if ok else "FAIL", setup[1000000], times[args.large], args.large))
        results.append(ok)
        print("%d passed, %d failed" % (results.count(True), results.count(False)))
        return 0 if all(results) else 1
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
