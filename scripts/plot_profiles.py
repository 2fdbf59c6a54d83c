#!/usr/bin/python3
"""The paper's Figs. 6 and 10 (bottom rows): from one snapshot of a magsph run, the fluid
velocity v_x against z, binned in z, in y-regions by the distance |y - y_c| from the chain's
centre plane (minimum image in the periodic y): edges in units of the bead radius a by --edges
(default 1.5 5 8.5, the paper's Fig. 4 regions of its 25a box: black, green, blue, red).
Only regions that the box holds are drawn. y_c is the chain's cy in chains.csv at the time
nearest the snapshot (--center: the box centre ly/2). The velocity is in units of the wall
speed gamma_dot Lz/2 (walls at z = 0 and Lz, gamma_dot = flow.shear_rate of the run's config),
with the undisturbed shear (z - Lz/2) gamma_dot for reference. Only fluid particles (kind 0).

  /usr/bin/python3 scripts/plot_profiles.py RUN_DIR/snapshots/snap_0000012345.h5 \\
      --output profiles.png
  /usr/bin/python3 scripts/plot_profiles.py RUN_DIR --time 880.9   # the snapshot nearest t"""
import argparse
import glob
import os

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from magsph_csv import columns, config_value, fail, read_config, read_table, save  # noqa: E402

COLORS = ["black", "green", "blue", "red"]


def pick_snapshot(path, time):
    """The snapshot file and its run directory: path itself, or in a run directory the one
    nearest to time (default: the last one)."""
    if not os.path.isdir(path):
        if not os.path.exists(path):
            fail(f"no {path}")
        return path, os.path.dirname(os.path.dirname(os.path.abspath(path)))
    files = sorted(glob.glob(os.path.join(path, "snapshots", "snap_*.h5")))
    if not files:
        fail(f"no snapshots in {path}/snapshots (output.snapshot_every)")
    if time is None:
        return files[-1], path
    times = []
    for f in files:
        with h5py.File(f, "r") as h:
            times.append(float(h.attrs["time"]))
    return files[int(np.argmin(np.abs(np.array(times) - time)))], path


def read_snapshot(path):
    """Positions, velocities and kinds of the particles, and the snapshot's attributes."""
    try:
        f = h5py.File(path, "r")
    except OSError as e:
        fail(f"{path}: not a readable HDF5 file ({e})")
    with f:
        for name in ("x", "v", "kind"):
            if f"/particles/{name}" not in f:
                fail(f"{path} has no /particles/{name} (output.snapshot_fields)")
        attrs = {k: f.attrs[k] for k in f.attrs}
        if "time" not in attrs:
            fail(f"{path} has no attribute time")
        return f["/particles/x"][:], f["/particles/v"][:], f["/particles/kind"][:], attrs


def chain_center_y(run_dir, time, chain):
    """cy of the chain in chains.csv at the sample nearest to time, and that sample's time."""
    path = os.path.join(run_dir, "chains.csv")
    if not os.path.exists(path):
        fail(f"no {path}; give --center for the box centre")
    t, ids, cy = columns(read_table(path), path, "time", "chain", "cy")
    rows = [k for k, c in enumerate(ids) if int(c) == chain]
    if not rows:
        fail(f"{path} has no chain {chain}")
    k = min(rows, key=lambda r: abs(t[r] - time))
    return cy[k], t[k]


