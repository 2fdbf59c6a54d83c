#!/usr/bin/env python3
"""The viscous and pressure (structure) parts of the fluid's shear stress of several runs,
averaged over the same field phases, for cells where every plane is near a bead at some chain
orientations.

A run's stress_planes.csv (docs/OUTPUT.md) holds NaN at the samples where no plane of constant
z was clear of the walls and beads; the mean of the rest is that of some chain orientations
only, and which ones differs from run to run (a finer lattice, a shorter cut-off, clears more
planes), so two such means are not comparable. This script takes each run's samples after the
transient, sorts them into bins of the field's phase over half a period (omega_H t + phase
mod pi: a chain's state repeats every half turn), keeps the bins that hold a defined sample in
every run given, and prints for each run the mean over those bins of the pressure part, the
viscous part, their sum, and the wall's eta/eta0 at the same samples (series.csv, written at
the same steps), all in units of eta0 gamma_dot. Each bin counts once, whatever its number of
samples.

  /usr/bin/python3 scripts/stress_parts_by_phase.py RUN [RUN ...] [--transient T] [--end T]
                                                    [--periods] [--bins N]

--transient defaults to one field period of each run; --end to the last sample. With
--periods both are counted in field periods of each run, so that runs of different field
periods (a slower shear at the same gamma_dot/omega_H) are compared over the same shear strain.
"""
import argparse
import math
import os

from magsph_csv import columns, config_value, fail, field_omega, read_config, read_table


def binned(run_dir, omega, start, end, bins):
    """Per phase bin: lists of (pressure, viscous, wall eta) of the defined samples."""
    phase = float(config_value(read_config(run_dir), "magnetics.phase", run_dir, 0.0))
    planes_path = os.path.join(run_dir, "stress_planes.csv")
    series_path = os.path.join(run_dir, "series.csv")
    step, t, pressure, viscous = columns(read_table(planes_path), planes_path, "step", "time",
                                         "pressure_part", "viscous_part")
    s_step, eta = columns(read_table(series_path), series_path, "step", "eta_over_eta0")
    wall = dict(zip(s_step, eta))
    out = [[] for _ in range(bins)]
    for k, tk in enumerate(t):
        if not (start < tk <= end) or not math.isfinite(pressure[k]) or step[k] not in wall:
            continue
        b = min(int((omega * tk + phase) % math.pi / math.pi * bins), bins - 1)
        out[b].append((pressure[k], viscous[k], wall[step[k]]))
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("runs", nargs="+", help="run directories")
    p.add_argument("--transient", type=float, help="[T] discarded from the start")
    p.add_argument("--end", type=float, default=math.inf, help="[T] last time taken")
    p.add_argument("--periods", action="store_true",
                   help="--transient and --end in field periods of each run")
    p.add_argument("--bins", type=int, default=36, help="phase bins over half a period")
    args = p.parse_args()
    if args.bins < 1:
        fail("--bins must be at least 1")
    omegas, windows = {}, {}
    for run in args.runs:
        omega = field_omega(run)
        if omega is None:
            fail(f"{run}: no rotating or oscillating field (magnetics.omega)")
        omegas[run] = omega
        period = 2 * math.pi / omega
        if args.periods or args.transient is None:
            start = (1.0 if args.transient is None else args.transient) * period
        else:
            start = args.transient
        end = args.end * period if args.periods and math.isfinite(args.end) else args.end
        windows[run] = (start, end)
    data = {run: binned(run, omegas[run], *windows[run], args.bins) for run in args.runs}
    common = [b for b in range(args.bins) if all(data[run][b] for run in args.runs)]
    if not common:
        fail("no phase bin holds a defined sample in every run")
    print(f"{len(common)} of {args.bins} phase bins defined in every run")
    for run in args.runs:
        pressure, viscous, wall = (sum(sum(x[j] for x in data[run][b]) / len(data[run][b])
                                       for b in common) / len(common) for j in range(3))
        start, end = windows[run]
        print(f"{run}: pressure {pressure:.4f} viscous {viscous:.4f} sum {pressure + viscous:.4f} "
              f"wall {wall:.4f} [eta0 gamma_dot], t in ({start:g}, {end:g}]")


if __name__ == "__main__":
    main()
