#!/usr/bin/python3
"""How runs settle: the mean of eta(t)/eta0 (series.csv) over each whole field period, and,
where the run wrote stress_planes.csv, the means of its two parts over the same periods (the
structure stress, pressure_part, and the viscous part; samples with no plane clear of the beads
are left out). One panel a quantity, one line a run, against the period number. The periods
are counted from t = 0 in units of 2pi/omega_H (from each run's config.resolved.toml); a last
period not yet whole (short by more than 1e-4 of a period, PERIOD_SLACK) is left out. With --print the means
are also printed, a line a run and quantity.

With --fit-z Z0 Z1 [Z0 Z1 ...], the period means of profile.csv's v_x in the bins whose centres
lie in those z ranges (clear of the walls and of the chain) are fitted with a straight line,
period by period, and the slope over the walls' shear rate (flow.shear_rate) is a further panel,
"clear-fluid shear rate"; where the viscous part was written, so is the viscous part divided by
that ratio, "viscous part per unit local rate".

With --chain-height, the period means of the chains' centre height above the cell's mid-plane,
cz - Lz/2 (chains.csv, averaged over the chains), are a further panel, "chain height above the
mid-plane": where a chain settles across the gap, one of the things that tells two realisations
of a run apart.

  /usr/bin/python3 scripts/plot_period_means.py RUN_DIR [RUN_DIR ...] --labels 1 2 \\
      --output period_means.png --print --fit-z 2.5 12.8 17.2 27.5 --chain-height"""
import argparse
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from magsph_csv import (PERIOD_SLACK, WINDOW_SLACK, columns, config_value, fail,  # noqa: E402
                        field_period, read_config, read_table, save, z_columns)


def period_means(t, values, period):
    """Means of the finite values over each whole period [k P, (k + 1) P) that the samples
    cover, in order from k = 0; a period with no finite value gives NaN. A last period that the
    samples miss by less than PERIOD_SLACK of it counts as whole (magsph_csv.py)."""
    if not t:
        return []
    whole = int(math.floor(t[-1] / period + PERIOD_SLACK))
    sums, counts = [0.0] * whole, [0] * whole
    for ti, v in zip(t, values):
        k = int(math.floor(ti / period + WINDOW_SLACK))
        if k < whole and math.isfinite(v):
            sums[k] += v
            counts[k] += 1
    return [s / c if c else math.nan for s, c in zip(sums, counts)]


def line_slope(x, y):
    """The least-squares slope of y against x (NaN with fewer than two distinct x or a NaN y)."""
    n = len(x)
    if n < 2 or any(not math.isfinite(v) for v in y):
        return math.nan
    mx, my = sum(x) / n, sum(y) / n
    sxx = sum((a - mx) ** 2 for a in x)
    return sum((a - mx) * (b - my) for a, b in zip(x, y)) / sxx if sxx > 0 else math.nan


def clear_fluid_rate(run_dir, period, ranges):
    """Per whole period: the slope of the period-mean v_x(z) over the profile bins whose
    centres lie in one of the (z0, z1) ranges, over flow.shear_rate."""
    path = os.path.join(run_dir, "profile.csv")
    table = read_table(path)
    chosen = [(z, name) for z, name in z_columns(table, path, "vx@z=")
              if any(z0 <= z <= z1 for z0, z1 in ranges)]
    if len(chosen) < 2:
        fail(f"{path}: {len(chosen)} profile bins within --fit-z {ranges}; a line needs two")
    t = columns(table, path, "time")[0]
    means = [period_means(t, columns(table, path, name)[0], period) for _, name in chosen]
    shear = config_value(read_config(run_dir), "flow.shear_rate", run_dir)
    if shear == 0:
        fail(f"{run_dir}: flow.shear_rate is 0: no rate to compare the fitted slope with")
    z = [z for z, _ in chosen]
    return [line_slope(z, [m[k] for m in means]) / shear for k in range(len(means[0]))]


def chain_height(run_dir, period):
    """Per whole period: the mean of cz - Lz/2 over chains.csv's rows (every chain, every
    sample) in it."""
    path = os.path.join(run_dir, "chains.csv")
    if not os.path.exists(path):
        fail(f"{run_dir}: --chain-height needs chains.csv (a run with chains)")
    t, cz = columns(read_table(path), path, "time", "cz")
    mid = 0.5 * float(config_value(read_config(run_dir), "box.lz", run_dir))
    return period_means(t, [z - mid for z in cz], period)


