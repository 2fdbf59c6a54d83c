#!/usr/bin/python3
"""The split of the fluid's shear stress across the gap, plane by plane: the structure stress
(pressure part), the viscous part and their sum at each plane of stress_profile.csv (written
with output.stress_profile = true), averaged over the last whole field periods of the file (or
over all of it without a field, or with --all). In units of eta0 gamma_dot, so that the sum
compares with eta/eta0; a plane near a bead is left out of the samples where it is (NaN). In a
steady state the sum is the same at every plane, so where one part is smaller the other is
larger. With --print the means are also printed, a line a plane.

  /usr/bin/python3 scripts/plot_stress_profile.py RUN_DIR [--periods 1] [--print] \\
      [--output stress_profile.png]"""
import argparse
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from magsph_csv import (WINDOW_SLACK, fail, field_omega, read_table, save,  # noqa: E402
                        whole_periods, z_columns)


def window_mean(t, values, start, end):
    """Mean of the finite values sampled in [start, end), and how many there were."""
    chosen = [v for ti, v in zip(t, values) if start <= ti < end and math.isfinite(v)]
    return (sum(chosen) / len(chosen) if chosen else math.nan), len(chosen)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter,
                                epilog=__doc__.split("\n\n", 1)[1])
    p.add_argument("run", metavar="RUN_DIR")
    p.add_argument("--periods", type=int, default=1, help="whole field periods at the end "
                   "to average over (default 1)")
    p.add_argument("--all", action="store_true", help="average over every sample instead")
    p.add_argument("--print", action="store_true", help="also print the means")
    p.add_argument("--output", help="image (PNG or PDF; both are written); default "
                   "RUN_DIR/stress_profile.png")
    args = p.parse_args()
    if args.periods < 1:
        fail(f"--periods must be >= 1 (got {args.periods})")
    path = os.path.join(args.run, "stress_profile.csv")
    if not os.path.exists(path):
        fail(f"no {path}: run with output.stress_profile = true (docs/config.md)")
    table = read_table(path)
    t = table.get("time", [])
    if len(t) < 1:
        fail(f"{path} has no samples")
    pressure, viscous = z_columns(table, path, "pressure@z="), z_columns(table, path, "viscous@z=")
    if [z for z, _ in pressure] != [z for z, _ in viscous]:
        fail(f"{path}: the pressure and viscous columns are not at the same planes")

    start, end, what = t[0], math.inf, "every sample"
    omega = field_omega(args.run)
    if omega and not args.all:
        period = 2 * math.pi / omega
        span = whole_periods(t[0], t[-1], period, args.periods)
        if span:
            start, end = span[0], span[1] + WINDOW_SLACK * period
            what = f"the last {span[2]} field period(s), t = [{span[0]:.6g}, {span[1]:.6g}]"
    z = [zk for zk, _ in pressure]
    s = [window_mean(t, table[name], start, end) for _, name in pressure]
    v = [window_mean(t, table[name], start, end) for _, name in viscous]
    total = [a[0] + b[0] for a, b in zip(s, v)]
    print(f"{path}: {len(z)} planes, means over {what}")
    if args.print:
        print("z [L]  structure  viscous  total  samples")
        for k, zk in enumerate(z):
            print(f"{zk:.4g}  {s[k][0]:.4f}  {v[k][0]:.4f}  {total[k]:.4f}  {s[k][1]}")

    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(z, total, "o-", ms=3, label="sum")
    ax.plot(z, [m for m, _ in v], "s-", ms=3, label="viscous part")
    ax.plot(z, [m for m, _ in s], "^-", ms=3, label="structure stress")
    ax.set_xlabel("z [L]")
    ax.set_ylabel(r"$\sigma_{xz}$ [$\eta_0\dot\gamma$]")
    ax.set_title(f"{os.path.basename(os.path.normpath(args.run))}: {what}", fontsize=8)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, args.output, os.path.join(args.run, "stress_profile.png"))


if __name__ == "__main__":
    main()
