#!/usr/bin/env python3
"""Checks oFreq's derived outputs on the twoBody tutorial against independent computations.

- derivative3: (i omega)^3 X, with X from the numpy implementation of the seed's equations;
- pointMotion/pointVelocity/pointAcceleration and postProcessing/points: x_p = xi + theta x (p - referencePoint),
  computed here with numpy's cross product from the reference motions;
- forces: the categories sum to zero (to 1e-9 of the largest category), and every category agrees with the numpy
  implementation: userActive (eq. 2.6), excitation (eq. 3.1), inertial omega^2 M X (eq. 4.1), radiation
  -(i omega B - omega^2 A) X and hydrostatic -C X with the hydrodynamic cross-body terms (eq. 3.2-3.5), and each
  named userReactive and crossBody force, -sum_v (i omega)^v K_v X (eq. 2.3-2.5); on the twoBody tutorial and on
  cases/twoBodyUnsymmetric, whose cross-body terms are not each other's transposes.

    test_derived_outputs.py --ofreq BUILD/oFreq
Ends with 'N passed, M failed'.
"""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "..", "python"))
import eom_reference as ref  # noqa: E402
from ofreq import foamdict  # noqa: E402

TOP = os.path.dirname(os.path.dirname(HERE))
POINTS = {"bridge": ("barge", np.array([10.0, 5.0, 8.0])), "buoyTop": ("buoy", np.array([20.0, 0.0, 3.0]))}
AXES = ["surge", "sway", "heave"]
ROTS = ["roll", "pitch", "yaw"]


def values(entry):
    """A `value` list (rows: directions, items: (re im)) as a complex array (Nd, n)."""
    return np.array([[complex(a, b) for a, b in row] for row in entry])


def point_motion(body, x_body, p):
    """(Nd, 3): xi + theta x (p - ref) for the DOFs the body has."""
    d = p - body.reference_point
    xi = np.zeros((x_body.shape[0], 3), complex)
    th = np.zeros((x_body.shape[0], 3), complex)
    for k, dof in enumerate(body.dofs):
        if dof in AXES:
            xi[:, AXES.index(dof)] = x_body[:, k]
        else:
            th[:, ROTS.index(dof)] = x_body[:, k]
    return xi + np.cross(th, d)


def reactive_force(orders, omega, x, rows, cols, what):
    """-sum_v (i omega)^v K_v x for one user force (x: (Nd, ncols)); (Nd, nrows)."""
    f = np.zeros((x.shape[0], len(rows)), complex)
    for order, spec in orders.items():
        k = ref._reactive_block(spec, rows, cols, what)
        f -= (1j * omega) ** order * (k @ x.T).T
    return f


def check_categories(case, solved, case_dir, folders, check):
    """Every category of every body's forces against the numpy implementation."""
    bodies = {b.name: b for b in case.bodies}
    for res in solved:
        w = res["frequency"]
        forces = foamdict.parse_file(os.path.join(case_dir, folders[w], "forces"))
        for i, body in enumerate(case.bodies):
            fb = forces[body.name]
            x = res["motion"][body.name]
            hydro = ref.hydro_reactive(case, body, w)
            rad = np.zeros_like(x)
            stat = np.zeros_like(x)
            if hydro:
                rad -= ((1j * w * hydro[1] - w * w * hydro[2]) @ x.T).T
                stat -= (hydro[0] @ x.T).T
            for j, per_order in ref.hydro_cross(case, body, w).items():
                xl = res["motion"][case.bodies[j].name]
                rad -= ((1j * w * per_order[1] - w * w * per_order[2]) @ xl.T).T
                if 0 in per_order:
                    stat -= (per_order[0] @ xl.T).T
            scale = max(np.abs(values(fb[k])).max() for k in ("radiation", "hydrostatic", "inertial"))
            tol = lambda want: 1e-9 * max(np.abs(want).max(), 1e-6 * scale)  # noqa: E731
            check(np.abs(values(fb["radiation"]) - rad).max() <= tol(rad),
                  "radiation -(i omega B - omega^2 A) X of %s at %g" % (body.name, w))
            check(np.abs(values(fb["hydrostatic"]) - stat).max() <= tol(stat),
                  "hydrostatic -C X of %s at %g" % (body.name, w))
            for fname in body.forces:
                f = case.forces[fname]
                if not isinstance(f, ref.ReactiveForce):
                    continue
                want = reactive_force(f.orders, w, x, body.dofs, body.dofs, fname)
                got = values(fb.get("userReactive", {}).get(fname, [[]]))
                check(got.shape == want.shape and np.abs(got - want).max() <= tol(want),
                      "userReactive %s of %s at %g" % (fname, body.name, w))
            for fname, linked in body.cross_body_forces:
                other = bodies[linked]
                want = reactive_force(case.forces[fname].orders, w, res["motion"][linked], body.dofs, other.dofs, fname)
                got = values(fb.get("crossBody", {}).get(fname, {}).get(linked, [[]]))
                check(got.shape == want.shape and np.abs(got - want).max() <= tol(want),
                      "crossBody %s/%s of %s at %g" % (fname, linked, body.name, w))


def output_folders(case_dir):
    folders = {}
    for name in os.listdir(case_dir):
        try:
            float(name)
        except ValueError:
            continue
        folders[foamdict.parse_file(os.path.join(case_dir, name, "motion"))["frequency"]] = name
    return folders


