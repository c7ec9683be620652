#!/usr/bin/env python3
"""Generates the Capytaine datasets of the `symmetry xz` test: one hull, symmetric about the plane y = 0 but not
about x = 0, solved for 12 headings around the full circle (full.nc) and the same dataset restricted to
0..180 degrees (half.nc). ctest does not run this: the two files are kept in git (README.md).

Needs Capytaine 2.3.1 and netCDF4 (python3 -m venv /tmp/capyvenv && /tmp/capyvenv/bin/pip install
capytaine==2.3.1 netCDF4), about 15 s on one core:

    /tmp/capyvenv/bin/python generate_dataset.py      # writes full.nc and half.nc next to this script

The hull: a box 3 m x 2 m, draft 0.5 m, centred at x = 0, rigidly joined to a vertical cylinder (radius 0.6 m,
draft 1 m) standing 1.5 m beyond its +x end, so that fore and aft differ (a mirror beta -> 180 - beta, that of a
hull symmetric about x = 0, would give other numbers). The mesh is built as its half y >= 0 and reflected
(ReflectionSymmetricMesh about xOz), so it is exactly symmetric and Capytaine solves it in two halves.
"""
import os
import sys

import numpy as np
import xarray as xr

import capytaine as cpt
from capytaine.io.xarray import separate_complex_values

HERE = os.path.dirname(os.path.abspath(__file__))
RHO, G = 1025.0, 9.81
ROTATION_CENTRE = (0.5, 0.0, -0.1)   # on y = 0, as symmetry xz requires
CENTRE_OF_MASS = (0.6, 0.0, -0.15)
OMEGAS = np.array([0.6, 0.9, 1.2, 1.6, 2.1, 2.8])  # rad/s
HEADINGS_DEG = np.arange(0, 360, 30)             # 0, 30, ..., 330


def half_hull():
    """The y >= 0 half of the wetted surface: no panel crosses y = 0 or z = 0 (even resolutions there)."""
    box = cpt.mesh_parallelepiped(size=(3.0, 2.0, 1.0), center=(0, 0, 0), resolution=(9, 6, 4), name="box")
    cyl = cpt.mesh_vertical_cylinder(length=2.0, radius=0.6, center=(3.6, 0, 0), resolution=(3, 16, 8), name="cyl")
    mesh = (box + cyl).merged()
    mesh = mesh.immersed_part()                                    # z <= 0
    return mesh.clipped(cpt.Plane(normal=(0, -1, 0), point=(0, 0, 0)))  # y >= 0


def check_mirror(ds):
    """Capytaine's own answer to what oFreq's symmetry xz assumes: X_i(-beta) = p_i X_i(beta)."""
    parity = np.array([1, -1, 1, -1, 1, -1])  # Surge Sway Heave Roll Pitch Yaw
    assert list(ds.influenced_dof.values) == ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"]
    x = ds.excitation_force.transpose("wave_direction", "omega", "influenced_dof").values
    worst = 0.0
    for j, beta in enumerate(HEADINGS_DEG):
        m = list(HEADINGS_DEG).index((360 - beta) % 360)
        worst = max(worst, np.abs(x[m] - parity * x[j]).max())
    worst /= np.abs(x).max()
    print(f"excitation: max |X(-beta) - p X(beta)| = {worst:.1e} of max |X|", file=sys.stderr)
    assert worst < 1e-12, "the mesh is not symmetric about y = 0"


def main():
    half = half_hull()
    mesh = cpt.ReflectionSymmetricMesh(half, cpt.xOz_Plane, name="hull")
    body = cpt.FloatingBody(mesh=mesh, dofs=cpt.rigid_body_dofs(rotation_center=ROTATION_CENTRE),
                            center_of_mass=CENTRE_OF_MASS, name="hull")
    body.mass = body.disp_mass(rho=RHO)
    body.inertia_matrix = body.compute_rigid_body_inertia(rho=RHO)
    body.hydrostatic_stiffness = body.compute_hydrostatic_stiffness(rho=RHO, g=G)
    print(f"{mesh.nb_faces} panels, mass {float(body.mass):.6g} kg", file=sys.stderr)

    test = xr.Dataset(coords={"omega": OMEGAS, "wave_direction": np.radians(HEADINGS_DEG.astype(float)),
                              "radiating_dof": list(body.dofs), "water_depth": [np.inf], "rho": [RHO], "g": [G]})
    full = cpt.BEMSolver().fill_dataset(test, body, progress_bar=False)
    check_mirror(full)
    # The same computation, headings 0..180 only: a selection, not a second solve.
    half_ds = full.isel(wave_direction=np.flatnonzero(HEADINGS_DEG <= 180))
    for name, ds in (("full.nc", full), ("half.nc", half_ds)):
        out = separate_complex_values(ds)
        for v in ("radiating_dof", "influenced_dof"):
            out[v] = out[v].astype(str)
        out.attrs["generated_by"] = f"tests/importers/capytaine/symmetry/generate_dataset.py, Capytaine {cpt.__version__}"
        out.to_netcdf(os.path.join(HERE, name), format="NETCDF3_64BIT")
        print(f"wrote {name}: {ds.sizes['omega']} omegas x {ds.sizes['wave_direction']} headings", file=sys.stderr)


if __name__ == "__main__":
    main()