def run_means(run_dir, fit_z=None, height=False):
    """{quantity: period means} of one run: eta/eta0 always, the stress parts when written,
    with fit_z the clear fluid's shear rate (and the viscous part per unit of it), and with
    height the chains' height above the mid-plane."""
    period = field_period(run_dir)
    path = os.path.join(run_dir, "series.csv")
    t, eta = columns(read_table(path), path, "time", "eta_over_eta0")
    means = {"eta/eta0": period_means(t, eta, period)}
    planes = os.path.join(run_dir, "stress_planes.csv")
    if os.path.exists(planes):
        tp, s, v = columns(read_table(planes), planes, "time", "pressure_part", "viscous_part")
        means["structure stress"] = period_means(tp, s, period)
        means["viscous part"] = period_means(tp, v, period)
    if not means["eta/eta0"]:
        fail(f"{run_dir}: not one whole field period yet")
    if fit_z:
        rate = clear_fluid_rate(run_dir, period, fit_z)
        means["clear-fluid shear rate"] = rate
        if "viscous part" in means:
            means["viscous part per unit local rate"] = [
                v / r for v, r in zip(means["viscous part"], rate)]
    if height:
        means["chain height above the mid-plane"] = chain_height(run_dir, period)
    return means


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter,
                                epilog=__doc__.split("\n\n", 1)[1])
    p.add_argument("runs", nargs="+", metavar="RUN_DIR")
    p.add_argument("--labels", nargs="+", help="legend entries, one per run")
    p.add_argument("--title")
    p.add_argument("--output", help="image (PNG or PDF; both are written); default "
                   "period_means.png")
    p.add_argument("--print", action="store_true", help="also print the means")
    p.add_argument("--fit-z", nargs="+", type=float, metavar="Z",
                   help="z ranges Z0 Z1 [Z0 Z1 ...] [L] of the profile bins to fit")
    p.add_argument("--chain-height", action="store_true",
                   help="also the chains' centre height above the mid-plane, cz - Lz/2 [L]")
    args = p.parse_args()
    fit_z = None
    if args.fit_z:
        if len(args.fit_z) % 2 or any(a >= b for a, b in zip(args.fit_z[::2], args.fit_z[1::2])):
            fail(f"--fit-z takes pairs Z0 < Z1: got {args.fit_z}")
        fit_z = list(zip(args.fit_z[::2], args.fit_z[1::2]))
    if args.labels and len(args.labels) != len(args.runs):
        fail(f"--labels takes one entry per run: {len(args.runs)} runs, {len(args.labels)} labels")
    labels = args.labels or [os.path.basename(os.path.normpath(r)) for r in args.runs]

    runs = [(label, run_means(r, fit_z, args.chain_height)) for label, r in zip(labels, args.runs)]
    quantities = ["eta/eta0", "structure stress", "viscous part", "clear-fluid shear rate",
                  "viscous part per unit local rate", "chain height above the mid-plane"]
    shown = [q for q in quantities if any(q in m for _, m in runs)]
    fig, axes = plt.subplots(len(shown), 1, figsize=(6, 2.4 * len(shown)), sharex=True,
                             squeeze=False)
    for ax, q in zip(axes[:, 0], shown):
        for label, m in runs:
            if q in m:
                ax.plot(range(1, len(m[q]) + 1), m[q], "o-", label=label, ms=3)
                if args.print:
                    print(f"{label}  {q}: " + ", ".join(f"{x:.4f}" for x in m[q]))
        units = {"eta/eta0": "", "clear-fluid shear rate": r" [$\dot\gamma$]",
                 "viscous part per unit local rate": r" [$\eta_0$]",
                 "chain height above the mid-plane": " [L]"}
        ax.set_ylabel(q + units.get(q, r" [$\eta_0\dot\gamma$]"), fontsize=8)
        ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=8)
    axes[-1, 0].set_xlabel("field period")
    if args.title:
        axes[0, 0].set_title(args.title)
    save(fig, args.output, "period_means.png")


if __name__ == "__main__":
    main()
