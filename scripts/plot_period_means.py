#!/usr/bin/python3
"""How runs settle: the mean of eta(t)/eta0 (series.csv) over each whole field period, and,
where the run wrote stress_planes.csv, the means of its two parts over the same periods (the
structure stress, pressure_part, and the viscous part; samples with no plane clear of the beads
are left out). One panel a quantity, one line a run, against the period number. The periods
are counted from t = 0 in units of 2pi/omega_H (from each run's config.resolved.toml); a last
period not yet whole (short by more than 1e-4 of a period) is left out. With --print the means
are also printed, a line a run and quantity.

  /usr/bin/python3 scripts/plot_period_means.py RUN_DIR [RUN_DIR ...] --labels 1 2 \\
      --output period_means.png --print"""
import argparse
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from magsph_csv import columns, fail, field_period, read_table, save  # noqa: E402


def period_means(t, values, period):
    """Means of the finite values over each whole period [k P, (k + 1) P) that the samples
    cover, in order from k = 0; a period with no finite value gives NaN. A last period that the
    samples miss by less than 1e-4 of it counts as whole (an end time written to a few digits)."""
    if not t:
        return []
    whole = int(math.floor(t[-1] / period + 1e-4))
    sums, counts = [0.0] * whole, [0] * whole
    for ti, v in zip(t, values):
        k = int(math.floor(ti / period + 1e-9))
        if k < whole and math.isfinite(v):
            sums[k] += v
            counts[k] += 1
    return [s / c if c else math.nan for s, c in zip(sums, counts)]


def run_means(run_dir):
    """{quantity: period means} of one run: eta/eta0 always, the stress parts when written."""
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
    args = p.parse_args()
    if args.labels and len(args.labels) != len(args.runs):
        fail(f"--labels takes one entry per run: {len(args.runs)} runs, {len(args.labels)} labels")
    labels = args.labels or [os.path.basename(os.path.normpath(r)) for r in args.runs]

    runs = [(label, run_means(r)) for label, r in zip(labels, args.runs)]
    quantities = ["eta/eta0", "structure stress", "viscous part"]
    shown = [q for q in quantities if any(q in m for _, m in runs)]
    fig, axes = plt.subplots(len(shown), 1, figsize=(6, 2.4 * len(shown)), sharex=True,
                             squeeze=False)
    for ax, q in zip(axes[:, 0], shown):
        for label, m in runs:
            if q in m:
                ax.plot(range(1, len(m[q]) + 1), m[q], "o-", label=label, ms=3)
                if args.print:
                    print(f"{label}  {q}: " + ", ".join(f"{x:.4f}" for x in m[q]))
        ax.set_ylabel(q if q == "eta/eta0" else q + r" [$\eta_0\dot\gamma$]")
        ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=8)
    axes[-1, 0].set_xlabel("field period")
    if args.title:
        axes[0, 0].set_title(args.title)
    save(fig, args.output, "period_means.png")


if __name__ == "__main__":
    main()
