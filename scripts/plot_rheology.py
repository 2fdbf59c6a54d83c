#!/usr/bin/python3
"""The paper's Figs. 2-3, 5 and 9 from one magsph run with a chain in a rotating field:
eta(t)/eta0 (eq. 11) with its average over whole field periods after the transient (over
whole half periods when fewer than two periods fit, as magsph sweep's summary does), and the
chain angle theta(t) against the field angle, over time in field periods. --periods N draws
only the last N whole field periods. --mark-orientations marks (black dots, numbered) the
instants where chain 0 is vertical (theta = pi/2 mod pi) or horizontal (theta = 0 mod pi), as
in Figs. 5 and 9, and prints them with the nearest snapshot, for plot_profiles.py. With the
run's stress_planes.csv the viscous and pressure parts of the fluid's shear stress are drawn
beside eta(t)/eta0 and averaged over the same periods when every sample there is defined (the
pressure part is the SPH structure stress, docs/MODEL.md "What the wall force holds").

  /usr/bin/python3 scripts/plot_rheology.py RUN_DIR --periods 1 --mark-orientations \
      --output RUN_DIR/eta_marks.png"""
import argparse
import glob
import math
import os
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from magsph_csv import (columns, fail, field_omega, in_window, read_table, save,  # noqa: E402
                        whole_periods)


