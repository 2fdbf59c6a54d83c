#!/usr/bin/python3
"""The paper's Figs. 3, 7, 8 and 12: eta(t)/eta0 (eq. 11) of several magsph runs overlaid,
against time in field periods t omega_H/2pi (omega_H from each run's config.resolved.toml).
With --periods N only the last N whole field periods of each run are drawn (the paper shows
four), shifted to start at 0 so that runs of different lengths line up in field phase.

  /usr/bin/python3 scripts/plot_eta_runs.py RUN_DIR [RUN_DIR ...] --periods 4 \\
      --labels 0.16 0.5 --output eta_runs.png"""
import argparse
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from magsph_csv import (columns, fail, field_period, in_window, read_table, save,  # noqa: E402
                        whole_periods)


def window(t, eta, period, periods):
    """Times in periods and eta of the samples in the last `periods` whole periods (all
    samples when periods is None or the run is too short), and the period the window starts at."""
    span = whole_periods(t[0], t[-1], period, periods) if periods else None
    start = span[0] if span else 0.0
    end = span[1] if span else math.inf
    pts = [((ti - start) / period, e) for ti, e in zip(t, eta) if in_window(ti, start, end, period)]
    return [p[0] for p in pts], [p[1] for p in pts], start / period


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dirs", nargs="+", metavar="RUN_DIR")
    ap.add_argument("--periods", type=int, help="show only the last N whole field periods")
    ap.add_argument("--labels", nargs="+", help="legend entries, one per run (default: the directory names)")
    ap.add_argument("--title", default="")
    ap.add_argument("--output", help="image (PNG or PDF; both are written); default eta_runs.png")
    args = ap.parse_args()
    if args.labels and len(args.labels) != len(args.run_dirs):
        fail(f"{len(args.labels)} labels for {len(args.run_dirs)} runs")
    if args.periods is not None and args.periods < 1:
        fail("--periods needs N >= 1")
    labels = args.labels or [os.path.basename(os.path.normpath(d)) for d in args.run_dirs]

    fig, ax = plt.subplots(figsize=(7, 4))
    shifted = False
    print(f"{'run':>30} {'period[T]':>10} {'from period':>11} {'<eta/eta0>':>10}  (over the samples drawn)")
    for run_dir, label in zip(args.run_dirs, labels):
        path = os.path.join(run_dir, "series.csv")
        t, eta = columns(read_table(path), path, "time", "eta_over_eta0")
        if len(t) < 2:
            fail(f"{path} has fewer than two samples")
        period = field_period(run_dir)
        x, y, first = window(t, eta, period, args.periods)
        shifted |= first > 0
        ax.plot(x, y, lw=0.9, label=label)
        print(f"{label:>30} {period:>10.5g} {first:>11.0f} {sum(y) / len(y):>10.4f}")
    ax.axhline(1.0, color="0.6", lw=0.6)
    ax.set_xlabel(r"$t\,\omega_H/2\pi - n_0$ (field periods)" if shifted
                  else r"$t\,\omega_H/2\pi$ (field periods)")
    ax.set_ylabel(r"$\eta(t)/\eta_0$")
    if args.title:
        ax.set_title(args.title)
    ax.legend(fontsize=8)
    save(fig, args.output, "eta_runs.png")


if __name__ == "__main__":
    main()
