#!/usr/bin/env python3
"""`symmetry xz` (docs/hydro-data.md) against a database computed for the full circle (ctest capytaineSymmetry).

full.nc and half.nc (README.md) are one Capytaine 2.3.1 computation of a hull symmetric about y = 0 but not about
x = 0: full.nc for headings 0, 30, ..., 330 degrees, half.nc the same dataset restricted to 0..180. Case A imports
full.nc, case B half.nc with `-symmetry xz`; both run oFreq on all 12 headings (motion and forces). Where B's
headings 210..330 come from its mirrors 150..30 with sway, roll and yaw reversed, B must equal A, which takes
those headings from Capytaine's own solution of them. Also: without the symmetry 270 is outside the database;
`symmetry yz;`, `symmetry 3;` and a reference point off y = 0 are errors (file, line, keyword, nothing written),
in the hydroData and on the importer's command line; data that contradict the symmetry draw one warning.

    test_symmetry.py --bin BUILD_DIR [--ofreq OFREQ] [--keep DIR]

(--ofreq: another oFreq than BUILD_DIR's, e.g. an older build's, to see which checks it fails.)

Tolerance: the mesh is exactly symmetric (built as its half y >= 0 and reflected), so Capytaine's full.nc holds
X(-beta) = p X(beta) to round-off (9e-16 of the largest entry, as generate_dataset.py's author checked with
Capytaine). Both cases then solve the same 6x6 systems (condition <= 37 in oFreq's log) on the same A, B, C, M,
from excitation that agrees to ~1e-15 after 17-digit text: differences of ~1e-14 relative are expected.
RTOL = 1e-9 leaves five orders of magnitude above that and is eight below what a wrong parity or a wrong mirror
gives (the sensitivity checks below require O(1) differences for those).
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.normpath(os.path.join(HERE, "../../../.."))
sys.path.insert(0, os.path.join(TOP, "python"))
from ofreq import foamdict  # noqa: E402

RTOL = 1e-9
FLOOR = 1e-3      # entries below FLOOR x the largest of their kind (scale_key) compare absolutely: round-off,
                  # such as sway at heading 0 and the force balance's `sum`
HEADINGS = [30.0 * k for k in range(12)]
PARITY = {"surge": 1, "sway": -1, "heave": 1, "roll": -1, "pitch": 1, "yaw": -1}
REFERENCE_POINT = "(0.5 0 -0.1)"  # the dataset's rotation centre (Capytaine 2.3.1 does not store it)
HYDRO = "constant/hydroData/hull"

failures = []


def check(ok, message):
    print(("ok   " if ok else "FAIL ") + message)
    if not ok:
        failures.append(message)


def run(cmd):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=120)
    return p.returncode, p.stdout, p.stderr


def importer(bin_dir, case, dataset, *extra):
    return run([os.path.join(bin_dir, "capytaineToOFreq"), "-case", case, os.path.join(HERE, dataset), "-body",
                "hull", "-referencePoint", REFERENCE_POINT, *extra])


def write_control(case, directions):
    foamdict.write_file(os.path.join(case, "system/controlDict"), {
        "application": "oFreq", "frequencies": foamdict.Raw("database"), "directions": directions,
        "outputs": ["motion", "forces"], "writePrecision": 17,
    }, location="system", object_name="controlDict")


def outputs_of(case):
    """Everything an oFreq run writes: frequency folders and postProcessing."""
    return sorted(e for e in os.listdir(case) if e == "postProcessing" or re.fullmatch(r"[0-9.eE+-]+", e))


def read_results(case):
    """{(omega, heading index, quantity, dof): complex} from every frequency folder's motion and forces."""
    out = {}
    for folder in outputs_of(case):
        if folder == "postProcessing":
            continue
        for name in ("motion", "forces"):
            d = foamdict.parse_file(os.path.join(case, folder, name))
            omega = float(d["frequency"])
            body = d["hull"]
            dofs = body["dofs"]
            for key, rows in body.items():
                if key == "dofs" or not isinstance(rows, list):
                    continue
                quantity = "motion" if name == "motion" else key
                for j, row in enumerate(rows):
                    for i, dof in enumerate(dofs):
                        out[(omega, j, quantity, dof)] = complex(row[i][0], row[i][1])
    return out


def scale_key(w, j, q, d):
    """Motions, and forces of every category together (their `sum` is zero to round-off of the others), per
    frequency, heading and kind (translations or rotations)."""
    return w, j, q == "motion", d in ("roll", "pitch", "yaw")


