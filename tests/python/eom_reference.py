#!/usr/bin/env python3
"""Independent numpy reference implementation of oFreq's equations of motion.

Written from the specification only -- the seed document "Equation Of Motion Solver"
(DMS1303-002-110-05, /work/shared/seed/equation-of-motion-solver.md), sections 2 to 7, as
generalised by issue 2, and docs/hydro-data.md -- never from the C++ sources, so that
agreement between the two is evidence that both are right.

The global system solved at every wave frequency omega is (seed eq. 6.1 and 7.3)

    sum_v (i omega)^v K_v X = F

where, per derivative order v, K_v is assembled from the bodies' blocks (eq. 5.1):
    diagonal blocks    user reactive forces (eq. 2.7) + hydrodynamic reactive matrices
                       (eq. 3.2 hydrostatic stiffness, v = 0; eq. 3.3 radiation damping, v = 1;
                       eq. 3.4 added mass, v = 2 -- the seed mislabels added mass as 1st order)
                       + for v = 2 the rigid-body momentum matrix (eq. 4.1, 5.2, 5.3)
    off-diagonal       user cross-body forces (eq. 2.8) + hydrodynamic cross-body terms
                       (eq. 3.5); rows: the owner body's DOFs, columns: the linked body's
and F stacks each body's summed active forces (eq. 2.6) plus its wave excitation (eq. 3.1,
eq. 5.4), one column per wave direction. The seed's determinant test (eq. 7.2) is not used
(it has the condition backwards); the solve is numpy.linalg.solve (LU with partial pivoting),
never an explicit inverse (eq. 7.1 is not formed).

Usage:
    python3 eom_reference.py CASE_DIR        print the motions of every frequency
    python3 eom_reference.py --selftest      the analytic and momentum-matrix checks
"""

from __future__ import annotations

import math
import os
import re
import sys
from dataclasses import dataclass, field

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from ofreq import foamdict  # noqa: E402

DOF_NAMES = ("surge", "sway", "heave", "roll", "pitch", "yaw")
ORDER_ALIASES = {"stiffness": 0, "damping": 1, "mass": 2}
_ORDER_RE = re.compile(r"order(\d+)\Z")

# A grid value within this fraction of the grid's span counts as the grid point
# (docs/hydro-data.md: "within 1e-9 * (last - first)"; one-point grid: 1e-9 * max(1, |p|)).
GRID_TOLERANCE = 1e-9


class CaseError(Exception):
    """The case is invalid (the reference refuses it, as oFreq must)."""


# --------------------------------------------------------------------------------------
# Case model
# --------------------------------------------------------------------------------------


@dataclass
class Body:
    name: str
    mass: float
    inertia: np.ndarray          # 3x3 about the centre of mass (Ixx Ixy Ixz / . Iyy Iyz / . . Izz)
    centre_of_mass: np.ndarray   # (3,)
    reference_point: np.ndarray  # (3,) the point whose motions are solved for
    dofs: list[str]              # in the order of the body's equations
    hydro_body: str | None
    forces: list[str]
    cross_body_forces: list[tuple[str, str]]  # (force name, linked body name)


@dataclass
class ActiveForce:
    name: str
    frequencies: np.ndarray | None           # None: constant in frequency
    values: dict[str, np.ndarray]            # DOF -> complex (scalar or per table frequency)


@dataclass
class ReactiveForce:
    name: str
    kind: str                                # "reactive" or "crossBody"
    # order -> ("full", matrix as nested lists) or ("sparse", {equation: {variable: coef}})
    orders: dict[int, tuple[str, object]]


@dataclass
class HydroData:
    name: str
    dofs: list[str]
    reference_point: np.ndarray
    frequencies: np.ndarray                  # (Nf,)
    directions: np.ndarray                   # (Nd,)
    stiffness: np.ndarray                    # (N, N)  order 0
    added_mass: np.ndarray                   # (Nf, N, N)  order 2
    damping: np.ndarray                      # (Nf, N, N)  order 1
    excitation: np.ndarray                   # (Nd, Nf, N) complex
    # other database -> {"addedMass": (Nf,N,M), "damping": (Nf,N,M), "stiffness": (N,M)|None}
    cross: dict[str, dict[str, np.ndarray | None]] = field(default_factory=dict)


@dataclass
class Case:
    path: str
    frequencies: np.ndarray
    directions: np.ndarray
    outputs: list[str]
    write_precision: int
    bodies: list[Body]
    forces: dict[str, object]
    hydro: dict[str, HydroData]
    warnings: list[str] = field(default_factory=list)

    def offsets(self) -> list[int]:
        """Start row of each body in the global system (bodies in constant/bodies order)."""
        out, k = [], 0
        for b in self.bodies:
            out.append(k)
            k += len(b.dofs)
        return out + [k]

    def body_index(self, name: str) -> int:
        for i, b in enumerate(self.bodies):
            if b.name == name:
                return i
        raise CaseError(f"unknown body '{name}'")


# --------------------------------------------------------------------------------------
# Reading (strict: the reference refuses what the issue calls an error)
# --------------------------------------------------------------------------------------


