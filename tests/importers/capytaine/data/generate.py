#!/usr/bin/env python3
"""Generates the Capytaine validation datasets of capytaineToOFreq and Capytaine's own RAOs for them.

Needs Capytaine (pip install capytaine; written with 3.0.0) and netCDF4; ctest does not: the outputs are kept
in git. Runs in a few seconds (coarse meshes: the point is the import, not converged hydrodynamics).

    python3 generate.py            # writes the files below next to this script
    python3 generate.py barge_surge_heave_pitch       # only that one (Capytaine 2.3.1)
    python3 generate.py barge_surge_heave_pitch_rao   # its RAO (Capytaine 3.0.0)

Outputs (see README.md):
    sphere.nc, sphere.rao.csv              one body, 2 headings, rotation centre away from the centre of mass
    barge.nc, barge.rao.csv                one body, 3 headings; the file is rewritten with the frequencies in a
                                           shuffled order, without excitation_force (so the importer sorts and
                                           sums diffraction_force + Froude_Krylov_force), netCDF-3 char strings
    twoCylinders.nc, twoCylinders.rao.csv  two bodies cyl1/cyl2 (Multibody, DOFs cyl1__Surge ...), 3 headings,
                                           with a surge spring and a heave damper between them (rao arguments)
    bargeSurgeHeavePitch.nc                the barge with only Surge, Heave, Pitch (a DOF subset, Capytaine 2.3.1),
    bargeSurgeHeavePitch.inertia.csv       its inertia_matrix as text (for the numpy check of constant/bodies),
    bargeSurgeHeavePitch.rao.csv           and Capytaine 3.0.0's RAO of it
    rm3.rao.csv                            Capytaine's RAO of the WEC-Sim RM3 dataset (../../../../tutorials/
                                           oFreq/RM3capytaine/rm3_hydrodynamics.nc, Capytaine 2.3.1) with its own
                                           inertia_matrix and the 1.2e6 N s/m PTO, every 13th frequency

Each .rao.csv holds capytaine.post_pro.rao as returned: complex amplitudes for exp(-i omega t), per unit wave
amplitude, m/m and rad/m, one line per (omega, wave_direction, DOF).
"""
import os
import sys

import numpy as np
import xarray as xr

import capytaine as cpt
from capytaine.io.xarray import separate_complex_values
from capytaine.post_pro import rao

HERE = os.path.dirname(os.path.abspath(__file__))
RHO, G = 1000.0, 9.81

# Spring and damper between the two cylinders (relative surge spring, relative heave damper).
SPRING_SURGE = 2000.0   # N/m
DAMPER_HEAVE = 1500.0   # N s/m
RM3_PTO = 1.2e6         # N s/m, relative heave (WEC-Sim's RM3 PTO)


def rigid_body(mesh, name, centre_of_mass, rotation_centre):
    body = cpt.FloatingBody(mesh=mesh, dofs=cpt.rigid_body_dofs(rotation_center=rotation_centre),
                            center_of_mass=centre_of_mass, name=name).immersed_part()
    body.mass = body.disp_mass(rho=RHO)
    body.inertia_matrix = body.compute_rigid_body_inertia(rho=RHO)
    body.hydrostatic_stiffness = body.compute_hydrostatic_stiffness(rho=RHO, g=G)
    return body


def solve(body, omegas, directions):
    test = xr.Dataset(coords={"omega": omegas, "wave_direction": directions,
                              "radiating_dof": list(body.dofs), "water_depth": [np.inf], "rho": [RHO], "g": [G]})
    return cpt.BEMSolver().fill_dataset(test, body, progress_bar=False)


