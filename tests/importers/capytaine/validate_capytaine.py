#!/usr/bin/env python3
"""capytaineToOFreq + oFreq against Capytaine's own RAOs (capytaine.post_pro.rao), on the datasets in data/.

For each dataset: import it into a fresh case (bodies from its inertia_matrix), add the user forces Capytaine's
rao was given (the two-cylinder spring and damper, the RM3 PTO) as oFreq reactive and cross-body forces, run
oFreq at the dataset's frequencies and headings, and compare every motion with the complex conjugate of
Capytaine's RAO (Capytaine: exp(-i omega t), oFreq: exp(+i omega t)). Needs numpy only (not Capytaine).

    validate_capytaine.py --bin BUILD_DIR [--only NAME] [--keep DIR]

Tolerance (the reasoning is in data/README.md): entry by entry, per frequency, heading and body with s_b the
body's largest |RAO| there,
    |x_oFreq - conj(x_Capytaine)| <= RTOL * max(|x_Capytaine|, FLOOR * s_b)
so entries above FLOOR * s_b agree to RTOL relative, and the round-off entries below it (sway in head seas)
to RTOL * FLOOR * s_b absolute.
"""
import argparse
import csv
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.normpath(os.path.join(HERE, "../../.."))
sys.path.insert(0, os.path.join(TOP, "python"))
from ofreq import foamdict  # noqa: E402

RTOL = 1e-9
FLOOR = 1e-3
DOF_NAMES = {"surge": "Surge", "sway": "Sway", "heave": "Heave", "roll": "Roll", "pitch": "Pitch", "yaw": "Yaw"}


def relative_coupling(name, dof, value):
    """A relative spring (order 0) or damper (order 1) on `dof` between two bodies, as oFreq forces: the same
    coefficient on each body's own DOF and minus it from each body to the other (docs/case-format.md)."""
    key = "stiffness" if name.endswith("Spring") else "damping"
    return {name: {"type": "reactive", key: {dof: {dof: value}}},
            name + "Cross": {"type": "crossBody", key: {dof: {dof: -value}}}}


# name: (dataset, importer arguments, RAO file, {force name: (dof, value)} between the two bodies)
DATASETS = {
    "sphere": ("data/sphere.nc", [], "data/sphere.rao.csv", {}),
    "barge": ("data/barge.nc", [], "data/barge.rao.csv", {}),
    "twoCylinders": ("data/twoCylinders.nc", [], "data/twoCylinders.rao.csv",
                     {"surgeSpring": ("surge", 2000.0), "heaveDamper": ("heave", 1500.0)}),
    "rm3": ("../../../tutorials/oFreq/RM3capytaine/rm3_hydrodynamics.nc",
            ["-referencePoint", "rm3_float (0 0 -0.72)", "-referencePoint", "rm3_spar (0 0 -21.29)"],
            "data/rm3.rao.csv", {"ptoDamper": ("heave", 1.2e6)}),
}


def read_rao(path):
    """{(omega, direction_rad, dof name): complex} and the sorted omegas and directions."""
    rao = {}
    with open(path) as f:
        rows = [line for line in f if not line.startswith("#")]
    for r in csv.DictReader(rows):
        rao[(float(r["omega"]), float(r["wave_direction"]), r["dof"])] = complex(float(r["re"]), float(r["im"]))
    omegas = sorted({k[0] for k in rao})
    directions = sorted({k[1] for k in rao})
    return rao, omegas, directions


def run(cmd, cwd=None):
    p = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if p.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed ({p.returncode}):\n{p.stdout}")
    return p.stdout


def build_case(case, bin_dir, dataset, args, forces, omegas, directions):
    log = run([os.path.join(bin_dir, "capytaineToOFreq"), "-case", case, os.path.join(HERE, dataset)] + args)
    with open(os.path.join(case, "log.capytaineToOFreq"), "w") as f:
        f.write(log)
    foamdict.write_file(os.path.join(case, "system/controlDict"), {
        "application": "oFreq",
        "frequencies": list(omegas),
        "directions": [float(np.degrees(b)) for b in directions],
        "outputs": ["motion"],
        "writePrecision": 17,
    }, location="system", object_name="controlDict")
    if forces:
        bodies_path = os.path.join(case, "constant/bodies")
        bodies = foamdict.parse_file(bodies_path)
        bodies.pop("FoamFile", None)
        names = list(bodies)
        assert len(names) == 2, names
        all_forces = {}
        for name, (dof, value) in forces.items():
            all_forces.update(relative_coupling(name, dof, value))
        for me, other in ((names[0], names[1]), (names[1], names[0])):
            bodies[me]["forces"] = list(forces)
            bodies[me]["crossBodyForces"] = {name + "Cross": other for name in forces}
        foamdict.write_file(bodies_path, bodies, location="constant", object_name="bodies")
        foamdict.write_file(os.path.join(case, "constant/forces"), all_forces, location="constant",
                            object_name="forces")
    run([os.path.join(bin_dir, "oFreq"), "-case", case])