def _number(v, what: str, positive: bool = False, nonnegative: bool = False) -> float:
    if not isinstance(v, float) or not math.isfinite(v):
        raise CaseError(f"{what}: expected a finite number, found {v!r}")
    if positive and not v > 0:
        raise CaseError(f"{what}: must be > 0, found {v!r}")
    if nonnegative and v < 0:
        raise CaseError(f"{what}: must be >= 0, found {v!r}")
    return v


def _vector(v, n: int | None, what: str) -> np.ndarray:
    if not isinstance(v, list) or (n is not None and len(v) != n):
        raise CaseError(f"{what}: expected a list of {n if n else 'some'} numbers, found {v!r}")
    return np.array([_number(x, what) for x in v], dtype=float)


def _matrix(v, rows: int, cols: int, what: str) -> np.ndarray:
    if not isinstance(v, list) or len(v) != rows:
        raise CaseError(f"{what}: expected {rows} rows")
    return np.array([_vector(r, cols, f"{what} row {i}") for i, r in enumerate(v)]).reshape(
        rows, cols)


def _complex(v, what: str) -> complex:
    if not isinstance(v, list) or len(v) != 2:
        raise CaseError(f"{what}: expected a complex number (re im), found {v!r}")
    return complex(_number(v[0], what), _number(v[1], what))


def _names(v, what: str) -> list[str]:
    if isinstance(v, str):
        v = [v]
    if not isinstance(v, list) or not all(isinstance(x, str) for x in v):
        raise CaseError(f"{what}: expected a list of names, found {v!r}")
    if len(set(v)) != len(v):
        raise CaseError(f"{what}: duplicate names in {v!r}")
    return list(v)


def _strictly_increasing(a: np.ndarray, what: str) -> None:
    if len(a) < 1 or np.any(np.diff(a) <= 0):
        raise CaseError(f"{what}: must be non-empty and strictly increasing")


def read_control(d: dict) -> tuple[np.ndarray, np.ndarray, list[str], int]:
    fr = d.get("frequencies")
    if isinstance(fr, dict):
        start = _number(fr.get("start"), "frequencies/start", nonnegative=True)
        end = _number(fr.get("end"), "frequencies/end", nonnegative=True)
        number = _number(fr.get("number"), "frequencies/number", positive=True)
        if number != int(number):
            raise CaseError("frequencies/number: expected an integer")
        number = int(number)
        if number == 1:
            if start != end:
                raise CaseError("frequencies: number 1 needs start == end")
            freqs = np.array([start])
        else:
            # uniform and inclusive of both ends
            freqs = start + (end - start) * np.arange(number) / (number - 1)
            freqs[-1] = end
    elif isinstance(fr, list):
        freqs = np.array([_number(x, "frequencies", nonnegative=True) for x in fr])
    else:
        raise CaseError("system/controlDict: 'frequencies' missing or not a list/dictionary")
    if len(freqs) == 0:
        raise CaseError("frequencies: empty")
    if len(np.unique(freqs)) != len(freqs):
        raise CaseError("frequencies: duplicates")
    dirs = d.get("directions", [0.0])
    dirs = _vector(dirs if isinstance(dirs, list) else [dirs], None, "directions")
    outputs = _names(d.get("outputs", ["motion"]), "outputs")
    for o in outputs:
        if o not in ("motion", "velocity", "acceleration"):
            raise CaseError(f"outputs: unknown quantity '{o}'")
    wp = d.get("writePrecision", 10.0)
    return freqs, dirs, outputs, int(_number(wp, "writePrecision", positive=True))


def read_body(name: str, d: dict) -> Body:
    if not isinstance(d, dict):
        raise CaseError(f"constant/bodies: '{name}' is not a dictionary")
    w = f"constant/bodies/{name}"
    mass = _number(d.get("mass"), f"{w}/mass", positive=True)
    ixx, ixy, ixz, iyy, iyz, izz = _vector(d.get("inertia"), 6, f"{w}/inertia")
    inertia = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
    com = _vector(d.get("centreOfMass"), 3, f"{w}/centreOfMass")
    ref = _vector(d["referencePoint"], 3, f"{w}/referencePoint") if "referencePoint" in d \
        else com.copy()
    dofs = _names(d.get("dofs", list(DOF_NAMES)), f"{w}/dofs")
    for dof in dofs:
        if dof not in DOF_NAMES:
            raise CaseError(f"{w}/dofs: unknown DOF '{dof}'")
    if not dofs:
        raise CaseError(f"{w}/dofs: empty")
    hydro = d.get("hydroBody")
    if hydro is not None and not isinstance(hydro, str):
        raise CaseError(f"{w}/hydroBody: expected a name")
    forces = _names(d.get("forces", []) or [], f"{w}/forces")
    cross = d.get("crossBodyForces", {}) or {}
    if not isinstance(cross, dict):
        raise CaseError(f"{w}/crossBodyForces: expected a dictionary")
    cross_list = []
    for fname, linked in cross.items():
        if not isinstance(linked, str):
            raise CaseError(f"{w}/crossBodyForces/{fname}: expected a body name")
        cross_list.append((fname, linked))
    return Body(name, mass, inertia, com, ref, dofs, hydro, forces, cross_list)


