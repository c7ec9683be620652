#!/usr/bin/env python3
"""A stand-in for the oFreq binary, for testing the test harness itself (NOT a product).

    fake_ofreq.py -case DIR

Solves the case with eom_reference.py and writes the per-frequency output folders in the
format of issue 2 (`<omega>/motion`, `velocity`, `acceleration`, and
`postProcessing/<quantity>/<body>.dat`), so that random_cases.py's
output reader and comparison can be exercised before the C++ oFreq exists:

    python3 random_cases.py --ofreq tests/python/fake_ofreq.py        # must all pass

With FAKE_OFREQ_MUTATION=<name> it deliberately gets one part of the mathematics wrong, to
show that the random cases detect such a mistake (mutation testing):
    noOffset        mass matrix about the centre of mass, ignoring referencePoint
    offsetSign      the momentum matrix's coupling blocks with the wrong sign
    order3Sign      (i omega)^3 taken as +omega^3 i (sign error for odd orders above 1)
    crossTranspose  user cross-body block added into rows = linked body (transposed)
    dirNearest      nearest database direction instead of interpolation
    freqNearest     nearest database frequency for the hydro reactive terms
    dbOrder         database rows taken in the database's order, not by DOF name
    tableClamp      tabulated active force evaluated at the first table frequency
    inertiaProduct  products of inertia with the opposite sign
    conjugate       the output conjugated (e^{-i omega t} convention)
"""

from __future__ import annotations

import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import eom_reference as ref  # noqa: E402
from ofreq import foamdict  # noqa: E402


def apply_mutation(name: str) -> None:
    """Monkey-patch one reference function with a plausible implementation mistake."""
    if name == "noOffset":
        orig = ref.rigid_body_mass_matrix
        ref.rigid_body_mass_matrix = lambda m, i, c, r: orig(m, i, c, c)
    elif name == "offsetSign":
        orig = ref.rigid_body_mass_matrix

        def wrong(m, i, c, r):
            mm = orig(m, i, c, r)
            mm[:3, 3:] *= -1
            mm[3:, :3] *= -1
            return mm
        ref.rigid_body_mass_matrix = wrong
    elif name == "order3Sign":
        def total(k, omega):
            n = next(iter(k.values())).shape[0]
            a = np.zeros((n, n), dtype=complex)
            for v, kv in k.items():
                c = (1j * omega) ** v if v != 3 else 1j * omega ** 3
                a += c * kv
            return a
        ref.total_reactive = total
    elif name == "crossTranspose":
        orig = ref.user_cross_matrices

        def wrong(case, body):
            out = orig(case, body)
            # pretend the block belongs to the linked body's rows when shapes allow it
            return {j: {v: (b.T if b.shape[0] == b.shape[1] else b) for v, b in per.items()}
                    for j, per in out.items()}
        ref.user_cross_matrices = wrong
    elif name == "dirNearest":
        orig = ref.hydro_active

        def wrong(case, body, omega, directions):
            if body.hydro_body is None:
                return orig(case, body, omega, directions)
            hd = case.hydro[body.hydro_body]
            snapped = np.array([hd.directions[np.argmin(np.abs(hd.directions - d))]
                                for d in directions])
            return orig(case, body, omega, snapped)
        ref.hydro_active = wrong
    elif name == "freqNearest":
        orig = ref.hydro_reactive

        def wrong(case, body, omega):
            if body.hydro_body is None:
                return {}
            g = case.hydro[body.hydro_body].frequencies
            return orig(case, body, float(g[np.argmin(np.abs(g - omega))]))
        ref.hydro_reactive = wrong
    elif name == "dbOrder":
        ref._rows = lambda hd, body: [i for i, d in enumerate(hd.dofs) if d in body.dofs]
    elif name == "tableClamp":
        orig = ref.user_active_force

        def wrong(case, body, omega):
            saved = {}
            for f in case.forces.values():
                if isinstance(f, ref.ActiveForce) and f.frequencies is not None:
                    saved[f.name] = f.values
                    f.values = {d: np.full_like(v, v[0]) for d, v in f.values.items()}
            try:
                return orig(case, body, omega)
            finally:
                for f in case.forces.values():
                    if f.name in saved:
                        f.values = saved[f.name]
        ref.user_active_force = wrong
    elif name == "inertiaProduct":
        orig = ref.rigid_body_mass_matrix

        def wrong(m, i, c, r):
            i = i.copy()
            off = ~np.eye(3, dtype=bool)
            i[off] *= -1
            return orig(m, i, c, r)
        ref.rigid_body_mass_matrix = wrong
    elif name not in ("", "conjugate"):
        raise SystemExit(f"fake_ofreq: unknown mutation {name}")


def folder_names(freqs: np.ndarray) -> list[str]:
    """Shortest %g form (at least 6 digits, as OpenFOAM) that is unique across the run."""
    for digits in range(6, 18):
        names = [f"{w:.{digits}g}" for w in freqs]
        if len(set(names)) == len(names):
            return names
    raise SystemExit("fake_ofreq: frequencies collide")


def main(argv: list[str]) -> int:
    if len(argv) != 3 or argv[1] != "-case":
        print("usage: fake_ofreq.py -case DIR", file=sys.stderr)
        return 2
    case_dir = argv[2]
    mutation = os.environ.get("FAKE_OFREQ_MUTATION", "")
    apply_mutation(mutation)
    try:
        case = ref.read_case(case_dir)
        results = ref.solve_case(case)
    except (ref.CaseError, foamdict.FoamDictError) as e:
        print(f"fake_ofreq: error: {e}", file=sys.stderr)
        return 1
    p = case.write_precision
    for name, r in zip(folder_names(case.frequencies), results):
        for q in case.outputs:
            entries: dict = {"frequency": float(f"{r['frequency']:.{p}g}"),
                             "directions": [float(f"{d:.{p}g}") for d in r["directions"]]}
            for body in case.bodies:
                x = r[q][body.name]
                if mutation == "conjugate":
                    x = np.conj(x)
                entries[body.name] = {
                    "dofs": body.dofs,
                    "value": [[complex(float(f"{z.real:.{p}g}"), float(f"{z.imag:.{p}g}"))
                               for z in row] for row in x]}
            foamdict.write_file(os.path.join(case_dir, name, q), entries,
                                foam_class="bodyResponse", location=name, object_name=q)
    # postProcessing/<quantity>/<body>.dat, one line per frequency, direction and DOF
    for q in case.outputs:
        os.makedirs(os.path.join(case_dir, "postProcessing", q), exist_ok=True)
        for body in case.bodies:
            lines = ["# omega direction dof amplitude phase(deg) real imag"]
            for r in results:
                x = r[q][body.name]
                if mutation == "conjugate":
                    x = np.conj(x)
                for beta, row in zip(r["directions"], x):
                    for dof, z in zip(body.dofs, row):
                        lines.append(f"{r['frequency']:.{p}g} {beta:.{p}g} {dof} {abs(z):.{p}g} "
                                     f"{np.degrees(np.angle(z)):.{p}g} {z.real:.{p}g} "
                                     f"{z.imag:.{p}g}")
            with open(os.path.join(case_dir, "postProcessing", q, f"{body.name}.dat"),
                      "w") as f:
                f.write("\n".join(lines) + "\n")
    print(f"fake_ofreq: {len(results)} frequencies written")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