def unsymmetric_forces(ofreq, tmp, check):
    """cases/twoBodyUnsymmetric with `forces`: every category against numpy."""
    case_dir = os.path.join(tmp, "twoBodyUnsymmetric")
    src = os.path.join(TOP, "cases", "twoBodyUnsymmetric")
    for part in ("constant", "system"):
        shutil.copytree(os.path.join(src, part), os.path.join(case_dir, part))
    cd = os.path.join(case_dir, "system", "controlDict")
    text = open(cd).read()
    open(cd, "w").write(text.replace("outputs         (motion velocity acceleration);",
                                     "outputs         (motion forces);"))
    r = subprocess.run([ofreq, "-case", case_dir], capture_output=True, text=True)
    if r.returncode != 0:
        check(False, "oFreq on twoBodyUnsymmetric: " + r.stderr)
        return
    open(cd, "w").write(text)
    case = ref.read_case(case_dir)
    check_categories(case, ref.solve_case(case), case_dir, output_folders(case_dir), check)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--ofreq", required=True)
    a = ap.parse_args()
    failures = []
    checks = 0

    def check(ok, what):
        nonlocal checks
        checks += 1
        if not ok:
            failures.append(what)
            print("FAIL " + what)

    with tempfile.TemporaryDirectory(prefix="oFreq-derived-") as tmp:
        case_dir = os.path.join(tmp, "twoBody")
        src = os.path.join(TOP, "tutorials", "oFreq", "twoBody")
        for part in ("constant", "system"):
            shutil.copytree(os.path.join(src, part), os.path.join(case_dir, part))
        cd = os.path.join(case_dir, "system", "controlDict")
        text = open(cd).read()
        text = text.replace("outputs         (motion velocity acceleration);",
                            "outputs         (motion velocity acceleration derivative3 points forces);")
        text = text.replace("writePrecision  10;", "writePrecision  17;")
        open(cd, "w").write(text)
        with open(os.path.join(case_dir, "constant", "points"), "w") as f:
            f.write("FoamFile { version 2.0; format ascii; class dictionary; object points; }\n")
            for name, (body, p) in POINTS.items():
                f.write("%s { body %s; position (%r %r %r); }\n" % (name, body, *map(float, p)))
        r = subprocess.run([a.ofreq, "-case", case_dir], capture_output=True, text=True)
        if r.returncode != 0:
            print("FAIL oFreq: " + r.stderr)
            print("0 passed, 1 failed")
            return 1
        # the numpy implementation knows the response quantities only: give it the case with those
        open(cd, "w").write(text.replace("derivative3 points forces", ""))
        case = ref.read_case(case_dir)
        bodies = {b.name: b for b in case.bodies}
        solved = ref.solve_case(case)
        folders = output_folders(case_dir)
        check_categories(case, solved, case_dir, folders, check)
        for res in solved:
            w = res["frequency"]
            folder = os.path.join(case_dir, folders[w])
            d3 = foamdict.parse_file(os.path.join(folder, "derivative3"))
            for bname, x in res["motion"].items():
                got = values(d3[bname]["value"])
                want = (1j * w) ** 3 * x
                check(np.abs(got - want).max() <= 1e-9 * np.abs(want).max(), "derivative3 %s at %g" % (bname, w))
            for q, factor in (("Motion", 1), ("Velocity", 1j * w), ("Acceleration", -w * w)):
                pf = foamdict.parse_file(os.path.join(folder, "point" + q))
                for pname, (bname, p) in POINTS.items():
                    want = factor * point_motion(bodies[bname], res["motion"][bname], p)
                    got = values(pf[pname]["value"])
                    check(np.abs(got - want).max() <= 1e-9 * np.abs(want).max(), "point%s %s at %g" % (q, pname, w))
            forces = foamdict.parse_file(os.path.join(folder, "forces"))
            for bname, fb in forces.items():
                if bname in ("FoamFile", "frequency", "directions"):
                    continue
                body = bodies[bname]
                cats = [values(fb[k]) for k in ("userActive", "excitation", "radiation", "hydrostatic", "inertial")]
                cats += [values(v) for v in fb.get("userReactive", {}).values()]
                cats += [values(v) for linked in fb.get("crossBody", {}).values() for v in linked.values()]
                scale = max(np.abs(c).max() for c in cats)
                check(np.abs(values(fb["sum"])).max() <= 1e-9 * scale and np.abs(sum(cats)).max() <= 1e-9 * scale,
                      "force balance of %s at %g" % (bname, w))
                x = res["motion"][bname]
                inertial = w * w * (ref.momentum_matrix(body) @ x.T).T
                check(np.abs(values(fb["inertial"]) - inertial).max() <= 1e-9 * np.abs(inertial).max(),
                      "inertial force of %s at %g" % (bname, w))
                exc = ref.hydro_active(case, body, w, case.directions)
                check(np.abs(values(fb["excitation"]) - exc).max() <= 1e-12 * np.abs(exc).max(),
                      "excitation of %s at %g" % (bname, w))
                ua = ref.user_active_force(case, body, w)
                check(np.abs(values(fb["userActive"]) - ua[None, :]).max() <= 1e-12 * max(1.0, np.abs(ua).max()),
                      "userActive of %s at %g" % (bname, w))
        # the postProcessing table of a point carries the same numbers as the folders
        with open(os.path.join(case_dir, "postProcessing", "points", "motion", "bridge.dat")) as f:
            table = [line.split() for line in f if line.strip() and not line.startswith("#")]
        res = solved[7]
        rows = [t for t in table if float(t[0]) == res["frequency"]]
        want = point_motion(bodies["barge"], res["motion"]["barge"], POINTS["bridge"][1])
        got = np.array([complex(float(t[5]), float(t[6])) for t in rows]).reshape(want.shape)
        check(np.abs(got - want).max() <= 1e-9 * np.abs(want).max(), "postProcessing/points/motion/bridge.dat")
        unsymmetric_forces(a.ofreq, tmp, check)
    print("%d passed, %d failed" % (checks - len(failures), len(failures)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