def read_force(name: str, d: dict):
    w = f"constant/forces/{name}"
    if not isinstance(d, dict):
        raise CaseError(f"{w}: not a dictionary")
    kind = d.get("type")
    if kind == "active":
        table = None
        if "frequencies" in d:
            table = _vector(d["frequencies"], None, f"{w}/frequencies")
            if np.any(table < 0):
                raise CaseError(f"{w}/frequencies: must be >= 0")
            _strictly_increasing(table, f"{w}/frequencies")
        vals = d.get("values")
        if not isinstance(vals, dict):
            raise CaseError(f"{w}/values: expected a dictionary")
        values = {}
        for dof, v in vals.items():
            if dof not in DOF_NAMES:
                raise CaseError(f"{w}/values: unknown DOF '{dof}'")
            if table is None:
                values[dof] = np.array(_complex(v, f"{w}/values/{dof}"))
            else:
                if not isinstance(v, list) or len(v) != len(table):
                    raise CaseError(f"{w}/values/{dof}: expected {len(table)} complex values")
                values[dof] = np.array([_complex(x, f"{w}/values/{dof}") for x in v])
        return ActiveForce(name, table, values)
    if kind in ("reactive", "crossBody"):
        orders: dict[int, tuple[str, object]] = {}
        for key, v in d.items():
            if key == "type":
                continue
            m = _ORDER_RE.match(key)
            if m:
                order = int(m.group(1))
            elif key in ORDER_ALIASES:
                order = ORDER_ALIASES[key]
            else:
                raise CaseError(f"{w}: unknown keyword '{key}'")
            if order in orders:
                raise CaseError(f"{w}: derivative order {order} given twice")
            if isinstance(v, dict):
                orders[order] = ("sparse", v)
            elif isinstance(v, list):
                orders[order] = ("full", v)
            else:
                raise CaseError(f"{w}/{key}: expected a matrix or a dictionary")
        return ReactiveForce(name, kind, orders)
    raise CaseError(f"{w}/type: expected active, reactive or crossBody, found {kind!r}")


def read_hydro(name: str, path: str) -> HydroData:
    w = f"constant/hydroData/{name}"
    if not os.path.isfile(path):
        raise CaseError(f"{w}: missing")
    d = foamdict.parse_file(path)
    dofs = _names(d.get("dofs"), f"{w}/dofs")
    for dof in dofs:
        if dof not in DOF_NAMES:
            raise CaseError(f"{w}/dofs: unknown DOF '{dof}'")
    n = len(dofs)
    ref = _vector(d.get("referencePoint"), 3, f"{w}/referencePoint")
    freqs = _vector(d.get("frequencies"), None, f"{w}/frequencies")
    dirs = _vector(d.get("directions"), None, f"{w}/directions")
    _strictly_increasing(freqs, f"{w}/frequencies")
    if freqs[0] < 0:
        raise CaseError(f"{w}/frequencies: must be >= 0")
    _strictly_increasing(dirs, f"{w}/directions")
    nf, nd = len(freqs), len(dirs)

    def per_freq(v, cols, what):
        if not isinstance(v, list) or len(v) != nf:
            raise CaseError(f"{what}: expected {nf} matrices")
        return np.array([_matrix(m, n, cols, what) for m in v]).reshape(nf, n, cols)

    stiff = _matrix(d.get("hydrostaticStiffness"), n, n, f"{w}/hydrostaticStiffness")
    added = per_freq(d.get("addedMass"), n, f"{w}/addedMass")
    damp = per_freq(d.get("damping"), n, f"{w}/damping")
    exc_raw = d.get("excitation")
    if not isinstance(exc_raw, list) or len(exc_raw) != nd:
        raise CaseError(f"{w}/excitation: expected {nd} directions")
    exc = np.zeros((nd, nf, n), dtype=complex)
    for i, per_dir in enumerate(exc_raw):
        if not isinstance(per_dir, list) or len(per_dir) != nf:
            raise CaseError(f"{w}/excitation: expected {nf} frequencies per direction")
        for j, row in enumerate(per_dir):
            if not isinstance(row, list) or len(row) != n:
                raise CaseError(f"{w}/excitation: expected {n} complex values per frequency")
            exc[i, j] = [_complex(x, f"{w}/excitation") for x in row]
    hd = HydroData(name, dofs, ref, freqs, dirs, stiff, added, damp, exc)
    # Cross-body shapes need the other database's DOF count: checked in read_case.
    for other, cd in (d.get("crossBody") or {}).items():
        if not isinstance(cd, dict):
            raise CaseError(f"{w}/crossBody/{other}: expected a dictionary")
        hd.cross[other] = {k: cd.get(k) for k in ("addedMass", "damping", "stiffness")}
        for k in cd:
            # The zero- and infinite-frequency added mass serve the natural frequencies only, never a wave
            # frequency's response (docs/hydro-data.md).
            if k not in ("addedMass", "damping", "stiffness", "addedMassZero", "addedMassInfinite"):
                raise CaseError(f"{w}/crossBody/{other}: unknown keyword '{k}'")
    return hd


