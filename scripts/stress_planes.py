#!/usr/bin/env python3
"""The shear stress the SPH fluid carries across planes of constant z, split into its parts.

In steady Couette flow the x-force per area that the fluid above a plane z = z0 exerts on the
fluid below it is the same at every z0 and equals the wall stress that eta/eta0 (eq. 11) is
read from. This script sums eq. (1)'s pair forces F_ij over the fluid-fluid pairs that straddle
each plane (i below, j above) and splits them into

  pressure:  -(P_i/d_i^2 + P_j/d_j^2) W'(r) x_ij / r  (zero in a continuum, where pressure
             carries no shear stress, and zero on a lattice; not zero once the particles are
             disordered and their arrangement made anisotropic by the shear: an SPH structure
             stress, docs/MODEL.md),
  viscous:   (D + 2) eta0 f (1/d_i^2 + 1/d_j^2) (x_ij . v_ij) W'(r) x_ij / r^3,

with f the lattice viscosity correction (1/0.926914 when it is on). Both are printed in units
of eta0 gamma_dot, so that their sum is comparable with eta/eta0 at the same instant. Planes
with a boundary particle (wall or bead) within the cut-off are skipped: their pairs follow the
Morris no-slip rule, which this script does not repeat. Runs write the same split, averaged
over the planes, at every sample (stress_planes.csv, docs/OUTPUT.md); this script gives it
plane by plane, from snapshots. Needs snapshots with the fields
velocity, density, pressure and kind (the defaults) in RUN/snapshots/, and RUN/config.resolved.toml.

  /usr/bin/python3 scripts/stress_planes.py RUN/snapshots/snap_*.h5 [--planes N]
"""
import argparse
import os
import sys

import h5py
import numpy as np

from magsph_csv import read_config
from solvent_moment import SLIDING_LATTICE_MOMENT, quintic


def run_config(snapshot):
    """The resolved configuration of the run a snapshot belongs to."""
    run_dir = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(snapshot)), ".."))
    path = os.path.join(run_dir, "config.resolved.toml")
    if not os.path.exists(path):
        sys.exit(f"{snapshot}: no {path} (a snapshot must sit in RUN/snapshots/)")
    return read_config(run_dir)


def plane_stresses(path, planes=16, chunk=256):
    """(time, eta/eta0 units, [(z0, pressure part, viscous part)]) of one snapshot."""
    cfg = run_config(path)
    fluid_cfg = cfg["fluid"]
    if fluid_cfg.get("h_over_dx", 1.0) != 1.0 or fluid_cfg.get("isotropic_viscosity", False):
        sys.exit(f"{path}: h_over_dx != 1 and the isotropic viscous term are not handled")
    eta0, rho0 = fluid_cfg["eta0"], fluid_cfg.get("rho0", 1.0)
    factor = 1.0 / SLIDING_LATTICE_MOMENT if fluid_cfg.get("lattice_viscosity_correction",
                                                          True) else 1.0
    with h5py.File(path, "r") as f:
        for field in ("v", "p", "rho", "kind"):
            if field not in f["particles"]:
                sys.exit(f"{path}: the snapshot lacks particles/{field} (output.snapshot_fields)")
        x, v = f["particles/x"][:], f["particles/v"][:]
        p, rho, kind = f["particles/p"][:], f["particles/rho"][:], f["particles/kind"][:]
        dx = float(f.attrs["dx"])
        lengths = np.array([float(f.attrs[k]) for k in ("lx", "ly", "lz")])
        shear, time = float(f.attrs["shear_rate"]), float(f.attrs["time"])
    if shear == 0.0:
        sys.exit(f"{path}: no shear rate: nothing to scale the stress by")
    h, cut = dx, 3.0 * dx
    d = rho / (rho0 * dx ** 3)  # number density sum_j W_ij
    pd = p / d ** 2
    inv_d2 = 1.0 / d ** 2
    fluid = kind == 0
    area = lengths[0] * lengths[1]
    scale = eta0 * shear
    out = []
    for z0 in np.linspace(cut, lengths[2] - cut, planes):
        near = np.abs(x[:, 2] - z0) < cut
        if np.any(near & ~fluid):
            continue
        lo = np.where(near & (x[:, 2] < z0))[0]
        up = np.where(near & (x[:, 2] >= z0))[0]
        sp = sv = 0.0
        for start in range(0, len(lo), chunk):
            i = lo[start:start + chunk]
            r = x[i, None, :] - x[None, up, :]
            r[..., :2] -= lengths[:2] * np.round(r[..., :2] / lengths[:2])
            dist = np.sqrt(np.einsum("ijk,ijk->ij", r, r))
            inside = (dist < cut) & (dist > 0)
            safe = np.where(inside, dist, 1.0)
            wp = np.where(inside, quintic(dist / h)[1] / h ** 4, 0.0)
            sp += np.sum(-(pd[i, None] + pd[None, up]) * wp * r[..., 0] / safe)
            vij = v[i, None, :] - v[None, up, :]
            sv += np.sum(5.0 * eta0 * factor * (inv_d2[i, None] + inv_d2[None, up])
                         * np.einsum("ijk,ijk->ij", r, vij) * wp * r[..., 0] / safe ** 3)
        out.append((z0, sp / area / scale, sv / area / scale))
    return time, out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("files", nargs="+", help="snapshot files of one or more runs")
    ap.add_argument("--planes", type=int, default=16,
                    help="planes between the walls' reach, those near a bead skipped")
    args = ap.parse_args()
    means = []
    for path in args.files:
        time, rows = plane_stresses(path, args.planes)
        if not rows:
            print(f"{path}: t = {time:.6g}: every plane is within the cut-off of a boundary")
            continue
        pressure = np.mean([r[1] for r in rows])
        viscous = np.mean([r[2] for r in rows])
        means.append((pressure, viscous))
        print(f"{path}: t = {time:.6g} [T], {len(rows)} planes: pressure {pressure:.4f} "
              f"viscous {viscous:.4f} total {pressure + viscous:.4f} [eta0 gamma_dot]")
    if len(means) > 1:
        m = np.mean(means, axis=0)
        print(f"mean of {len(means)} snapshots: pressure {m[0]:.4f} viscous {m[1]:.4f} "
              f"total {m[0] + m[1]:.4f} [eta0 gamma_dot]")


if __name__ == "__main__":
    main()