def period_average(t, eta, period, transient):
    """Mean of eta over the whole periods after the transient, counted back from the end, and
    the standard error of the period means, as magsph sweep's summary computes it: with fewer
    than two whole periods, over whole half periods (the forcing repeats every half period);
    None with fewer than two of those. Returns (mean, error, window start, "periods" or "half
    periods")."""
    for block, word in ((period, "periods"), (period / 2, "half periods")):
        n = int((t[-1] - t[0] - transient) // block)
        if n >= 2:
            break
    else:
        return None
    start = t[-1] - n * block
    blocks = []
    for k in range(n):
        lo, hi = start + k * block, start + (k + 1) * block
        vals = [e for ti, e in zip(t, eta) if lo < ti <= hi]
        blocks.append(sum(vals) / len(vals))
    window = [e for ti, e in zip(t, eta) if ti > start]
    mean = sum(window) / len(window)
    bm = sum(blocks) / n
    err = math.sqrt(sum((b - bm) ** 2 for b in blocks) / (n - 1) / n)
    return mean, err, start, word


def orientation_instants(tc, theta, period):
    """(time, "vertical"|"horizontal") where theta crosses a multiple of pi/2, interpolated
    between samples; repeated crossings of one level within period/20 (jitter) count once."""
    th = np.unwrap(np.asarray(theta), period=np.pi)
    tc = np.asarray(tc)
    k = np.floor(th / (np.pi / 2))
    found = []
    for i in np.nonzero(k[1:] != k[:-1])[0]:
        lo, hi = sorted((k[i], k[i + 1]))
        for level in np.arange(lo + 1, hi + 1):
            target = level * np.pi / 2
            ti = tc[i] + (target - th[i]) / (th[i + 1] - th[i]) * (tc[i + 1] - tc[i])
            if found and found[-1][2] == level and ti - found[-1][0] < (period or np.inf) / 20:
                continue
            found.append((ti, "vertical" if int(level) % 2 else "horizontal", level))
    return [(ti, kind) for ti, kind, _ in found]


def nearest_snapshot(run_dir, series, t):
    """The snapshot nearest to time t and its time (steps from the series' step and time), or ""."""
    files = glob.glob(os.path.join(run_dir, "snapshots", "snap_*.h5"))
    if not files or "step" not in series:
        return ""
    step = np.interp(t, series["time"], series["step"])
    steps = {int(m.group(1)): f for f in files if (m := re.search(r"snap_(\d+)\.h5$", f))}
    if not steps:
        return ""
    best = min(steps, key=lambda s: abs(s - step))
    t_snap = float(np.interp(best, series["step"], series["time"]))
    return f"{os.path.relpath(steps[best], run_dir)} (t = {t_snap:.6g})"


def mark_orientations(ax, run_dir, series, chains, t, eta, span, period, scale):
    """Numbered black dots on the eta curve where chain 0 is vertical or horizontal."""
    tc, theta, ids = columns(chains, os.path.join(run_dir, "chains.csv"), "time", "theta", "chain")
    rows = [k for k, c in enumerate(ids) if int(c) == 0]
    if len(rows) < 2:
        fail(f"{run_dir}/chains.csv has fewer than two samples of chain 0")
    marks = [(ti, kind) for ti, kind in orientation_instants([tc[k] for k in rows],
                                                            [theta[k] for k in rows], period)
             if span[0] <= ti <= span[1] and t[0] <= ti <= t[-1]]
    print(f"{'#':>3} {'time[T]':>12} {'t/P':>8} {'chain 0':>10} {'eta/eta0':>9}  nearest snapshot")
    for n, (ti, kind) in enumerate(marks, 1):
        e = float(np.interp(ti, t, eta))
        ax.plot(ti / scale, e, "o", color="k", ms=5, zorder=5)
        ax.annotate(str(n), (ti / scale, e), textcoords="offset points", xytext=(4, 5), fontsize=8)
        tp = f"{ti / period:8.3f}" if period else f"{'':8}"
        print(f"{n:>3} {ti:>12.6g} {tp} {kind:>10} {e:>9.4f}  {nearest_snapshot(run_dir, series, ti)}")
    if not marks:
        print("no vertical or horizontal instant of chain 0 in the plotted window")


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("run_dir")
    ap.add_argument("--output", help="image (PNG or PDF; both are written); default RUN_DIR/rheology.png")
    ap.add_argument("--transient", type=float, help="[T] discarded before averaging; default one period")
    ap.add_argument("--label", default="", help="title")
    ap.add_argument("--periods", type=int, help="draw only the last N whole field periods")
    ap.add_argument("--mark-orientations", action="store_true",
                    help="mark and print where chain 0 is vertical or horizontal")
    args = ap.parse_args()

    path = os.path.join(args.run_dir, "series.csv")
    series = read_table(path)
    t, eta = columns(series, path, "time", "eta_over_eta0")
    if len(t) < 2:
        fail(f"{path} has fewer than two samples")
    omega = field_omega(args.run_dir)
    period = 2 * math.pi / omega if omega else None
    scale = period or 1.0
    chains_path = os.path.join(args.run_dir, "chains.csv")
    chains = read_table(chains_path) if os.path.exists(chains_path) else None
    if chains:
        columns(chains, chains_path, "time", "chain", "theta", "field_angle")
    if args.mark_orientations and not chains:
        fail(f"--mark-orientations needs {chains_path}")
    if args.periods is not None and not period:
        fail("--periods needs a rotating or oscillating field (magnetics.omega)")
    span = (-math.inf, math.inf)
    if args.periods:
        span = (whole_periods(t[0], t[-1], period, args.periods) or span)[:2]
    shown = [k for k, ti in enumerate(t) if in_window(ti, *span, scale)]

    fig, axes = plt.subplots(2 if chains else 1, 1, figsize=(7, 6 if chains else 3.5), sharex=True,
                             squeeze=False)
    ax = axes[0][0]
    ax.plot([t[k] / scale for k in shown], [eta[k] for k in shown], lw=0.8, label=r"$\eta(t)/\eta_0$")
    ax.axhline(1.0, color="0.6", lw=0.6)
    if period:
        avg = period_average(t, eta, period, args.transient if args.transient is not None else period)
        if avg:
            mean, err, start, blocks = avg
            ax.axhline(mean, color="C3", lw=1.0, ls="--",
                       label=rf"mean over {blocks}: {mean:.3f} $\pm$ {err:.3f}")
            if start >= span[0]:
                ax.axvline(start / scale, color="0.7", lw=0.6, ls=":")
            print(f"eta/eta0 = {mean:.4f} +- {err:.4f} (whole {blocks} after t = {start:.1f})")
    planes_path = os.path.join(args.run_dir, "stress_planes.csv")
    if os.path.exists(planes_path):
        planes = read_table(planes_path)
        tp, pressure, viscous = columns(planes, planes_path, "time", "pressure_part", "viscous_part")
        kept = [k for k, ti in enumerate(tp) if in_window(ti, *span, scale)]
        for part, name, colour in ((viscous, "viscous part", "C2"), (pressure, "pressure part", "C1")):
            # NaN (every plane near a bead) breaks the line rather than bridging the gap.
            ax.plot([tp[k] / scale for k in kept], [part[k] for k in kept], lw=0.6, color=colour,
                    label=f"fluid stress, {name}")
        if period:
            transient = args.transient if args.transient is not None else period
            visc = period_average(tp, viscous, period, transient)
            if visc:
                start = visc[2]
                blocked = sum(1 for ti, p in zip(tp, pressure) if ti > start and not math.isfinite(p))
                if blocked:
                    print(f"stress parts: not averaged: every plane was near a bead at {blocked} "
                          f"samples of the window, and the rest are those of some chain "
                          f"orientations only (a taller cell, or scripts/stress_planes.py)")
                else:
                    pres = period_average(tp, pressure, period, transient)
                    print(f"stress parts: viscous {visc[0]:.4f} +- {visc[1]:.4f}, pressure "
                          f"{pres[0]:.4f} +- {pres[1]:.4f} [eta0 gamma_dot] (whole {visc[3]} "
                          f"after t = {start:.1f})")
    if args.mark_orientations:
        mark_orientations(ax, args.run_dir, series, chains, t, eta, span, period, scale)
    ax.set_ylabel(r"$\eta/\eta_0$")
    ax.legend(fontsize=8)
    if args.label:
        ax.set_title(args.label)
    if chains:
        ax2 = axes[1][0]
        ids = sorted(set(int(c) for c in chains["chain"]))
        for cid in ids:
            rows = [k for k, c in enumerate(chains["chain"]) if int(c) == cid
                    and in_window(chains["time"][k], *span, scale)]
            tc = [chains["time"][k] / scale for k in rows]
            ax2.plot(tc, [chains["theta"][k] for k in rows], lw=0.8, label=f"chain {cid}: θ")
            if cid == ids[0]:
                ax2.plot(tc, [chains["field_angle"][k] for k in rows], lw=0.6, color="0.5",
                         ls="--", label="field angle")
        ax2.set_ylabel(r"$\theta$ [rad]")
        ax2.legend(fontsize=8)
    axes[-1][0].set_xlabel(r"$t\,\omega_H/2\pi$ (field periods)" if period else "t [T]")
    save(fig, args.output, os.path.join(args.run_dir, "rheology.png"))


if __name__ == "__main__":
    main()
