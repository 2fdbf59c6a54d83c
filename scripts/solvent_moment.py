#!/usr/bin/env python3
"""The SPH solvent's own shear viscosity, read from a particle configuration.

The shear viscosity of eq. (1) for flow along x with gradient along z is set by the discrete
moment S_i = -5 sum_j W'(r_ij) x_ij^2 z_ij^2 / r_ij^3 / d_i^2 (lengths in units of dx, h = dx,
d_i = sum_j W_ij; docs/MODEL.md, "Lattice viscosity"): 0.882 on the lattice at rest, 0.927
averaged over the registry of sliding lattice layers (what the default viscosity correction
divides by), and other values once the fluid has lost its lattice order. This script computes
S_i for every fluid particle of a checkpoint (or a snapshot with the "kind" field), averages
it over layers of z, and estimates the solvent viscosity the wall force sees as the layers'
series (harmonic) mean over 0.927: eta_solvent / eta0. It also prints the fraction of fluid
particles more than 0.1 dx off the lattice planes in y or z (which the undisturbed shear does
not move), a measure of the disorder.

  /usr/bin/python3 scripts/solvent_moment.py RUN/checkpoint.h5 [--layers N]

With --plot OUT it also draws, against time (in field periods where the run has a rotating or
oscillating field), the solvent estimate and the moment of the layer by each wall, one line a
run (the files grouped by the run directory they lie in, RUN/ or RUN/snapshots/):

  /usr/bin/python3 scripts/solvent_moment.py RUN_A/snapshots/snap_*.h5 RUN_B/snapshots/snap_*.h5 \
      --plot solvent.png [--labels A B]
"""
import argparse
import os
import sys
import tomllib

import h5py
import numpy as np

from magsph_csv import fail, field_omega, save

SLIDING_LATTICE_MOMENT = 0.926914  # lattice_shear_moment(1, sliding) in src/magsph/setup/derived.cpp


def quintic(q):
    """W and dW/dq of the quintic spline at h = 1 (DESIGN.md §1)."""
    s = 1.0 / (120.0 * np.pi)
    w = (np.where(q < 3, (3 - q) ** 5, 0) - 6 * np.where(q < 2, (2 - q) ** 5, 0)
         + 15 * np.where(q < 1, (1 - q) ** 5, 0))
    dw = (-5 * np.where(q < 3, (3 - q) ** 4, 0) + 30 * np.where(q < 2, (2 - q) ** 4, 0)
          - 75 * np.where(q < 1, (1 - q) ** 4, 0))
    return s * w, s * dw


def load(path):
    """Positions in units of dx, box lengths, periodicity, a fluid mask."""
    with h5py.File(path, "r") as f:
        x = f["particles/x"][:]
        if "config" in f.attrs:  # a checkpoint
            cfg = tomllib.loads(f.attrs["config"])
            box, dx = cfg["box"], cfg["fluid"]["dx"]
            if cfg["fluid"].get("h_over_dx", 1.0) != 1.0:
                sys.exit(f"{path}: h_over_dx != 1 is not handled")
            lengths = np.array([box["lx"], box["ly"], box["lz"]])
            walls = box["kind"] == "walls"
            bodies = f["bodies/position"][:]
            beads = cfg.get("beads", {}).get("bead", [])
            centres = bodies[2:] if walls else bodies
            fluid = np.ones(len(x), bool)
            if walls:
                fluid &= (x[:, 2] > 0) & (x[:, 2] < lengths[2])
            if len(centres) == len(beads):
                for c, b in zip(centres, beads):
                    d = x - c
                    d[:, :2] -= lengths[:2] * np.round(d[:, :2] / lengths[:2])
                    fluid &= np.linalg.norm(d, axis=1) >= b["radius"]
            elif beads:
                print(f"{path}: bodies do not map onto beads one to one; bead particles are "
                      "not excluded", file=sys.stderr)
        else:  # a snapshot
            if "kind" not in f["particles"]:
                sys.exit(f"{path}: a snapshot needs the 'kind' field (output.snapshot_fields)")
            dx = float(f.attrs["dx"])
            lengths = np.array([float(f.attrs[k]) for k in ("lx", "ly", "lz")])
            fluid = f["particles/kind"][:] == 0
            walls = bool(np.any(~fluid & ((x[:, 2] < 0) | (x[:, 2] > lengths[2]))))
    periodic = np.array([True, True, not walls])
    return x / dx, lengths / dx, periodic, fluid


def file_time(path):
    """The time [T] a checkpoint or snapshot was written at, None if the file has none."""
    with h5py.File(path, "r") as f:
        return float(f.attrs["time"]) if "time" in f.attrs else None


def run_dir_of(path):
    """The run directory a checkpoint (RUN/checkpoint.h5) or snapshot (RUN/snapshots/x.h5) lies
    in."""
    folder = os.path.dirname(os.path.abspath(path))
    return os.path.dirname(folder) if os.path.basename(folder) == "snapshots" else folder