def scales(results):
    """The largest |value| per scale_key."""
    s = {}
    for key, v in results.items():
        k = scale_key(*key)
        s[k] = max(s.get(k, 0.0), abs(v))
    return s


def compare_full_and_half(a, b):
    check(set(a) == set(b) and len(a) == 6 * 12 * 6 * 7,
          f"cases A and B hold the same {len(a)} entries (6 omegas x 12 headings x 6 DOFs x motion and 6 force "
          f"categories)")
    s = scales(a)
    worst = (0.0, "")
    worst_motion = 0.0
    mirrored = 0
    for key, xa in sorted(a.items()):
        w, j, q, d = key
        bound = max(abs(xa), FLOOR * s[scale_key(*key)], 1e-300)
        err = abs(b[key] - xa) / bound
        mirrored += HEADINGS[j] > 180
        if q == "motion":
            worst_motion = max(worst_motion, err)
        if err > worst[0]:
            worst = (err, f"omega {w:g} rad/s, heading {HEADINGS[j]:g}, {q} {d}: A {xa:.12g}, B {b[key]:.12g}")
    print(f"worst relative difference B (half.nc + symmetry xz) - A (full.nc): {worst[0]:.2e} at {worst[1]}; "
          f"motions alone {worst_motion:.2e}")
    check(worst[0] <= RTOL, f"B equals A to {RTOL:g} at every heading, frequency, DOF, motion and force "
                            f"({mirrored} entries at mirrored headings)")


def check_sensitivity(a):
    """The comparison could fail: on this hull a wrong parity or a wrong mirror changes answers by O(1)."""
    s = scales(a)
    wrong_parity = {d: 0.0 for d in PARITY if PARITY[d] < 0}
    wrong_mirror = 0.0
    for (w, j, q, d), x in a.items():
        if q != "motion" or HEADINGS[j] <= 180:
            continue
        scale = s[scale_key(w, j, q, d)]
        m = HEADINGS.index((360.0 - HEADINGS[j]) % 360.0)          # -beta: the right mirror
        yz = HEADINGS.index((180.0 - HEADINGS[j]) % 360.0)         # 180 - beta: the mirror of a hull symmetric about x = 0
        if d in wrong_parity:
            wrong_parity[d] = max(wrong_parity[d], abs(x - a[(w, m, q, d)]) / scale)  # parity +1 for a -1 DOF
        wrong_mirror = max(wrong_mirror, abs(x - PARITY[d] * a[(w, yz, q, d)]) / scale)
    for d, v in wrong_parity.items():
        check(v > 0.1, f"a parity +1 for {d} would change its motion by {v:.2f} of the body's largest")
    check(wrong_mirror > 0.1, f"the mirror 180 - beta would change the motions by {wrong_mirror:.2f} (fore and aft "
                              f"differ)")


def expect_error(cmd, case, what, *needles):
    before = outputs_of(case) if os.path.isdir(case) else []
    rc, out, err = run(cmd)
    found = all(n in err for n in needles)
    check(rc == 1 and found and outputs_of(case) == before if os.path.isdir(case) else rc == 1 and found,
          f"{what}: exit status {rc}, message {err.strip()!r}")
    return err


def hydro_text(case):
    with open(os.path.join(case, HYDRO)) as f:
        return f.read()


def set_hydro_text(case, text):
    with open(os.path.join(case, HYDRO), "w") as f:
        f.write(text)


def line_of(text, keyword):
    for n, line in enumerate(text.splitlines(), 1):
        if line.startswith(keyword):
            return n
    raise RuntimeError(f"no line starting with {keyword}")


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--bin", required=True, help="the build folder holding capytaineToOFreq and oFreq")
    p.add_argument("--ofreq", help="the oFreq to test (default: BUILD_DIR/oFreq)")
    p.add_argument("--keep", help="build the cases in this folder and keep them")
    a = p.parse_args(argv)
    try:
        run_checks(a)
    except (OSError, KeyError, ValueError, RuntimeError, foamdict.FoamDictError) as e:
        check(False, f"stopped: {type(e).__name__}: {e}")
    print(f"{len(failures)} failed" if failures else "all passed")
    return 1 if failures else 0


