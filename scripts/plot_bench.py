#!/usr/bin/python3
"""Plot the Google Benchmark JSON of magsph_benchmarks: particle-steps per second
(items_per_second) of each case against the particle count, one line per thread count.

Make the input with
  build/release/bench/magsph_benchmarks --benchmark_out=bench.json --benchmark_out_format=json
and plot it with
  scripts/plot_bench.py bench.json -o bench        # writes bench.png and bench.pdf

With --benchmark_repetitions the median aggregate of each case is plotted. Every case,
the bead stages (no particle argument) included, is also printed as a table."""
import argparse
import json
import math
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

CASE_ORDER = ["BM_NeighbourBuild", "BM_DensityPass", "BM_DensityCellLoop", "BM_ForcePass",
              "BM_ForcePassWithRate", "BM_FullStep", "BM_FullStepContinuity"]
# items_per_second is particles x iterations per second: one iteration is a list build or a
# pass for the pass cases and a time step for the full-step cases.
Y_LABELS = {"BM_NeighbourBuild": "particles per second (list builds)",
            "BM_DensityPass": "particles per second (density passes)",
            "BM_DensityCellLoop": "particles per second (cell-loop density passes)",
            "BM_ForcePass": "particles per second (force passes)",
            "BM_ForcePassWithRate": "particles per second (force passes with dd/dt)",
            "BM_FullStep": "particle-steps per second",
            "BM_FullStepContinuity": "particle-steps per second (density by continuity)"}


def parse_name(run_name):
    """BM_Case/particles/threads[/real_time] -> (case, requested particles, threads)."""
    parts = run_name.split("/")
    case = parts[0]
    try:
        return case, int(parts[1]), int(parts[2])
    except (IndexError, ValueError):
        return case, None, None


def load_points(path):
    """{case: {threads: [(particles, items_per_second), ...]}} from one JSON file."""
    with open(path) as f:
        doc = json.load(f)
    runs = [b for b in doc.get("benchmarks", []) if not b.get("error_occurred")]
    medians = {b["run_name"] for b in runs
               if b.get("run_type") == "aggregate" and b.get("aggregate_name") == "median"}
    samples = defaultdict(list)  # run_name -> [(particles, rate, threads)]
    for b in runs:
        run_name = b.get("run_name", b["name"])
        if "items_per_second" not in b:
            continue
        if run_name in medians:
            if b.get("aggregate_name") != "median":
                continue
        elif b.get("run_type") == "aggregate":
            continue
        _, n_req, t_req = parse_name(run_name)
        particles = b.get("particles", n_req)
        threads = int(b.get("threads", t_req or 1))
        if particles is None:
            continue
        samples[run_name].append((float(particles), float(b["items_per_second"]), threads))

    points = defaultdict(lambda: defaultdict(list))
    for run_name, values in samples.items():
        case = parse_name(run_name)[0]
        particles = values[0][0]
        rate = sum(v[1] for v in values) / len(values)
        points[case][values[0][2]].append((particles, rate))
    return doc.get("context", {}), points


def case_label(case):
    return case[3:] if case.startswith("BM_") else case


def plot(context, points, title):
    cases = [c for c in CASE_ORDER if c in points] + sorted(c for c in points
                                                            if c not in CASE_ORDER)
    cols = min(2, len(cases))
    rows = math.ceil(len(cases) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(5.5 * cols, 4.0 * rows), squeeze=False)
    for ax, case in zip(axes.flat, cases):
        for threads in sorted(points[case]):
            xy = sorted(points[case][threads])
            ax.plot([p[0] for p in xy], [p[1] for p in xy], marker="o",
                    label=f"{threads} thread{'s' if threads != 1 else ''}")
        ax.set_xscale("log")
        ax.set_ylim(bottom=0.0)  # linear from zero: thread speed-ups read as ratios
        ax.ticklabel_format(axis="y", style="sci", scilimits=(0, 0))
        ax.set_title(case_label(case))
        ax.set_xlabel("particles")
        ax.set_ylabel(Y_LABELS.get(case, "particles per second"))
        ax.grid(True, which="both", lw=0.4, alpha=0.5)
        ax.legend()
    for ax in list(axes.flat)[len(cases):]:
        ax.set_visible(False)
    host = context.get("host_name", "")
    cpus = context.get("num_cpus")
    date = context.get("date", "")
    info = ", ".join(s for s in [host, f"{cpus} CPUs" if cpus else "", date] if s)
    fig.suptitle(title + (f"\n{info}" if info else ""), fontsize=10)
    fig.tight_layout()
    return fig


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("json", help="output of magsph_benchmarks --benchmark_out_format=json")
    ap.add_argument("-o", "--output",
                    help="output path without extension; .png and .pdf are written "
                         "(default: the JSON path without its extension)")
    ap.add_argument("--title", default="magsph SPH fluid core", help="figure title")
    ap.add_argument("--dpi", type=int, default=150, help="resolution of the PNG")
    args = ap.parse_args()

    try:
        context, points = load_points(args.json)
    except (OSError, ValueError, KeyError) as e:
        sys.exit(f"plot_bench: cannot read {args.json}: {e}")
    if not points:
        sys.exit(f"plot_bench: no benchmark with items_per_second in {args.json}")

    with open(args.json) as f:
        for b in json.load(f).get("benchmarks", []):
            if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
                continue
            rate = b.get("items_per_second")
            print(f"{b['name']:44s} {b.get('real_time', 0):12.4g} {b.get('time_unit', '')}"
                  + (f"  {rate:10.4g} items/s" if rate else ""))
    base = args.output or os.path.splitext(args.json)[0]
    fig = plot(context, points, args.title)
    for ext in ("png", "pdf"):
        fig.savefig(f"{base}.{ext}", dpi=args.dpi)
        print(f"plot_bench: wrote {base}.{ext}")


if __name__ == "__main__":
    main()