def read_motions(case, omegas):
    """{(omega index, direction index, body): (dofs, complex values)} from the frequency folders."""
    out = {}
    folders = []
    for entry in os.listdir(case):
        try:
            float(entry)
        except ValueError:
            continue
        if os.path.isfile(os.path.join(case, entry, "motion")):
            folders.append(entry)
    if len(folders) != len(omegas):
        raise RuntimeError(f"found {len(folders)} frequency folders, expected {len(omegas)}")
    for entry in folders:
        d = foamdict.parse_file(os.path.join(case, entry, "motion"))
        w = float(d["frequency"])
        k = int(np.argmin([abs(w - x) for x in omegas]))
        if abs(omegas[k] - w) > 1e-12 * w:
            raise RuntimeError(f"{entry}/motion: frequency {w} is not one of the dataset's")
        for body, e in d.items():
            if not isinstance(e, dict) or "value" not in e:
                continue
            dofs = e["dofs"] if isinstance(e["dofs"], list) else [e["dofs"]]
            for j, row in enumerate(e["value"]):
                out[(k, j, body)] = (dofs, np.array([complex(c[0], c[1]) for c in row]))
    return out


def compare(name, case, rao, omegas, directions, multibody):
    motions = read_motions(case, omegas)
    worst = (0.0, "")
    worst_unconjugated = 0.0
    count = significant = 0
    failures = []
    for (k, j, body), (dofs, x) in sorted(motions.items()):
        keys = [(omegas[k], directions[j], (body + "__" if multibody else "") + DOF_NAMES[d]) for d in dofs]
        missing = [key[2] for key in keys if key not in rao]
        if missing:
            raise RuntimeError(f"{name}: no Capytaine RAO for {missing} (body names must be the dataset's)")
        ref = np.array([rao[key] for key in keys])
        expected = np.conj(ref)  # exp(-i omega t) -> exp(+i omega t)
        scale = np.max(np.abs(ref))
        for i, d in enumerate(dofs):
            count += 1
            bound = max(abs(ref[i]), FLOOR * scale)
            err = abs(x[i] - expected[i]) / bound
            if abs(ref[i]) >= FLOOR * scale:
                significant += 1
                worst_unconjugated = max(worst_unconjugated, abs(x[i] - ref[i]) / abs(ref[i]))
            where = f"omega {omegas[k]:.6g} rad/s, heading {np.degrees(directions[j]):.6g} deg, {body} {d}"
            if err > worst[0]:
                worst = (err, f"{where}: oFreq {x[i]:.10g}, conj(Capytaine) {expected[i]:.10g}")
            if err > RTOL:
                failures.append(f"{where}: oFreq {x[i]:.10g}, conj(Capytaine) {expected[i]:.10g}, "
                                f"difference {err:.2e} of max(|x|, {FLOOR} s_b)")
    if count != len(rao):
        raise RuntimeError(f"{name}: compared {count} entries, Capytaine has {len(rao)}")
    print(f"{name}: {len(omegas)} frequencies x {len(directions)} headings, {count} entries ({significant} "
          f"significant): worst difference {worst[0]:.2e} (tolerance {RTOL:g}) at {worst[1]}")
    print(f"{name}: without the conjugation the worst significant entry would differ by {worst_unconjugated:.2e}")
    if worst_unconjugated < 1e-3:
        failures.append("the RAOs are (nearly) real: this dataset cannot tell whether the excitation was conjugated")
    for f in failures[:10]:
        print(f"  FAIL {f}")
    return not failures


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--bin", required=True, help="the build folder holding capytaineToOFreq and oFreq")
    p.add_argument("--only", help="one dataset: " + ", ".join(DATASETS))
    p.add_argument("--keep", help="build the cases in this folder and keep them")
    a = p.parse_args(argv)
    names = [a.only] if a.only else list(DATASETS)
    passed = failed = 0
    for name in names:
        dataset, args, rao_file, forces = DATASETS[name]
        rao, omegas, directions = read_rao(os.path.join(HERE, rao_file))
        work = os.path.join(a.keep, name) if a.keep else tempfile.mkdtemp(prefix=f"capytaine-{name}-")
        shutil.rmtree(work, ignore_errors=True)
        try:
            build_case(work, a.bin, dataset, args, forces, omegas, directions)
            ok = compare(name, work, rao, omegas, directions, multibody=any("__" in k[2] for k in rao))
        except (RuntimeError, OSError, foamdict.FoamDictError) as e:
            print(f"{name}: FAIL {e}")
            ok = False
        passed += ok
        failed += not ok
        if not a.keep and ok:
            shutil.rmtree(work, ignore_errors=True)
        elif not ok:
            print(f"{name}: case kept in {work}")
    print(f"{passed} passed, {failed} failed")
    return 0 if failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