def read_case(case_dir: str) -> Case:
    """Read and check a case directory (system/controlDict, constant/bodies, constant/forces,
    constant/hydroData/*)."""
    control = foamdict.parse_file(os.path.join(case_dir, "system", "controlDict"))
    freqs, dirs, outputs, wp = read_control(control)
    bodies_d = foamdict.parse_file(os.path.join(case_dir, "constant", "bodies"))
    bodies = [read_body(k, v) for k, v in bodies_d.items() if k != "FoamFile"]
    if not bodies:
        raise CaseError("constant/bodies: no bodies")
    forces_path = os.path.join(case_dir, "constant", "forces")
    forces_d = foamdict.parse_file(forces_path) if os.path.isfile(forces_path) else {}
    forces = {k: read_force(k, v) for k, v in forces_d.items() if k != "FoamFile"}
    case = Case(case_dir, freqs, dirs, outputs, wp, bodies, forces, {})

    names = [b.name for b in bodies]
    for b in bodies:
        for f in b.forces:
            if f not in forces:
                raise CaseError(f"constant/bodies/{b.name}/forces: unknown force '{f}'")
            if not isinstance(forces[f], ActiveForce) and forces[f].kind != "reactive":
                raise CaseError(f"constant/bodies/{b.name}/forces: '{f}' is a crossBody force")
        for f, linked in b.cross_body_forces:
            if f not in forces:
                raise CaseError(f"constant/bodies/{b.name}/crossBodyForces: unknown force '{f}'")
            if not isinstance(forces[f], ReactiveForce) or forces[f].kind != "crossBody":
                raise CaseError(f"constant/bodies/{b.name}/crossBodyForces: '{f}' is not "
                                "a crossBody force")
            if linked not in names:
                raise CaseError(f"constant/bodies/{b.name}/crossBodyForces/{f}: "
                                f"unknown body '{linked}'")
        if b.hydro_body is not None and b.hydro_body not in case.hydro:
            case.hydro[b.hydro_body] = read_hydro(
                b.hydro_body, os.path.join(case_dir, "constant", "hydroData", b.hydro_body))

    # Database consistency (docs/hydro-data.md, "Checks when the case is read").
    for b in bodies:
        if b.hydro_body is None:
            continue
        hd = case.hydro[b.hydro_body]
        for dof in b.dofs:
            if dof not in hd.dofs:
                raise CaseError(f"body {b.name}: DOF {dof} not in database {hd.name}")
        tol = 1e-9 * max(1.0, float(np.linalg.norm(b.reference_point)))
        if np.linalg.norm(hd.reference_point - b.reference_point) > tol:
            raise CaseError(f"body {b.name}: database {hd.name} reference point "
                            f"{hd.reference_point} differs from {b.reference_point}")
    users: dict[str, list[str]] = {}
    for b in bodies:
        if b.hydro_body is not None:
            users.setdefault(b.hydro_body, []).append(b.name)
    for hd in list(case.hydro.values()):
        for other in list(hd.cross):
            if other not in users:
                case.warnings.append(f"database {hd.name}: crossBody '{other}' is used by no "
                                     "body; left out")
                del hd.cross[other]
                continue
            if len(users[other]) != 1:
                raise CaseError(f"database {hd.name}: crossBody '{other}' is used by "
                                f"{len(users[other])} bodies")
            m, n, nf = len(case.hydro[other].dofs), len(hd.dofs), len(hd.frequencies)
            cd = hd.cross[other]
            w = f"constant/hydroData/{hd.name}/crossBody/{other}"
            for k in ("addedMass", "damping"):
                v = cd[k]
                if not isinstance(v, list) or len(v) != nf:
                    raise CaseError(f"{w}/{k}: expected {nf} matrices")
                cd[k] = np.array([_matrix(x, n, m, f"{w}/{k}") for x in v]).reshape(nf, n, m)
            if cd["stiffness"] is not None:
                cd["stiffness"] = _matrix(cd["stiffness"], n, m, f"{w}/stiffness")
    return case


# --------------------------------------------------------------------------------------
# Interpolation (docs/hydro-data.md "Interpolation"; issue 2 for tabulated user forces)
# --------------------------------------------------------------------------------------


