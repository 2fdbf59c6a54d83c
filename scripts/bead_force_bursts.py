#!/usr/bin/env python3
"""Episodes in which the force on the beads jumps far above its run's usual level, from each
run's beads.csv: the signature of fluid particles caught between beads at contact, whose
explicit viscous step is unstable there (docs/VALIDATION.md, "Close-range interactions",
the open item of fluid particles trapped at a contact).

A sample is a burst when some bead's |F| exceeds --factor (default 4) times the 99th
percentile of |F| over the run's samples of bead 0; bursts less than --gap (default 20) time
units apart make one episode. For each run the script prints the number of samples, the
median and the largest |F| outside the episodes, the number of burst samples and of
episodes, and each episode's time span, burst samples and largest |F|.

  /usr/bin/python3 scripts/bead_force_bursts.py RUN [RUN ...] [--factor F] [--gap T]
"""
import argparse
import math
import os

from magsph_csv import columns, fail, read_table


def percentile(values, q):
    """The q-quantile (0..1) of values by linear interpolation between order statistics."""
    s = sorted(values)
    if not s:
        return math.nan
    pos = q * (len(s) - 1)
    lo = int(math.floor(pos))
    hi = min(lo + 1, len(s) - 1)
    return s[lo] + (s[hi] - s[lo]) * (pos - lo)


def episodes(run_dir, factor, gap):
    """(samples, median |F|, largest |F| outside the episodes, burst samples, episodes) of a
    run, each episode [start, end, largest |F|, burst samples]."""
    path = os.path.join(run_dir, "beads.csv")
    t, body, fx, fy, fz = columns(read_table(path), path, "time", "body", "fx", "fy", "fz")
    if not t:
        fail(f"{path} has no samples")
    force = [math.sqrt(a * a + b * b + c * c) for a, b, c in zip(fx, fy, fz)]
    level = percentile([f for f, b in zip(force, body) if b == 0], 0.99)
    largest = {}
    for ti, f in zip(t, force):
        largest[ti] = max(largest.get(ti, 0.0), f)
    times = sorted(largest)
    found = []
    for ti in times:
        if largest[ti] <= factor * level:
            continue
        if found and ti - found[-1][1] <= gap:
            found[-1][1] = ti
            found[-1][2] = max(found[-1][2], largest[ti])
            found[-1][3] += 1
        else:
            found.append([ti, ti, largest[ti], 1])
    inside = lambda ti: any(e[0] - gap <= ti <= e[1] + gap for e in found)
    quiet = [largest[ti] for ti in times if not inside(ti)]
    bursts = sum(1 for ti in times if largest[ti] > factor * level)
    return len(times), percentile(force, 0.5), max(quiet, default=math.nan), bursts, found


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dirs", nargs="+", metavar="RUN")
    ap.add_argument("--factor", type=float, default=4.0,
                    help="a burst: |F| above this times the run's 99th percentile (default 4)")
    ap.add_argument("--gap", type=float, default=20.0,
                    help="bursts closer than this [T] are one episode (default 20)")
    args = ap.parse_args()
    if args.factor <= 1.0 or args.gap < 0.0:
        fail("--factor needs F > 1 and --gap T >= 0")
    for run in args.run_dirs:
        n, median, quiet, bursts, found = episodes(run, args.factor, args.gap)
        print(f"{run}: {n} samples, |F| median {median:.4g}, largest outside the episodes "
              f"{quiet:.4g}; {bursts} burst samples in {len(found)} episodes")
        for start, end, peak, count in found:
            print(f"  t = {start:.6g} .. {end:.6g} [T]: {count} burst samples, largest |F| "
                  f"{peak:.4g}")


if __name__ == "__main__":
    main()