def regions(edges, half_width):
    """(lower, upper, label) of each y-region that lies (partly) inside |y - y_c| <= half_width."""
    bounds = [0.0] + list(edges) + [np.inf]
    out = []
    for lo, hi in zip(bounds[:-1], bounds[1:]):
        if lo >= half_width:
            break
        if lo == 0:
            label = f"|y - y_c| < {hi:g}a"
        elif np.isinf(hi):
            label = f"|y - y_c| > {lo:g}a"
        else:
            label = f"{lo:g}a < |y - y_c| < {hi:g}a"
        out.append((lo, hi, label))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("snapshot", help="a snapshot file, or a run directory (its last snapshot, or --time)")
    ap.add_argument("--time", type=float, help="[T] with a run directory: the snapshot nearest this time")
    ap.add_argument("--run-dir", help="the run directory (default: the folder above snapshots/)")
    ap.add_argument("--edges", type=float, nargs="+", default=[1.5, 5.0, 8.5],
                    help="region edges of |y - y_c| in units of a (increasing)")
    ap.add_argument("--center", action="store_true", help="y_c = ly/2 instead of the chain's cy")
    ap.add_argument("--chain", type=int, default=0, help="chain id whose cy is y_c (default 0)")
    ap.add_argument("--bins", type=int, default=20, help="z bins (default 20)")
    ap.add_argument("--scatter", action="store_true", help="also draw every fluid particle")
    ap.add_argument("--output", help="image (PNG or PDF; both are written); default next to the snapshot")
    args = ap.parse_args()
    if any(b <= a for a, b in zip([0.0] + args.edges, args.edges)) or args.bins < 1:
        fail("--edges must be positive and increasing, --bins >= 1")

    path, run_dir = pick_snapshot(args.snapshot, args.time)
    run_dir = args.run_dir or run_dir
    x, v, kind, attrs = read_snapshot(path)
    config = read_config(run_dir)
    gamma_dot = float(config_value(config, "flow.shear_rate", run_dir))
    ly, lz = float(config_value(config, "box.ly", run_dir)), float(config_value(config, "box.lz", run_dir))
    beads = config.get("beads", {}).get("bead", [])
    a = float(beads[0].get("radius", 1.0)) if beads else 1.0
    time = float(attrs["time"])
    if args.center:
        yc = 0.5 * ly
    else:
        yc, tc = chain_center_y(run_dir, time, args.chain)
        print(f"y_c = {yc:.4g} from chains.csv at t = {tc:.6g} (snapshot t = {time:.6g})")

    fluid = kind == 0
    if not fluid.any():
        fail(f"{path} has no fluid particles (kind 0)")
    z, vx = x[fluid, 2], v[fluid, 0]
    dy = np.abs(np.mod(x[fluid, 1] - yc + 0.5 * ly, ly) - 0.5 * ly) / a
    scale = 0.5 * gamma_dot * lz if gamma_dot > 0 else 1.0
    zb = np.linspace(0.0, lz, args.bins + 1)
    zc = 0.5 * (zb[1:] + zb[:-1])

    fig, ax = plt.subplots(figsize=(5, 6))
    print(f"{'region':>28} {'particles':>9}  mean v_x/V_w per z bin")
    for n, (lo, hi, label) in enumerate(regions(args.edges, 0.5 * ly / a)):
        sel = (dy >= lo) & (dy < hi)
        if not sel.any():
            print(f"{label:>28} {0:>9}  (no fluid particle)")
            continue
        color = COLORS[n] if n < len(COLORS) else f"C{n}"
        if args.scatter:
            ax.plot(vx[sel] / scale, z[sel] / a, ".", ms=1.5, color=color, alpha=0.3)
        count, _ = np.histogram(z[sel], zb)
        total, _ = np.histogram(z[sel], zb, weights=vx[sel])
        ok = count > 0
        mean = total[ok] / count[ok] / scale
        ax.plot(mean, zc[ok] / a, "o-", ms=3, lw=1.0, color=color, label=label)
        print(f"{label:>28} {int(sel.sum()):>9}  " + " ".join(f"{m:.3f}" for m in mean))
    if gamma_dot > 0:
        ax.plot([-1.0, 1.0], [0.0, lz / a], "--", color="0.5", lw=0.8, label="undisturbed shear")
        ax.set_xlabel(r"$v_x / (\dot\gamma L_z/2)$")
        print(f"V_w = gamma_dot Lz/2 = {scale:.6g}")
    else:
        ax.set_xlabel(r"$v_x$ [L T$^{-1}$]")
    ax.set_ylabel(r"$z/a$")
    ax.set_ylim(0, lz / a)
    omega = config.get("magnetics", {}).get("omega", 0)
    phase = f", t omega_H/2pi = {time * omega / (2 * np.pi):.3f}" if omega else ""
    ax.set_title(f"{os.path.basename(path)}: t = {time:.5g}{phase}", fontsize=9)
    ax.legend(fontsize=7)
    save(fig, args.output, os.path.splitext(path)[0] + "_profiles.png")


if __name__ == "__main__":
    main()