def write_rao(path, x, note):
    x = x.transpose("omega", "wave_direction", "radiating_dof")
    with open(path, "w") as f:
        f.write(f"# capytaine.post_pro.rao, Capytaine {cpt.__version__}: {note}\n")
        f.write("# complex amplitude per unit wave amplitude for exp(-i omega t) (Capytaine's convention), m/m, rad/m\n")
        f.write("omega,wave_direction,dof,re,im\n")
        for w in x.omega.values:
            for b in x.wave_direction.values:
                for d in x.radiating_dof.values:
                    v = complex(x.sel(omega=w, wave_direction=b, radiating_dof=d).values)
                    f.write(f"{float(w)!r},{float(b)!r},{d},{v.real!r},{v.imag!r}\n")


def coupling(dofs, a, b, kind, value):
    """A relative spring or damper between DOF `kind` of bodies a and b, as a (influenced, radiating) matrix."""
    m = xr.DataArray(np.zeros((len(dofs), len(dofs))), dims=["influenced_dof", "radiating_dof"],
                     coords={"influenced_dof": dofs, "radiating_dof": dofs})
    i, j = f"{a}__{kind}", f"{b}__{kind}"
    m.loc[{"influenced_dof": i, "radiating_dof": i}] = value
    m.loc[{"influenced_dof": j, "radiating_dof": j}] = value
    m.loc[{"influenced_dof": i, "radiating_dof": j}] = -value
    m.loc[{"influenced_dof": j, "radiating_dof": i}] = -value
    return m


def sphere():
    mesh = cpt.mesh_sphere(radius=1.0, center=(0, 0, 0), resolution=(10, 20))
    body = rigid_body(mesh, "sphere", centre_of_mass=(0, 0, -0.2), rotation_centre=(0, 0, 0))
    ds = solve(body, np.linspace(0.4, 3.2, 8), [0.0, np.pi / 4])
    cpt.export_dataset(os.path.join(HERE, "sphere.nc"), ds)  # netCDF-4, NC_STRING labels
    write_rao(os.path.join(HERE, "sphere.rao.csv"), rao(ds), "sphere.nc, its own inertia_matrix")


def barge():
    mesh = cpt.mesh_parallelepiped(size=(4, 2, 1), center=(0, 0, 0), resolution=(8, 4, 4))
    body = rigid_body(mesh, "barge", centre_of_mass=(0, 0, -0.1), rotation_centre=(0.5, 0, 0))
    ds = solve(body, np.linspace(0.5, 3.0, 8), [0.0, np.pi / 6, np.pi / 2])
    write_rao(os.path.join(HERE, "barge.rao.csv"), rao(ds), "barge.nc, its own inertia_matrix")
    # The same data in another order and form: shuffled frequencies, no excitation_force, netCDF-3.
    shuffled = ds.isel(omega=[3, 0, 7, 5, 1, 6, 2, 4]).drop_vars("excitation_force")
    out = separate_complex_values(shuffled)
    for v in ("radiating_dof", "influenced_dof"):
        out[v] = out[v].astype(str)
    out.to_netcdf(os.path.join(HERE, "barge.nc"), format="NETCDF3_64BIT")


def two_cylinders():
    def cylinder(name, x):
        mesh = cpt.mesh_vertical_cylinder(length=2.0, radius=0.75, center=(x, 0, 0), resolution=(3, 16, 4))
        return rigid_body(mesh, name, centre_of_mass=(x, 0, -0.45), rotation_centre=(x, 0, 0))
    both = cylinder("cyl1", -2.0) + cylinder("cyl2", 2.0)
    ds = solve(both, np.linspace(0.5, 4.0, 8), [-np.pi / 4, 0.0, np.pi / 2])
    cpt.export_dataset(os.path.join(HERE, "twoCylinders.nc"), ds)
    dofs = list(ds.influenced_dof.values)
    x = rao(ds, stiffness=coupling(dofs, "cyl1", "cyl2", "Surge", SPRING_SURGE),
            dissipation=coupling(dofs, "cyl1", "cyl2", "Heave", DAMPER_HEAVE))
    write_rao(os.path.join(HERE, "twoCylinders.rao.csv"), x,
              f"twoCylinders.nc, its own inertia_matrix, relative surge spring {SPRING_SURGE} N/m and relative "
              f"heave damper {DAMPER_HEAVE} N s/m between cyl1 and cyl2")


