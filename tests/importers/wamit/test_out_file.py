#!/usr/bin/env python3
"""wamitToOFreq and the run log PREFIX.out (issue 7, item 6, "silent defaults that change answers").

    test_out_file.py --bin BUILD_DIR --data tests/importers/wamit/data --work DIR

Expected values come from the .out headers themselves, read here as text (fpso.out: g 9.81, ULEN 1, infinite
depth, XBODY 0, VOLX 97960.9, centre of buoyancy (0.788631, 0, -5.922808); tanker.out: g 9.80665, density 1025),
and from the FPSO's fpso.frc (IALTFRC = 1: VCG -1, radii of gyration 16.3, 54, 54 m). The FPSO's mass is WAMIT's
form-1 rule worked by hand: m = rho VOLX, centre of gravity (Xb, Yb, VCG), inertia about the origin
m r_ij |r_ij|, so about the centre of gravity I_G = m diag(16.3^2, 54^2, 54^2) + m (r r^T - |r|^2 I).
"""
import argparse
import os
import re
import shutil
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "..", "python"))
from ofreq import foamdict  # noqa: E402

FAILURES = []


def check(name, ok, detail=""):
    print(("ok   " if ok else "FAIL ") + name + ("" if ok or not detail else ": " + str(detail)[-1500:]))
    if not ok:
        FAILURES.append(name)


def header_value(path, pattern):
    """(line number from 1, the numbers after the label) of the first line matching pattern."""
    with open(path) as f:
        for n, line in enumerate(f, 1):
            m = re.search(pattern, line)
            if m:
                return n, [float(x) for x in m.groups()]
    raise AssertionError("%s: no line matches %s" % (path, pattern))


def run(cmd):
    return subprocess.run(cmd, capture_output=True, text=True)


def fresh(work, name, data, files):
    d = os.path.join(work, name)
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(os.path.join(d, "run"))
    os.makedirs(os.path.join(d, "case"))
    for f in files:
        shutil.copy(os.path.join(data, f), os.path.join(d, "run", f))
    return os.path.join(d, "run"), os.path.join(d, "case")


def tree(case):
    out = {}
    for d, _dirs, files in os.walk(case):
        for f in files:
            with open(os.path.join(d, f), "rb") as fh:
                out[os.path.join(d, f)] = fh.read()
    return out