def grid_weights(grid: np.ndarray, x: float, what: str) -> tuple[int, int, float]:
    """Indices (i, j) and weight t so that value(x) = (1 - t) * v[i] + t * v[j].

    Linear between the two neighbouring grid points. A value within GRID_TOLERANCE of the
    span outside the end counts as the end point; further out is an error (no extrapolation).
    """
    n = len(grid)
    if n == 1:
        if abs(x - grid[0]) <= GRID_TOLERANCE * max(1.0, abs(grid[0])):
            return 0, 0, 0.0
        raise CaseError(f"{what}: {x!r} outside the range [{grid[0]!r}, {grid[0]!r}]")
    tol = GRID_TOLERANCE * (grid[-1] - grid[0])
    if x < grid[0] - tol or x > grid[-1] + tol:
        raise CaseError(f"{what}: {x!r} outside the range [{grid[0]!r}, {grid[-1]!r}]")
    x = min(max(x, grid[0]), grid[-1])
    i = int(np.searchsorted(grid, x, side="right")) - 1
    i = min(max(i, 0), n - 2)
    t = (x - grid[i]) / (grid[i + 1] - grid[i])
    return i, i + 1, t


def interp(values: np.ndarray, grid: np.ndarray, x: float, what: str) -> np.ndarray:
    """Linear interpolation along axis 0 (real and imaginary parts separately: the weights
    are real, so a complex array interpolates both parts independently)."""
    i, j, t = grid_weights(grid, x, what)
    return (1.0 - t) * values[i] + t * values[j]


# --------------------------------------------------------------------------------------
# Section 2: user forces of one body
# --------------------------------------------------------------------------------------


def _reactive_block(spec: tuple[str, object], rows: list[str], cols: list[str],
                    what: str) -> np.ndarray:
    """One order of a user reactive/cross-body force as a rows x cols matrix (eq. 2.3-2.5).
    Full form: the matrix in the DOF orders given. Sparse form: equation { variable coef; }.
    Any coefficient not given is zero."""
    form, data = spec
    if form == "full":
        return _matrix(data, len(rows), len(cols), what)
    out = np.zeros((len(rows), len(cols)))
    for eq, row in data.items():
        if eq not in rows:
            raise CaseError(f"{what}: equation '{eq}' is not a DOF of the body")
        if not isinstance(row, dict):
            raise CaseError(f"{what}/{eq}: expected a dictionary of coefficients")
        for var, coef in row.items():
            if var not in cols:
                raise CaseError(f"{what}/{eq}: variable '{var}' is not a DOF of the body")
            out[rows.index(eq), cols.index(var)] += _number(coef, f"{what}/{eq}/{var}")
    return out


def user_active_force(case: Case, body: Body, omega: float) -> np.ndarray:
    """Eq. 2.1/2.2 per force and eq. 2.6 (sum over the body's active forces): a complex
    vector in the body's DOF order, the same for every wave direction."""
    total = np.zeros(len(body.dofs), dtype=complex)
    for fname in body.forces:
        f = case.forces[fname]
        if not isinstance(f, ActiveForce):
            continue
        for dof, v in f.values.items():
            if dof not in body.dofs:
                raise CaseError(f"force {fname}: DOF '{dof}' is not a DOF of body {body.name}")
            if f.frequencies is None:
                value = complex(v)
            else:
                value = complex(interp(v, f.frequencies, omega, f"force {fname} frequency"))
            total[body.dofs.index(dof)] += value
    return total


def user_reactive_matrices(case: Case, body: Body) -> dict[int, np.ndarray]:
    """Eq. 2.3/2.4 per force and eq. 2.7: the body's summed user reactive matrix per order."""
    out: dict[int, np.ndarray] = {}
    n = len(body.dofs)
    for fname in body.forces:
        f = case.forces[fname]
        if not isinstance(f, ReactiveForce):
            continue
        for order, spec in f.orders.items():
            block = _reactive_block(spec, body.dofs, body.dofs, f"force {fname} order {order}")
            out[order] = out.get(order, np.zeros((n, n))) + block
    return out


def user_cross_matrices(case: Case, body: Body) -> dict[int, dict[int, np.ndarray]]:
    """Eq. 2.5 per force and eq. 2.8: linked body index -> order -> summed block
    (rows: this body's DOFs, columns: the linked body's DOFs)."""
    out: dict[int, dict[int, np.ndarray]] = {}
    for fname, linked in body.cross_body_forces:
        f = case.forces[fname]
        j = case.body_index(linked)
        other = case.bodies[j]
        per_order = out.setdefault(j, {})
        for order, spec in f.orders.items():
            block = _reactive_block(spec, body.dofs, other.dofs,
                                    f"force {fname} order {order}")
            per_order[order] = per_order.get(order, np.zeros_like(block)) + block
    return out


# --------------------------------------------------------------------------------------
# Section 3: hydrodynamic matrices of one body
# --------------------------------------------------------------------------------------


def _rows(hd: HydroData, body: Body) -> list[int]:
    """Database indices of the body's DOFs, in the body's order (the database may cover more
    DOFs, in another order)."""
    return [hd.dofs.index(d) for d in body.dofs]


def hydro_active(case: Case, body: Body, omega: float, directions: np.ndarray) -> np.ndarray:
    """Eq. 3.1: wave excitation, (n_directions, n_dofs) complex. Linear in frequency (re and
    im separately) at every database direction, then linear between the two database
    directions around each wave direction."""
    n = len(body.dofs)
    if body.hydro_body is None:
        return np.zeros((len(directions), n), dtype=complex)
    hd = case.hydro[body.hydro_body]
    rows = _rows(hd, body)
    # (Nd_db, N): every database direction at this frequency
    at_freq = np.array([interp(hd.excitation[k], hd.frequencies, omega,
                               f"body {body.name} frequency") for k in range(len(hd.directions))])
    out = np.zeros((len(directions), n), dtype=complex)
    for i, beta in enumerate(directions):
        out[i] = interp(at_freq, hd.directions, float(beta),
                        f"body {body.name} direction")[rows]
    return out