def run_checks(a):
    work = a.keep or tempfile.mkdtemp(prefix="capytaine-symmetry-")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    oFreq = a.ofreq or os.path.join(a.bin, "oFreq")
    A, B, C = (os.path.join(work, n) for n in ("A", "B", "C"))

    rc, out, err = importer(a.bin, A, "full.nc")
    check(rc == 0 and re.search(r"^symmetry", hydro_text(A), re.M) is None, f"full.nc imported without -symmetry ({rc} {err.strip()})")
    rc, out, err = importer(a.bin, B, "half.nc", "-symmetry", "xz")
    check(rc == 0 and "symmetry xz (-symmetry): written into constant/hydroData/hull" in out and "warning" not in out,
          f"half.nc imported with -symmetry xz, logged, no consistency warning ({rc} {err.strip()})")
    check(re.search(r"^symmetry +xz;", hydro_text(B), re.M) is not None, "B's hydroData declares symmetry xz;")
    for case in (A, B):
        write_control(case, HEADINGS)
        rc, out, err = run([oFreq, "-case", case])
        with open(os.path.join(case, "log.oFreq"), "w") as f:
            f.write(out + err)
        check(rc == 0 and "warning" not in out, f"oFreq on {os.path.basename(case)}: exit {rc} {err.strip()}")
    rc, out, _ = run([oFreq, "-case", B])
    check("directions by the symmetry xz of constant/hydroData/hull" in out and "270 from 90" in out,
          "B's log lists the mirrored headings (210 from 150 ... 330 from 30)")
    ra, rb = read_results(A), read_results(B)
    compare_full_and_half(ra, rb)
    check_sensitivity(ra)

    # Without the symmetry, 270 is outside the database (today's behaviour), and the message says what would help.
    importer(a.bin, C, "half.nc")
    write_control(C, [0.0, 90.0, 270.0])
    text = hydro_text(C)
    expect_error([oFreq, "-case", C], C, "no symmetry, heading 270",
                 f"{HYDRO}:{line_of(text, 'directions')}:", "found the run's direction 270 degrees outside the "
                 "hydrodynamic database of body hull", "[0, 180] degrees", "symmetry xz;", "[180, 360]")
    # A heading neither in range nor mirrored into it: a database for 0..90 with symmetry xz covers 270..360 too.
    # (half.nc covers the whole circle once mirrored, so no heading of B is out of reach.)

    # Bad values of the keyword and a reference point off the mirror plane: errors, nothing written.
    good = hydro_text(B)
    sym_line = line_of(good, "symmetry")
    for value, needle in (("yz", "found 'yz', expected none or xz"), ("3", "found 3, expected none or xz"),
                          ("(xz)", "expected none or xz")):
        set_hydro_text(B, re.sub(r"^symmetry +xz;.*$", f"symmetry {value};", good, flags=re.M))
        expect_error([oFreq, "-case", B], B, f"symmetry {value};", f"{HYDRO}:{sym_line}:", "hydroData/hull/symmetry",
                     needle)
    off = good.replace("referencePoint  (0.5 0 -0.10000000000000001);", "referencePoint  (0.5 5 -0.10000000000000001);")
    check(off != good, "the reference point line of B's hydroData was found")
    set_hydro_text(B, off)
    expect_error([oFreq, "-case", B], B, "symmetry xz with referencePoint y = 5", f"{HYDRO}:{sym_line}:",
                 "hydroData/hull/symmetry", "symmetry xz mirrors in the global plane y = 0; referencePoint",
                 "has y = 5")
    # The same three on the importer's command line: nothing written (the case is not even created).
    for extra, needles in ((["-symmetry", "yz"], ["-symmetry", "found 'yz', expected none or xz"]),
                           (["-symmetry", "3"], ["-symmetry", "found '3', expected none or xz"]),
                           (["-symmetry"], ["-symmetry: found nothing after it, expected its value"])):
        d = os.path.join(work, "D")
        expect_error([os.path.join(a.bin, "capytaineToOFreq"), "-case", d, os.path.join(HERE, "half.nc"), "-body",
                      "hull", "-referencePoint", REFERENCE_POINT, *extra], d, f"capytaineToOFreq {' '.join(extra)}",
                     *needles)
        check(not os.path.exists(d), f"capytaineToOFreq {' '.join(extra)} wrote nothing")
    d = os.path.join(work, "D")
    expect_error([os.path.join(a.bin, "capytaineToOFreq"), "-case", d, os.path.join(HERE, "half.nc"), "-body", "hull",
                  "-referencePoint", "(0.5 2 -0.1)", "-symmetry", "xz"], d, "capytaineToOFreq -symmetry xz, y = 2",
                 "-symmetry", "symmetry xz mirrors in the global plane y = 0", "hull has y = 2")
    check(not os.path.exists(d), "capytaineToOFreq -symmetry xz with y = 2 wrote nothing")

    # The other importers' -symmetry: the same option and checks (ImportedCase.cpp), written into every hydroData.
    importers = os.path.join(TOP, "tests", "importers")
    for tool, args, database in (
            ("wamitToOFreq", [os.path.join(importers, "wamit/data/mss_tanker_wamit/tanker")], "body1"),
            ("nemohToOFreq", [os.path.join(importers, "nemoh/data/singleBody")], "barge")):
        d = os.path.join(work, tool)
        os.makedirs(d)
        rc, out, err = run([os.path.join(a.bin, tool), "-case", d, "-symmetry", "xz", *args])
        path = os.path.join(d, "constant/hydroData", database)
        text = open(path).read() if os.path.isfile(path) else ""
        check(rc == 0 and re.search(r"^symmetry +xz;", text, re.M) is not None and
              f"symmetry xz (-symmetry): written into constant/hydroData/{database}" in out,
              f"{tool} -symmetry xz writes symmetry xz; ({rc} {err.strip()})")
        expect_error([os.path.join(a.bin, tool), "-case", d, "-symmetry", "yz", *args], d, f"{tool} -symmetry yz",
                     "-symmetry", "found 'yz', expected none or xz")
    d = os.path.join(work, "aqwaToOFreq")
    os.makedirs(d)
    # AQWA's reference point is the CoG, at y = 2 in this listing: not on the mirror plane.
    expect_error([os.path.join(a.bin, "aqwaToOFreq"), "-case", d, "-symmetry", "xz",
                  os.path.join(importers, "aqwa/data/ANALYSIS.LIS")], d, "aqwaToOFreq -symmetry xz, CoG at y = 2",
                 "-symmetry: symmetry xz mirrors in the global plane y = 0; the reference point of ANALYSIS has y = 2")
    check(os.listdir(d) == [], "aqwaToOFreq -symmetry xz with y = 2 wrote nothing")

    # Data that contradict the symmetry: one warning naming the database, the term, the DOFs and the frequency.
    set_hydro_text(B, good)
    db = foamdict.parse_file(os.path.join(B, HYDRO))
    db.pop("FoamFile", None)
    dofs = db["dofs"]
    sway, heave, roll = dofs.index("sway"), dofs.index("heave"), dofs.index("roll")
    for k in range(len(db["frequencies"])):  # every frequency, the worst at 1.6 rad/s
        db["addedMass"][k][sway][heave] = (0.05 if k == 3 else 0.01) * db["addedMass"][k][heave][heave]
    db["symmetry"] = foamdict.Raw("xz")
    foamdict.write_file(os.path.join(B, HYDRO), db, foam_class="hydroData", location="constant/hydroData",
                        object_name="hull")
    rc, out, err = run([oFreq, "-case", B])
    warnings = [line for line in out.splitlines() if line.startswith("warning:")]
    check(rc == 0 and len(warnings) == 1 and "constant/hydroData/hull: declares symmetry xz" in warnings[0]
          and "addedMass(sway, heave)" in warnings[0] and "at 1.6 rad/s" in warnings[0]
          and "the worst of 6 such entries" in warnings[0],
          f"asymmetric added mass: one warning ({rc}): {warnings}")
    db["addedMass"] = foamdict.parse_file(os.path.join(A, HYDRO))["addedMass"]
    db["excitation"][0][2][roll] = [0.01 * abs(complex(*db["excitation"][0][2][heave])), 0.0]  # heading 0, 1.2 rad/s
    foamdict.write_file(os.path.join(B, HYDRO), db, foam_class="hydroData", location="constant/hydroData",
                        object_name="hull")
    rc, out, err = run([oFreq, "-case", B])
    warnings = [line for line in out.splitlines() if line.startswith("warning:")]
    check(rc == 0 and len(warnings) == 1 and "the roll excitation at heading 0 degrees at 1.2 rad/s" in warnings[0],
          f"roll excitation at heading 0: one warning ({rc}): {warnings}")

    if not a.keep and not failures:
        shutil.rmtree(work, ignore_errors=True)
    elif failures:
        print(f"cases kept in {work}")


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
