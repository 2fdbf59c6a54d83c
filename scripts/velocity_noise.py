#!/usr/bin/env python3
"""The SPH fluid's particle-scale velocity noise, read from a checkpoint.

The flow a wall-driven cell carries is smooth on the scale of the kernel: within a cut-off
sphere of radius 3 dx it is close to linear, and the mean velocity of the fluid particles in
that sphere is the velocity at its centre. What each particle's velocity differs from that mean
by is noise at the particle scale, which a disordered SPH fluid carries besides the flow. This
script computes, for every fluid particle at least 3 dx from the walls, dv_i = v_i - (mean of
v_j over the fluid particles within 3 dx, i included), and prints its root mean square in units
of gamma_dot dx (the velocity difference of two neighbouring layers of the undisturbed shear),
over all of them and over those at least one bead radius (`--far`, in units of the bead radius
a = 1) from every bead particle. A linear flow gives zero; noise that falls with the shear more
slowly than the flow does grows in these units as the shear slows.

  /usr/bin/python3 scripts/velocity_noise.py RUN/checkpoint.h5 [RUN/checkpoint.h5 ...] [--far A]
"""
import argparse
import sys
import tomllib

import h5py
import numpy as np

from solvent_moment import load, min_image, sphere_chunks


def noise(x, v, lengths, periodic, fluid, chunk=256):
    """dv_i of the fluid particles (positions in units of dx, cut-off 3)."""
    idx = np.where(fluid)[0]
    order = idx[np.argsort(x[idx, 2], kind="stable")]
    out = np.empty((len(order), 3))
    for start, rows, cand, r in sphere_chunks(x, lengths, periodic, order, order, chunk):
        inside = np.einsum("ijk,ijk->ij", r, r) < 9.0
        mean = inside.astype(float) @ v[cand] / inside.sum(axis=1)[:, None]
        out[start:start + len(rows)] = v[rows] - mean
    return order, out


def nearest_bead_distance(x, lengths, periodic, fluid, rows, chunk=512):
    """Distance (units of dx) from each of rows to the nearest bead particle (inf if none)."""
    inner = (x[:, 2] > 0) & (x[:, 2] < lengths[2]) if not periodic[2] else np.ones(len(x), bool)
    beads = x[~fluid & inner]
    out = np.full(len(rows), np.inf)
    if len(beads) == 0:
        return out
    for start in range(0, len(rows), chunk):
        r = min_image(x[rows[start:start + chunk], None, :] - beads[None, :, :], lengths, periodic)
        out[start:start + chunk] = np.sqrt(np.einsum("ijk,ijk->ij", r, r).min(axis=1))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("files", nargs="+", help="checkpoint.h5 files")
    ap.add_argument("--far", type=float, default=1.0,
                    help="distance from every bead particle, in bead radii (a = 1), of the "
                         "second figure")
    args = ap.parse_args()
    for path in args.files:
        x, lengths, periodic, fluid = load(path)
        with h5py.File(path, "r") as f:
            if "config" not in f.attrs or "particles/v" not in f:
                sys.exit(f"{path}: not a checkpoint (needs its config and particles/v)")
            cfg = tomllib.loads(f.attrs["config"])
            v = f["particles/v"][:]
        dx, shear = cfg["fluid"]["dx"], cfg.get("flow", {}).get("shear_rate", 0.0)
        if not shear > 0:
            sys.exit(f"{path}: flow.shear_rate must be positive to scale the noise")
        rows, dv = noise(x, v, lengths, periodic, fluid)
        core = np.ones(len(rows), bool) if periodic[2] else \
            (x[rows, 2] >= 3.0) & (x[rows, 2] <= lengths[2] - 3.0)
        far = core & (nearest_bead_distance(x, lengths, periodic, fluid, rows) >= args.far / dx)
        scale = shear * dx

        def rms(mask):
            return np.sqrt(np.mean(np.sum(dv[mask] ** 2, axis=1))) / scale if mask.any() \
                else float("nan")

        print(f"{path}: gamma_dot = {shear:.4g} [T^-1], {core.sum()} fluid particles 3 dx or "
              f"more from the walls, {far.sum()} of them {args.far:g} a or more from the beads")
        print(f"  velocity noise rms/(gamma_dot dx) = {rms(core):.4f} "
              f"(far from the beads {rms(far):.4f})")


if __name__ == "__main__":
    main()