def metadata(case, body="body1"):
    return foamdict.parse_file(os.path.join(case, "constant", "hydroData", body))["metadata"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--bin", required=True)
    ap.add_argument("--data", required=True)
    ap.add_argument("--work", required=True)
    a = ap.parse_args()
    imp = os.path.join(a.bin, "wamitToOFreq")
    fpso = os.path.join(a.data, "mss_fpso_wamit")
    fpso_files = ["fpso.1", "fpso.3", "fpso.hst", "fpso.frc", "fpso.cfg", "fpso.out"]

    gline, (g, ulen) = header_value(os.path.join(fpso, "fpso.out"), r"Gravity:\s+(\S+)\s+Length scale:\s+(\S+)")
    vline, (volx, _voly, _volz) = header_value(os.path.join(fpso, "fpso.out"),
                                               r"Volumes \(VOLX,VOLY,VOLZ\):\s+(\S+)\s+(\S+)\s+(\S+)")
    _l, (xb, yb, _zb) = header_value(os.path.join(fpso, "fpso.out"),
                                     r"Center of Buoyancy \(Xb,Yb,Zb\):\s+(\S+)\s+(\S+)\s+(\S+)")
    check("the FPSO header says g 9.81, ULEN 1, VOLX 97960.9", (g, ulen, volx) == (9.81, 1.0, 97960.9))

    # 1. g, ULEN and depth from the .out beside the numeric files, without -g.
    run_dir, case = fresh(a.work, "fpsoG", fpso, fpso_files)
    p = run([imp, "-case", case, os.path.join(run_dir, "fpso")])
    check("FPSO without -g imports", p.returncode == 0, p.stderr)
    if p.returncode == 0:
        md = metadata(case)
        check("g is the .out's 9.81, not 9.80665", float(md["g"]) == g, md.get("g"))
        check("ULEN is the .out's", float(md["ulen"]) == ulen, md.get("ulen"))
        check("the depth is recorded as infinite", md.get("waterDepth") == "infinite", md)
        check("the log names the .out line of g", "g 9.81 m/s^2 (%s line %d)" % (os.path.join(run_dir, "fpso.out"),
                                                                               gline) in p.stdout, p.stdout)
        # The hydrostatic stiffness scales with g: C33 = rho g Cbar33, Cbar33 from fpso.hst.
        with open(os.path.join(run_dir, "fpso.hst")) as f:
            c33bar = [float(r.split()[2]) for r in f if r.split()[:2] == ["3", "3"]][0]
        db = foamdict.parse_file(os.path.join(case, "constant", "hydroData", "body1"))
        c33 = float(db["hydrostaticStiffness"][2][2])
        check("C33 = 1025 x 9.81 x Cbar33", abs(c33 - 1025 * 9.81 * c33bar) <= 1e-12 * c33, (c33, c33bar))

    # 2. An option that contradicts the .out is a warning naming both.
    p = run([imp, "-case", case, os.path.join(run_dir, "fpso"), "-g", "9.80665", "-ulen", "2",
             "-referencePoints", "(1 0 0)"])
    check("-g 9.80665 against a 9.81 run warns", p.returncode == 0 and
          "warning: -g 9.80665 differs from the gravity 9.81 printed in %s line %d" % (
              os.path.join(run_dir, "fpso.out"), gline) in p.stdout, p.stdout + p.stderr)
    check("-ulen 2 warns", "warning: -ulen 2 differs from the length scale 1" in p.stdout, p.stdout)
    check("-referencePoints off XBODY warns", "differs from its XBODY (0 0 0)" in p.stdout, p.stdout)

    # 3. The FPSO's IALTFRC = 1 .frc with no .mmx: the mass from rho VOLX.
    p = run([imp, "-case", case, os.path.join(run_dir, "fpso"), "-frc", os.path.join(run_dir, "fpso.frc")])
    check("FPSO -frc (IALTFRC = 1, no .mmx) imports with the .out", p.returncode == 0, p.stderr)
    if p.returncode == 0:
        b = foamdict.parse_file(os.path.join(case, "constant", "bodies"))["body1"]
        m = 1025 * volx
        r = np.array([xb, yb, -1.0])  # VCG -1.00 of fpso.frc
        IG = m * np.diag([16.3 ** 2, 54.0 ** 2, 54.0 ** 2]) + m * (np.outer(r, r) - r @ r * np.eye(3))
        got_m = float(b["mass"])
        check("mass = 1025 x VOLX = %.1f kg" % m, abs(got_m - m) <= 1e-12 * m, got_m)
        com = [float(x) for x in b["centreOfMass"]]
        check("centre of mass (Xb, Yb, VCG)", np.allclose(com, r, rtol=0, atol=1e-12), com)
        I = [float(x) for x in b["inertia"]]
        want = [IG[0, 0], IG[0, 1], IG[0, 2], IG[1, 1], IG[1, 2], IG[2, 2]]
        check("inertia about the centre of mass", np.allclose(I, want, rtol=1e-12, atol=1e-6 * m), (I, want))
        check("the log says where the mass came from", "mass rho VOLX = 1025 x 97960.9" in p.stdout, p.stdout)
        # oFreq runs on the imported case (the starter controlDict solves on the database's grid).
        if os.path.isfile(os.path.join(a.bin, "oFreq")):
            q = run([os.path.join(a.bin, "oFreq"), "-case", case])
            check("oFreq solves the imported FPSO", q.returncode == 0, q.stderr)

    # Without the .out, form 1 still needs the .mmx, and says so.
    run_dir2, case2 = fresh(a.work, "fpsoNoOut", fpso, fpso_files[:-1])
    p = run([imp, "-case", case2, os.path.join(run_dir2, "fpso"), "-frc", os.path.join(run_dir2, "fpso.frc")])
    check("without .out or .mmx form 1 is an error naming both", p.returncode == 1 and ".mmx" in p.stderr and
          "the run's .out with the volumes" in p.stderr, p.stderr)

    # 4. The tanker's .out: the density line is read, and -out names the file.
    tanker = os.path.join(a.data, "mss_tanker_wamit")
    run_dir3, case3 = fresh(a.work, "tanker", tanker, ["tanker.1", "tanker.3", "tanker.hst", "tanker.cfg"])
    shutil.copy(os.path.join(tanker, "tanker.out"), os.path.join(a.work, "tanker", "run.log"))
    p = run([imp, "-case", case3, os.path.join(run_dir3, "tanker"), "-out", os.path.join(a.work, "tanker", "run.log"),
             "-rho", "1000"])
    check("tanker -out FILE imports", p.returncode == 0, p.stderr)
    check("tanker: g 9.80665 and density 1025 read",
          "g 9.80665 m/s^2, ULEN 1 m, water depth infinite, density 1025 kg/m^3" in p.stdout, p.stdout)
    check("tanker: -rho 1000 against 1025 warns",
          "warning: -rho 1000 differs from the water density 1025 printed in" in p.stdout, p.stdout)

    # 5. Bad .out files: one message with file, line, what was found and what was expected; nothing written.
    with open(os.path.join(fpso, "fpso.out")) as f:
        text = f.read().splitlines(keepends=True)
    bad = [
        ("a broken g", gline, " Gravity:     9.8x1000                Length scale:        1.00000\n",
         "found '9.8x1000' after 'Gravity:', expected g in m/s^2 (a positive number)"),
        ("a negative g", gline, " Gravity:     -9.81                Length scale:        1.00000\n",
         "found '-9.81' after 'Gravity:', expected g in m/s^2 (a positive number)"),
        ("no length scale", gline, " Gravity:     9.81\n",
         "found no 'scale:' on the line ' Gravity:     9.81', expected the length scale ULEN"),
        ("a broken depth", gline + 1, " Water depth:        deep\n",
         "found 'deep' after 'depth:', expected the water depth in m (a positive number or infinite)"),
        ("a broken volume", vline, " Volumes (VOLX,VOLY,VOLZ):           97960.9      x      97960.8\n",
         "found ' Volumes (VOLX,VOLY,VOLZ):           97960.9      x      97960.8', expected three numbers "
         "(VOLX VOLY VOLZ)"),
        ("binary in the g line", gline, " Gravity:     \x01\x02" + "9" * 300 + "\n",
         "found '\\x01\\x02999"),
    ]
    for name, line, replacement, message in bad:
        rd, cs = fresh(a.work, "bad", fpso, fpso_files)
        t = list(text)
        t[line - 1] = replacement
        with open(os.path.join(rd, "fpso.out"), "w") as f:
            f.write("".join(t))
        before = tree(cs)
        p = run([imp, "-case", cs, os.path.join(rd, "fpso")])
        want = "wamitToOFreq: error: %s:%d: %s" % (os.path.join(rd, "fpso.out"), line, message)
        check("bad .out, %s: exit 1 and '%s'" % (name, want), p.returncode == 1 and want in p.stderr and
              len(p.stderr.splitlines()) == 1 and len(p.stderr) < 400, p.stderr)
        check("bad .out, %s: nothing written" % name, tree(cs) == before)
    rd, cs = fresh(a.work, "bad", fpso, fpso_files)
    with open(os.path.join(rd, "fpso.out"), "w") as f:
        f.write("".join(l for l in text if "Gravity:" not in l))
    p = run([imp, "-case", cs, os.path.join(rd, "fpso")])
    check("a .out without the Gravity line is an error", p.returncode == 1 and "found no 'Gravity:' line" in p.stderr,
          p.stderr)
    p = run([imp, "-case", cs, os.path.join(rd, "fpso"), "-out", os.path.join(rd, "nowhere.out")])
    check("-out of a missing file is an error", p.returncode == 1 and "nowhere.out" in p.stderr, p.stderr)
    os.mkfifo(os.path.join(rd, "fifo.out"))
    p = subprocess.run([imp, "-case", cs, os.path.join(rd, "fpso"), "-out", os.path.join(rd, "fifo.out")],
                       capture_output=True, text=True, timeout=20)
    check("-out of a FIFO is an error, not a hang", p.returncode == 1, p.stderr)

    print("%d failure(s)" % len(FAILURES) if FAILURES else "all passed")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