def plot(results, labels, output, top_label="η_solvent / η0",
         bottom_label="moment of the layer by the wall", reference=SLIDING_LATTICE_MOMENT,
         name="solvent_moment.png"):
    """A value and the wall layers' values against time, one line a run; results maps a run
    directory to its (time, value, layer values) rows in the files' order; reference, if not
    None, is drawn as a dotted line under the layers."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    units = set()
    for (run, rows), label in zip(results.items(), labels):
        omega = field_omega(run)
        scale = omega / (2 * np.pi) if omega else 1.0
        units.add("field periods" if omega else "[T]")
        rows = sorted(rows, key=lambda row: row[0])
        t = np.array([row[0] for row in rows]) * scale
        line, = top.plot(t, [row[1] for row in rows], "o-", ms=3, label=label)
        bottom.plot(t, [row[2][0] for row in rows], "o-", ms=3, color=line.get_color(),
                    label=f"{label}, lower wall")
        bottom.plot(t, [row[2][-1] for row in rows], "s--", ms=3, color=line.get_color(),
                    label=f"{label}, upper wall")
    if reference is not None:
        bottom.axhline(reference, color="grey", lw=0.8, ls=":")
    top.set_ylabel(top_label)
    bottom.set_ylabel(bottom_label)
    bottom.set_xlabel("t (" + " or ".join(sorted(units)) + ")")
    top.legend(fontsize=8)
    bottom.legend(fontsize=7, ncol=2)
    save(fig, output, name)


def run_labels(args):
    """The runs args.files lie in (in the files' order) and a label for each (args.labels or
    the run directory's name); refuses labels without --plot and a label count that is not the
    runs'."""
    if args.labels and not args.plot:
        fail("--labels labels the lines of --plot; give --plot OUT")
    runs = list(dict.fromkeys(run_dir_of(path) for path in args.files))
    labels = args.labels or [os.path.basename(run) for run in runs]
    if len(labels) != len(runs):
        fail(f"--labels: {len(labels)} given for {len(runs)} runs")
    return runs, labels


def file_times(args):
    """Each of args.files' times (None where it has none); with --plot a file without one is
    refused, before any work."""
    times = {path: file_time(path) for path in args.files}
    if args.plot:
        for path, time in times.items():
            if time is None:
                fail(f"{path}: no time attribute to plot against")
    return times


def by_layer(z, values, layers):
    """The mean of values over each of layers equal layers of z spanning z's range."""
    edges = np.linspace(z.min(), z.max() + 1e-9, layers + 1)
    return np.array([values[(z >= lo) & (z < hi)].mean() for lo, hi in zip(edges, edges[1:])])


def min_image(r, lengths, periodic):
    """The separations r (last axis x, y, z) wrapped to their minimum image in place along the
    periodic directions; returns r."""
    for a in range(3):
        if periodic[a]:
            r[..., a] -= lengths[a] * np.round(r[..., a] / lengths[a])
    return r


def sphere_chunks(x, lengths, periodic, rows_order, cand_order, chunk=256):
    """Chunks of the particles rows_order against the candidates cand_order (both sorted by z)
    that can lie within the cut-off of them (all of cand_order if z is periodic, else the slab
    of the chunk's z range), with the minimum-image separations x_i - x_j in lattice units
    (cut-off 3): yields (start, rows, cand, r)."""
    zs = x[cand_order, 2]
    for start in range(0, len(rows_order), chunk):
        rows = rows_order[start:start + chunk]
        if periodic[2]:
            cand = cand_order
        else:
            lo = np.searchsorted(zs, x[rows, 2].min() - 3.0)
            hi = np.searchsorted(zs, x[rows, 2].max() + 3.0, side="right")
            cand = cand_order[lo:hi]
        yield start, rows, cand, min_image(x[rows, None, :] - x[None, cand, :], lengths, periodic)


def cell_grid(x, lengths, periodic, reach=2):
    """Cells at least 3/reach wide (3 is the cut-off) over the particles x: (origin, span,
    cells along each axis, reach), or None when a periodic direction is too short for 2 reach + 1
    distinct cells."""
    lo = np.where(periodic, 0.0, x.min(axis=0))
    span = np.where(periodic, lengths, x.max(axis=0) - lo + 1e-9)
    n = np.maximum((span * reach // 3.0).astype(int), 1)
    return None if np.any(periodic & (n < 2 * reach + 1)) else (lo, span, n, reach)


def cell_blocks(x, lengths, periodic, rows, grid, batch=64):
    """The particles rows binned into the cells of grid (from cell_grid), met against
    all particles of the cells within reach of theirs, a batch of cells at a time: yields
    (members, cand, r), members (k,) the rows of the batch, cand (k, m) their candidates (-1 for
    padding) and r (k, m, 3) the minimum-image separations x_i - x_j (NaN at padding)."""
    lo, span, n, reach = grid
    c = np.floor((x - lo) / (span / n)).astype(int)
    c = np.where(periodic, c % n, np.clip(c, 0, n - 1))
    flat = (c[:, 0] * n[1] + c[:, 1]) * n[2] + c[:, 2]
    ncell = int(np.prod(n))

    def table(members):
        """cell -> its particles among members, padded with -1; one extra empty cell last."""
        order = members[np.argsort(flat[members], kind="stable")]
        counts = np.bincount(flat[order], minlength=ncell)
        start = np.concatenate([[0], np.cumsum(counts)])
        out = np.full((ncell + 1, max(int(counts.max()), 1)), -1)
        out[flat[order], np.arange(len(order)) - start[flat[order]]] = order
        return out

    everyone, own = table(np.arange(len(x))), table(rows)
    cells = np.stack(np.unravel_index(np.arange(ncell), n), axis=1)
    steps = np.arange(-reach, reach + 1)
    offsets = np.stack(np.meshgrid(steps, steps, steps, indexing="ij"), axis=-1).reshape(-1, 3)
    xp = np.vstack([x, np.full((1, 3), np.nan)])  # index -1: padding
    for first in range(0, ncell, batch):
        around = cells[first:first + batch, None, :] + offsets[None, :, :]
        outside = np.any(~periodic & ((around < 0) | (around >= n)), axis=2)
        around %= n
        around = (around[..., 0] * n[1] + around[..., 1]) * n[2] + around[..., 2]
        around[outside] = ncell  # the empty cell
        cand = everyone[around].reshape(around.shape[0], -1)
        cand = np.take_along_axis(cand, np.argsort(cand < 0, axis=1, kind="stable"), axis=1)
        cand = cand[:, :max(int((cand >= 0).sum(axis=1).max()), 1)]  # the padding cut off
        members = own[first:min(first + batch, ncell)]
        keep = members.ravel() >= 0
        if not keep.any():
            continue
        pairs = np.repeat(cand, members.shape[1], axis=0)[keep]
        mine = members.ravel()[keep]
        with np.errstate(invalid="ignore"):
            r = min_image(xp[mine][:, None, :] - xp[pairs], lengths, periodic)
        yield mine, pairs, r


def neighbour_blocks(x, lengths, periodic, rows, chunk=256):
    """The particles rows against their candidates, by cell_blocks, or where a periodic
    direction is too short for its cells by sphere_chunks (every particle, or those of the z
    slab, a candidate): yields (members, cand, r) as cell_blocks does, cand (k, m)."""
    grid = cell_grid(x, lengths, periodic)
    if grid is not None:
        yield from cell_blocks(x, lengths, periodic, rows, grid)
        return
    rows = rows[np.argsort(x[rows, 2], kind="stable")]  # chunks of nearby z
    order = np.argsort(x[:, 2], kind="stable")
    for _, members, cand, r in sphere_chunks(x, lengths, periodic, rows, order, chunk):
        yield members, np.broadcast_to(cand, (len(members), len(cand))), r


def moments(x, lengths, periodic, fluid, chunk=256):
    """S_i for the fluid particles (lattice units, h = 1, cut-off 3)."""
    rows_all, out = [], []
    for rows, _, r in neighbour_blocks(x, lengths, periodic, np.where(fluid)[0], chunk):
        with np.errstate(invalid="ignore"):
            d = np.sqrt(np.einsum("ijk,ijk->ij", r, r))
            w, dw = quintic(d)
            dens = w.sum(axis=1)
            safe = np.where(d > 0, d, 1.0)
            m = np.where(d > 0, dw * r[..., 0] ** 2 * r[..., 2] ** 2 / safe ** 3, 0.0)
        rows_all.append(rows)
        out.append(-5.0 * m.sum(axis=1) / dens ** 2)
    return np.concatenate(rows_all), np.concatenate(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("files", nargs="+", help="checkpoint.h5 or snapshot files")
    ap.add_argument("--layers", type=int, default=10, help="layers of z for the series mean")
    ap.add_argument("--plot", metavar="OUT", help="also draw the estimate against time (PNG, PDF)")
    ap.add_argument("--labels", nargs="+", help="one label a run for --plot")
    args = ap.parse_args()
    runs, labels = run_labels(args)
    times = file_times(args)
    results = {run: [] for run in runs}
    for path in args.files:
        x, lengths, periodic, fluid = load(path)
        idx, s = moments(x, lengths, periodic, fluid)
        z = x[idx, 2]
        # distance of y and z from the nearest lattice plane (sites at (k + 1/2) dx)
        yz = x[idx, 1:] - 0.5
        off = np.abs(yz - np.round(yz)).max(axis=1)
        layer = by_layer(z, s, args.layers)
        series = 1.0 / np.mean(1.0 / layer)
        time = times[path]
        at = "" if time is None else f" at t = {time:.1f} [T]"
        print(f"{path}{at}: {len(idx)} fluid particles, S mean {s.mean():.4f}, "
              f"off the lattice planes {np.mean(off > 0.1):.2f}")
        print("  S by layer of z: " + " ".join(f"{v:.3f}" for v in layer))
        print(f"  eta_solvent/eta0 = {series / SLIDING_LATTICE_MOMENT:.4f} "
              f"(series mean {series:.4f} over the sliding lattice's {SLIDING_LATTICE_MOMENT})")
        if args.plot:
            results[run_dir_of(path)].append((time, series / SLIDING_LATTICE_MOMENT, layer))
    if args.plot:
        plot(results, labels, args.plot)


if __name__ == "__main__":
    main()