def hydro_reactive(case: Case, body: Body, omega: float) -> dict[int, np.ndarray]:
    """Eq. 3.2 (hydrostatic stiffness, order 0), 3.3 (radiation damping, order 1) and 3.4
    (added mass, order 2), rows and columns of the body's DOFs."""
    if body.hydro_body is None:
        return {}
    hd = case.hydro[body.hydro_body]
    ix = np.ix_(_rows(hd, body), _rows(hd, body))
    what = f"body {body.name} frequency"
    return {0: hd.stiffness[ix],
            1: interp(hd.damping, hd.frequencies, omega, what)[ix],
            2: interp(hd.added_mass, hd.frequencies, omega, what)[ix]}


def hydro_cross(case: Case, body: Body, omega: float) -> dict[int, dict[int, np.ndarray]]:
    """Eq. 3.5: linked body index -> order -> block (rows: this body's DOFs taken from its
    database, columns: the linked body's DOFs taken from the linked database's order)."""
    out: dict[int, dict[int, np.ndarray]] = {}
    if body.hydro_body is None:
        return out
    hd = case.hydro[body.hydro_body]
    for other_db, cd in hd.cross.items():
        j = next(k for k, b in enumerate(case.bodies) if b.hydro_body == other_db)
        other = case.bodies[j]
        ix = np.ix_(_rows(hd, body), _rows(case.hydro[other_db], other))
        what = f"body {body.name} frequency"
        blocks = {1: interp(cd["damping"], hd.frequencies, omega, what)[ix],
                  2: interp(cd["addedMass"], hd.frequencies, omega, what)[ix]}
        if cd["stiffness"] is not None:
            blocks[0] = cd["stiffness"][ix]
        per_order = out.setdefault(j, {})
        for v, blk in blocks.items():
            per_order[v] = per_order.get(v, 0.0) + blk
    return out


# --------------------------------------------------------------------------------------
# Section 4: body momentum matrix
# --------------------------------------------------------------------------------------


def skew(r: np.ndarray) -> np.ndarray:
    """S(r) with S(r) a = r x a."""
    return np.array([[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]])


def rigid_body_mass_matrix(mass: float, inertia_g: np.ndarray, centre_of_mass: np.ndarray,
                           reference_point: np.ndarray) -> np.ndarray:
    """6x6 rigid-body mass matrix about the reference point (issue 2's generalisation of
    eq. 4.1): [[m I, -m S(r)], [m S(r), I_G - m S(r) S(r)]], r = centreOfMass - referencePoint.
    With r = 0 it is eq. 4.1 exactly."""
    r = np.asarray(centre_of_mass, float) - np.asarray(reference_point, float)
    s = skew(r)
    m6 = np.zeros((6, 6))
    m6[:3, :3] = mass * np.eye(3)
    m6[:3, 3:] = -mass * s
    m6[3:, :3] = mass * s
    m6[3:, 3:] = inertia_g - mass * s @ s
    return m6


def momentum_matrix(body: Body) -> np.ndarray:
    """Eq. 4.1 for the body: the rows and columns of its DOFs, in its order."""
    ix = [DOF_NAMES.index(d) for d in body.dofs]
    m6 = rigid_body_mass_matrix(body.mass, body.inertia, body.centre_of_mass,
                                body.reference_point)
    return m6[np.ix_(ix, ix)]


# --------------------------------------------------------------------------------------
# Sections 5-7: global assembly, sum over orders, solution
# --------------------------------------------------------------------------------------


def global_reactive(case: Case, omega: float) -> dict[int, np.ndarray]:
    """Eq. 5.1 (user + hydro reactive and cross-body blocks per order) with eq. 5.2/5.3 (the
    momentum matrices added to order 2)."""
    off = case.offsets()
    n = off[-1]
    k: dict[int, np.ndarray] = {}

    def add(order: int, i: int, j: int, block: np.ndarray) -> None:
        if order not in k:
            k[order] = np.zeros((n, n))
        k[order][off[i]:off[i + 1], off[j]:off[j + 1]] += block

    for i, body in enumerate(case.bodies):
        for v, blk in user_reactive_matrices(case, body).items():
            add(v, i, i, blk)
        for v, blk in hydro_reactive(case, body, omega).items():
            add(v, i, i, blk)
        for j, per_order in user_cross_matrices(case, body).items():
            for v, blk in per_order.items():
                add(v, i, j, blk)
        for j, per_order in hydro_cross(case, body, omega).items():
            for v, blk in per_order.items():
                add(v, i, j, blk)
        add(2, i, i, momentum_matrix(body))  # eq. 5.2, 5.3
    return k