def barge_surge_heave_pitch():
    """The barge of barge() with only Surge, Heave and Pitch (issue 7 item 6, a DOF-subset dataset): its
    inertia_matrix is the 3 x 3 block of the rigid-body mass matrix about the rotation centre. Made with Capytaine
    2.3.1 (`keep_only_dofs`; 2.x datasets have no rotation_center: import with -referencePoint '(0.5 0 0)')."""
    mesh = cpt.mesh_parallelepiped(size=(4, 2, 1), center=(0, 0, 0), resolution=(8, 4, 4))
    body = cpt.FloatingBody(mesh=mesh, dofs=cpt.rigid_body_dofs(rotation_center=(0.5, 0, 0)),
                            center_of_mass=(0, 0, -0.1), name="barge").immersed_part()
    body.keep_only_dofs(["Surge", "Heave", "Pitch"])
    body.mass = body.disp_mass(rho=RHO)
    body.inertia_matrix = body.compute_rigid_body_inertia(rho=RHO)
    body.hydrostatic_stiffness = body.compute_hydrostatic_stiffness(rho=RHO, g=G)
    ds = solve(body, np.linspace(0.5, 3.0, 8), [0.0, np.pi / 6, np.pi / 2])
    cpt.export_dataset(os.path.join(HERE, "bargeSurgeHeavePitch.nc"), ds)
    with open(os.path.join(HERE, "bargeSurgeHeavePitch.inertia.csv"), "w") as f:
        f.write(f"# inertia_matrix of bargeSurgeHeavePitch.nc as Capytaine {cpt.__version__} computed it "
                "(about the rotation centre (0.5 0 0))\n")
        f.write("influenced_dof,radiating_dof,value\n")
        m = ds.inertia_matrix
        for i in m.influenced_dof.values:
            for j in m.radiating_dof.values:
                f.write(f"{i},{j},{float(m.sel(influenced_dof=i, radiating_dof=j))!r}\n")


def barge_surge_heave_pitch_rao():
    """Capytaine's RAO of bargeSurgeHeavePitch.nc, computed with Capytaine 3.0.0 (like rm3.rao.csv): 2.3.1's
    post_pro.rao solves with the radiation matrices transposed (H.transpose(..., 'radiating_dof',
    'influenced_dof')), which 3.0 corrected; the coarse barge's added mass is not symmetric enough to hide it."""
    from capytaine.io.xarray import merge_complex_values
    ds = merge_complex_values(xr.open_dataset(os.path.join(HERE, "bargeSurgeHeavePitch.nc")))
    write_rao(os.path.join(HERE, "bargeSurgeHeavePitch.rao.csv"), rao(ds),
              "bargeSurgeHeavePitch.nc (Capytaine 2.3.1), its own inertia_matrix")


def rm3():
    from capytaine.io.xarray import merge_complex_values
    path = os.path.join(HERE, "../../../../tutorials/oFreq/RM3capytaine/rm3_hydrodynamics.nc")
    ds = merge_complex_values(xr.open_dataset(path)).isel(omega=slice(0, None, 13))
    dofs = list(ds.influenced_dof.values)
    x = rao(ds, dissipation=coupling(dofs, "rm3_float", "rm3_spar", "Heave", RM3_PTO))
    write_rao(os.path.join(HERE, "rm3.rao.csv"), x,
              f"rm3_hydrodynamics.nc (every 13th omega), its own inertia_matrix, relative heave PTO damper "
              f"{RM3_PTO} N s/m between rm3_float and rm3_spar")


if __name__ == "__main__":
    makers = (sphere, barge, two_cylinders, rm3, barge_surge_heave_pitch, barge_surge_heave_pitch_rao)
    only = sys.argv[1:]  # names of makers, e.g. barge_surge_heave_pitch; none: all
    for make in makers:
        if only and make.__name__ not in only:
            continue
        make()
        print("done:", make.__name__, file=sys.stderr)
