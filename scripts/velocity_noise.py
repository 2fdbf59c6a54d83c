#!/usr/bin/env python3
"""The SPH fluid's particle-scale velocity noise, read from a checkpoint or a snapshot.

The flow a wall-driven cell carries is smooth on the scale of the kernel: within a cut-off
sphere of radius 3 dx it is close to linear, and the mean velocity of the fluid particles in
that sphere is the velocity at its centre. What each particle's velocity differs from that mean
by is noise at the particle scale, which a disordered SPH fluid carries besides the flow. This
script computes, for every fluid particle, dv_i = v_i - (mean of v_j over the fluid particles
within 3 dx, i included, and no further from i in z than i lies from the nearer wall: a region
symmetric in z about i, so that by the walls too a linear shear is its own mean), and prints
its root mean square in units of gamma_dot dx (the velocity difference of two neighbouring
layers of the undisturbed shear) over the fluid particles at least 3 dx from the walls, over
those of them at least one bead radius (`--far`, in units of the bead radius a = 1) from every
bead particle, and by layer of z across the whole gap (`--layers`, the layers of
solvent_moment.py). A linear flow gives zero; noise that falls with the shear more slowly than
the flow does grows in these units as the shear slows.

  /usr/bin/python3 scripts/velocity_noise.py RUN/checkpoint.h5 [RUN/checkpoint.h5 ...] [--far A]

With --plot OUT it also draws, against time (in field periods where the run has a field), the
noise 3 dx or more from the walls and that of the layer by each wall, one line a run:

  /usr/bin/python3 scripts/velocity_noise.py RUN_A/snapshots/snap_*.h5 RUN_B/snapshots/snap_*.h5 \
      --plot noise.png [--labels A B]
"""
import argparse
import tomllib

import h5py
import numpy as np

from magsph_csv import fail
from solvent_moment import (by_layer, file_times, load, min_image, neighbour_blocks, plot,
                            run_dir_of, run_labels)


def noise(x, v, lengths, periodic, fluid, chunk=256):
    """dv_i of the fluid particles (positions in units of dx, cut-off 3): v_i less the mean
    velocity of the fluid particles within the cut-off of i and no further from it in z than
    it lies from the nearer wall, a region symmetric in z about i, so that a linear shear is its
    own mean by the walls too. Returns the fluid particles' indices and their dv."""
    reach = np.full(len(x), 3.0) if periodic[2] else \
        np.clip(np.minimum(x[:, 2], lengths[2] - x[:, 2]), 0.0, 3.0)
    rows_all, out = [], []
    vp = np.vstack([v, np.zeros((1, 3))])  # index -1: padding
    fp = np.append(fluid, False)
    for rows, cand, r in neighbour_blocks(x, lengths, periodic, np.where(fluid)[0], chunk):
        with np.errstate(invalid="ignore"):
            inside = (np.einsum("ijk,ijk->ij", r, r) < 9.0) & fp[cand] \
                & (np.abs(r[..., 2]) <= reach[rows, None])
        mean = np.einsum("ij,ijk->ik", inside.astype(float), vp[cand]) / inside.sum(axis=1)[:, None]
        rows_all.append(rows)
        out.append(v[rows] - mean)
    return np.concatenate(rows_all), np.concatenate(out)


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


def read_velocities(path):
    """v, the wall shear rate [T^-1] and dx of a checkpoint or a snapshot."""
    with h5py.File(path, "r") as f:
        if "particles/v" not in f:
            fail(f"{path}: no particles/v (a snapshot needs the 'v' field)")
        v = f["particles/v"][:]
        if "config" in f.attrs:
            cfg = tomllib.loads(f.attrs["config"])
            dx, shear = cfg["fluid"]["dx"], cfg.get("flow", {}).get("shear_rate", 0.0)
        else:
            dx, shear = float(f.attrs["dx"]), float(f.attrs.get("shear_rate", 0.0))
    if not shear > 0:
        fail(f"{path}: flow.shear_rate must be positive to scale the noise")
    return v, shear, dx


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("files", nargs="+", help="checkpoint.h5 or snapshot files")
    ap.add_argument("--far", type=float, default=1.0,
                    help="distance from every bead particle, in bead radii (a = 1), of the "
                         "second figure")
    ap.add_argument("--layers", type=int, default=10, help="layers of z for the noise by layer")
    ap.add_argument("--plot", metavar="OUT",
                    help="also draw the noise against time, and the wall layers' (PNG, PDF)")
    ap.add_argument("--labels", nargs="+", help="one label a run for --plot")
    args = ap.parse_args()
    runs, labels = run_labels(args)
    times = file_times(args)
    results = {run: [] for run in runs}
    for path in args.files:
        x, lengths, periodic, fluid = load(path)
        v, shear, dx = read_velocities(path)
        rows, dv = noise(x, v, lengths, periodic, fluid)
        core = np.ones(len(rows), bool) if periodic[2] else \
            (x[rows, 2] >= 3.0) & (x[rows, 2] <= lengths[2] - 3.0)
        far = core & (nearest_bead_distance(x, lengths, periodic, fluid, rows) >= args.far / dx)
        scale = shear * dx
        square = np.sum(dv ** 2, axis=1)

        def rms(mask):
            return np.sqrt(np.mean(square[mask])) / scale if mask.any() else float("nan")

        layer = np.sqrt(by_layer(x[rows, 2], square, args.layers)) / scale
        at = "" if times[path] is None else f" at t = {times[path]:.1f} [T]"
        print(f"{path}{at}: gamma_dot = {shear:.4g} [T^-1], {core.sum()} fluid particles 3 dx or "
              f"more from the walls, {far.sum()} of them {args.far:g} a or more from the beads")
        print(f"  velocity noise rms/(gamma_dot dx) = {rms(core):.4f} "
              f"(far from the beads {rms(far):.4f})")
        print("  by layer of z: " + " ".join(f"{value:.3f}" for value in layer))
        if args.plot:
            results[run_dir_of(path)].append((times[path], rms(core), layer))
    if args.plot:
        plot(results, labels, args.plot,
             top_label="velocity noise / (γ̇ Δr),\n3 Δr or more from the walls",
             bottom_label="noise in the layer by the wall", reference=None,
             name="velocity_noise.png")


if __name__ == "__main__":
    main()