def global_active(case: Case, omega: float) -> np.ndarray:
    """Eq. 5.4: (n_total, n_directions) complex right-hand sides, user active forces (eq. 2.6,
    the same for every direction) plus wave excitation (eq. 3.1)."""
    off = case.offsets()
    f = np.zeros((off[-1], len(case.directions)), dtype=complex)
    for i, body in enumerate(case.bodies):
        user = user_active_force(case, body, omega)
        hydro = hydro_active(case, body, omega, case.directions)  # (Nd, n)
        f[off[i]:off[i + 1], :] = user[:, None] + hydro.T
    return f


def total_reactive(k: dict[int, np.ndarray], omega: float) -> np.ndarray:
    """Eq. 6.1: sum_v (i omega)^v K_v (0^0 = 1, so omega = 0 leaves K_0)."""
    n = next(iter(k.values())).shape[0]
    a = np.zeros((n, n), dtype=complex)
    for v, kv in k.items():
        a += (1j * omega) ** v * kv if v > 0 else kv
    return a


def system(case: Case, omega: float) -> tuple[np.ndarray, np.ndarray]:
    """The assembled (A, F) of one frequency: A X = F."""
    return total_reactive(global_reactive(case, omega), omega), global_active(case, omega)


def solve_frequency(case: Case, omega: float) -> np.ndarray:
    """Eq. 7.3 without the inverse: LU with partial pivoting, every direction at once."""
    a, f = system(case, omega)
    return np.linalg.solve(a, f)


def split_bodies(case: Case, x: np.ndarray) -> dict[str, np.ndarray]:
    """Global solution (n_total, Nd) -> body name -> (Nd, n_dofs), the output's row layout."""
    off = case.offsets()
    return {b.name: x[off[i]:off[i + 1], :].T.copy() for i, b in enumerate(case.bodies)}


def solve_case(case_or_dir) -> list[dict]:
    """Every frequency of a case: a list (in controlDict order) of
    {"frequency": omega, "directions": array, "motion": {body: (Nd, n) complex},
     "velocity": ..., "acceleration": ...}."""
    case = case_or_dir if isinstance(case_or_dir, Case) else read_case(case_or_dir)
    out = []
    for omega in case.frequencies:
        motion = split_bodies(case, solve_frequency(case, float(omega)))
        out.append({
            "frequency": float(omega),
            "directions": case.directions.copy(),
            "motion": motion,
            "velocity": {k: 1j * omega * v for k, v in motion.items()},
            "acceleration": {k: -omega ** 2 * v for k, v in motion.items()},
        })
    return out


# --------------------------------------------------------------------------------------
# Self-checks
# --------------------------------------------------------------------------------------


def _point_mass_kinetic_matrix(points: np.ndarray, masses: np.ndarray,
                               ref: np.ndarray) -> np.ndarray:
    """Mass matrix from first principles, independent of rigid_body_mass_matrix: the kinetic
    energy T(q) = 1/2 sum_k m_k |v + w x (p_k - ref)|^2 of point masses for a velocity
    q = (v, w) about ref, and M_ij = T(e_i + e_j) - T(e_i) - T(e_j) (polarisation)."""
    def energy(q):
        v, w = q[:3], q[3:]
        return 0.5 * sum(m * np.dot(v + np.cross(w, p - ref), v + np.cross(w, p - ref))
                         for p, m in zip(points, masses))
    e = np.eye(6)
    return np.array([[energy(e[i] + e[j]) - energy(e[i]) - energy(e[j]) if i != j
                      else 2.0 * energy(e[i]) for j in range(6)] for i in range(6)])


def selftest(verbose: bool = True) -> None:
    import tempfile

    # 1. The singleBody tutorial's analytic answer, through a real case directory.
    with tempfile.TemporaryDirectory() as tmp:
        for stiffness_from_hydro in (False, True):
            case_dir = os.path.join(tmp, f"single{int(stiffness_from_hydro)}")
            foamdict.write_file(os.path.join(case_dir, "system", "controlDict"),
                                {"application": "oFreq", "frequencies": [1.0]},
                                location="system")
            body = {"mass": 5.0, "inertia": [2.0, 0.0, 0.0, 3.0, 0.0, 4.0],
                    "centreOfMass": [0.0, 0.0, 0.0], "forces": ["wave"]}
            forces = {"wave": {"type": "active", "values": {
                d: complex(v) for d, v in zip(DOF_NAMES, (2j, 1, 1j, 1j, 1, 5j))}}}
            k = np.diag([2.0, 3, 4, 5, 6, 7])
            if stiffness_from_hydro:
                body["hydroBody"] = "b"
                foamdict.write_file(
                    os.path.join(case_dir, "constant", "hydroData", "b"),
                    {"dofs": list(DOF_NAMES), "referencePoint": [0.0, 0.0, 0.0],
                     "frequencies": [0.5, 2.0], "directions": [0.0],
                     "hydrostaticStiffness": k, "addedMass": np.zeros((2, 6, 6)),
                     "damping": np.zeros((2, 6, 6)),
                     "excitation": [[[0j] * 6] * 2]},
                    foam_class="hydroData", location="constant/hydroData")
            else:
                forces["spring"] = {"type": "reactive", "stiffness": k}
                body["forces"] = ["wave", "spring"]
            foamdict.write_file(os.path.join(case_dir, "constant", "bodies"), {"body": body},
                                location="constant")
            foamdict.write_file(os.path.join(case_dir, "constant", "forces"), forces,
                                location="constant")
            x = solve_case(case_dir)[0]["motion"]["body"][0]
            expect = np.array([-2j / 3, -0.5, -1j, 1j / 3, 1 / 3, 5j / 3])
            err = np.max(np.abs(x - expect))
            assert err < 1e-14, (x, expect)
            if verbose:
                print(f"analytic singleBody ({'hydrostatic' if stiffness_from_hydro else 'user'}"
                      f" stiffness): max error {err:.1e}  OK")

    # 2. Momentum matrix about an offset reference point, by hand: one point mass m at
    #    r = (0, 0, -1) below the reference point. Pitch rate w_y moves it with
    #    w x r = (w_y * (-1) - 0, 0, 0) = (-w_y, 0, 0): surge-pitch coupling -m,
    #    pitch inertia m r^2 = m; roll rate w_x gives w x r = (0, w_x, 0): sway-roll +m.
    m = 3.0
    mm = rigid_body_mass_matrix(m, np.zeros((3, 3)), np.array([0.0, 0.0, -1.0]), np.zeros(3))
    by_hand = np.zeros((6, 6))
    by_hand[[0, 1, 2], [0, 1, 2]] = m
    by_hand[0, 4] = by_hand[4, 0] = -m
    by_hand[1, 3] = by_hand[3, 1] = m
    by_hand[3, 3] = by_hand[4, 4] = m
    assert np.allclose(mm, by_hand, rtol=0, atol=1e-15), mm
    if verbose:
        print("momentum matrix, point mass below the reference point, by hand: OK")

    # 3. The same for a random cloud of point masses: centre of mass, inertia about it
    #    (tensor components Ixx = sum m (y^2 + z^2), Ixy = -sum m x y, ...) fed to
    #    rigid_body_mass_matrix, against the kinetic-energy matrix about an offset point.
    rng = np.random.default_rng(7)
    pts = rng.normal(size=(7, 3)) * [1.0, 2.0, 0.5] + [3.0, -1.0, 2.0]
    ms = rng.uniform(0.5, 2.0, size=7)
    mass = ms.sum()
    com = (ms[:, None] * pts).sum(axis=0) / mass
    rho = pts - com
    ig = sum(mk * (np.dot(p, p) * np.eye(3) - np.outer(p, p)) for mk, p in zip(ms, rho))
    ref = np.array([-0.7, 1.3, 0.4])
    direct = _point_mass_kinetic_matrix(pts, ms, ref)
    formula = rigid_body_mass_matrix(mass, ig, com, ref)
    err = np.max(np.abs(direct - formula)) / np.max(np.abs(direct))
    assert err < 1e-13, err
    # and a DOF subset in a shuffled order keeps exactly those rows/columns
    b = Body("b", mass, ig, com, ref, ["yaw", "heave", "roll"], None, [], [])
    sub = momentum_matrix(b)
    assert np.array_equal(sub, formula[np.ix_([5, 2, 3], [5, 2, 3])])
    if verbose:
        print(f"momentum matrix, point-mass cloud, kinetic energy vs formula: "
              f"rel. error {err:.1e}  OK")

    # 4. Interpolation: linear, the snapping rule at the ends, errors outside.
    g = np.array([0.0, 45.0, 89.99999999999999])
    assert grid_weights(g, 90.0, "t") == (1, 2, 1.0)
    i, j, t = grid_weights(g, 60.0, "t")
    assert (i, j) == (1, 2) and abs(t - 15 / 44.99999999999999) < 1e-15
    for bad in (-1.0, 90.001):
        try:
            grid_weights(g, bad, "t")
            raise AssertionError("no error outside the grid")
        except CaseError:
            pass
    if verbose:
        print("interpolation and range rules: OK")


def main(argv: list[str]) -> int:
    if len(argv) == 2 and argv[1] == "--selftest":
        selftest()
        return 0
    if len(argv) != 2 or argv[1].startswith("-"):
        print(__doc__.split("Usage:")[1], file=sys.stderr)
        return 2
    try:
        case = read_case(argv[1])
        results = solve_case(case)
    except (CaseError, foamdict.FoamDictError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    for w in case.warnings:
        print(f"warning: {w}", file=sys.stderr)
    for r in results:
        print(f"frequency {r['frequency']!r}")
        for body, x in r["motion"].items():
            dofs = case.bodies[case.body_index(body)].dofs
            for d, row in zip(r["directions"], x):
                print(f"  {body} direction {d:g}: " + "  ".join(
                    f"{dof} {v.real:.10g}{v.imag:+.10g}i" for dof, v in zip(dofs, row)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
