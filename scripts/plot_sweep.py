#!/usr/bin/python3
"""The paper's Figs. 2, 11, 13 and 16 (and Table II) from a magsph sweep's summary.csv: the
time-averaged eta/eta0 with its error bar against a swept parameter (gamma_dot/omega_H by
default), one curve per value of a second column (the field's sense by default; with several
columns joined by commas, one curve per combination of their values; --only KEY=VALUE keeps the
rows of one value of a key). Broken chains are drawn open. --x takes a summary column, a dotted
key of the runs' config.resolved.toml, or one computed from each run's config: phi (solid
volume fraction sum 4/3 pi a^3 / (Lx Ly Lz), Fig. 13), mason (Mn = 6 pi eta0 a^2 gamma_dot /
F0, Fig. 11), chains (number of chains, Fig. 16).
--realisations combines the rows of one x (and one --by group) into the mean and the sample
standard deviation of their eta/eta0 (Table II, Fig. 16), and prints the mean's standard error
(sigma/sqrt N) beside it; --error-of-mean draws that error instead of sigma, the bar to read a
difference between two pooled means by. --martin-anderson fits the Mason-number
line eta/eta0 - 1 = c / Mn of Martin & Anderson; --phi draws the paper's eta/eta0 = 1 + Mn*/Mn,
Mn* = (1/5)(3/2)^(5/2) phi (Fig. 11; --phi auto: the runs' mean phi). Rows of runs that have
not completed (their means are those of what they have written so far) are left out unless
--unfinished asks for them, drawn with a cross over the marker (with --realisations, a pooled
point is crossed when it holds one, and the table counts them). --rigid-chain RMAX fits
the law of a rigid chain turning with the field in Stokes flow, eta/eta0 = A - s B omega_H /
gamma_dot (s = +1 co-rotating, -1 counter-rotating), to the co-rotating rows with
gamma_dot/omega_H <= RMAX, and prints and draws it for both senses (docs/REPRODUCTION.md).

  /usr/bin/python3 scripts/plot_sweep.py SWEEP_DIR                     # Fig. 2
  /usr/bin/python3 scripts/plot_sweep.py SWEEP_DIR --rigid-chain 1     # Fig. 2 with the law
  /usr/bin/python3 scripts/plot_sweep.py CO_DIR COUNTER_DIR            # two sweeps in one figure
  /usr/bin/python3 scripts/plot_sweep.py SWEEP_DIR --x mason --log --martin-anderson --phi auto
  /usr/bin/python3 scripts/plot_sweep.py SWEEP_DIR --x phi             # Fig. 13
  /usr/bin/python3 scripts/plot_sweep.py SWEEP_DIR --x chains --realisations   # Fig. 16"""
import argparse
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from magsph_csv import config_value, fail, read_config, read_table, save  # noqa: E402

COMPUTED = ("phi", "mason", "chains")
SENSE_SIGN = {"co": 1, "counter": -1}  # s of the rigid-chain law A - s B / ratio
XLABELS = {"magnetics.groups.ratio": r"$\dot\gamma/\omega_H$", "phi": r"$\phi$",
           "mason": "Mn", "chains": r"$N_{chains}$"}
MN_STAR = 0.2 * 1.5 ** 2.5  # Mn* / phi (Martin & Anderson 1996, eqs. 13-14)


def number(v):
    """A summary field as a float; nan when empty or not a number."""
    try:
        return float(v)
    except (TypeError, ValueError):
        return math.nan


def from_config(run_dir, key):
    """--x of one run, from its config.resolved.toml: phi, mason, chains or a dotted key."""
    c = read_config(run_dir)
    beads = c.get("beads", {}).get("bead", [])
    if key == "phi":
        volume = math.prod(float(config_value(c, f"box.{k}", run_dir)) for k in ("lx", "ly", "lz"))
        return sum(4 / 3 * math.pi * float(b.get("radius", 1.0)) ** 3 for b in beads) / volume
    if key == "mason":
        if not beads:
            fail(f"{run_dir}: no beads, no Mason number")
        f0 = float(config_value(c, "magnetics.f0", run_dir))
        if f0 <= 0:
            fail(f"{run_dir}: magnetics.f0 = {f0}: no Mason number")
        eta0, gd = (float(config_value(c, k, run_dir)) for k in ("fluid.eta0", "flow.shear_rate"))
        return 6 * math.pi * eta0 * float(beads[0].get("radius", 1.0)) ** 2 * gd / f0
    if key == "chains":
        return float(len({b["chain"] for b in beads if "chain" in b}))
    value = c
    for part in key.split("."):
        if not isinstance(value, dict) or part not in value:
            fail(f"--x {key}: no such column in summary.csv, nor key in {run_dir}/config.resolved.toml")
        value = value[part]
    value = number(value)
    if math.isnan(value):
        fail(f"{run_dir}: {key} is not a number")
    return value


def config_group(run_dir, key):
    """--by of one run whose summary has no such column (the key was not swept): its value in
    the run's config.resolved.toml, as text; None without the file or the key."""
    if key == "none" or not os.path.exists(os.path.join(run_dir, "config.resolved.toml")):
        return None
    value = config_value(read_config(run_dir), key, run_dir, default=None)
    return None if value is None else group_text(value)


def group_text(value):
    """A --by value as the legend shows it: floats to four significant digits (0.3333, not
    0.3333333333333333), so that a summary's column and a config's value read alike."""
    return f"{value:.4g}" if isinstance(value, float) else str(value)


def group_order(group):
    """Curves in numeric order where the groups are numbers, else in text order; a group of
    several keys ("5.212e+04, counter") by each part in turn."""
    def part_order(part):
        value = number(part)
        return (0, value, "") if not math.isnan(value) else (1, 0.0, part)
    return tuple(part_order(part) for part in str(group).split(", "))


def group_of(s, k, run_dir, keys):
    """The --by group of row k: each key's value from the summary's column or, for keys the
    sweep did not vary, the run's config, joined by ", " (those with no value left out); None
    when no key has one."""
    parts = [group_text(s[key][k]) if key in s else config_group(run_dir, key) for key in keys]
    parts = [part for part in parts if part is not None]
    return ", ".join(parts) if parts else None


def kept(have, want):
    """--only: whether a row's value of a key (as group_of gives it) is the one asked for,
    numbers to four significant digits as the legend shows them."""
    if have is None:
        return False
    a, b = number(have), number(want)
    if not math.isnan(a) and not math.isnan(b):
        return group_text(a) == group_text(b)
    return have == want


def only_pair(text):
    """--only KEY=VALUE as (KEY, VALUE)."""
    key, eq, value = text.partition("=")
    if not eq or not key or not value:
        raise argparse.ArgumentTypeError(f"{text!r}: expected KEY=VALUE")
    return key, value


def rows_of(sweep_dir, s, args):
    """(x, group, eta, error, broken, run directory, finished) of every row of one sweep with an
    average, x and group from the summary's columns or, for keys the sweep did not vary, the
    run's config; rows of unfinished runs only with --unfinished (a summary without a status
    column counts every row as finished), and of those only the rows that --only keeps. Also
    returns how many unfinished rows (of those --only keeps) were left out."""
    out, left_out = [], 0
    for k, name in enumerate(s["name"]):
        eta = number(s["eta_over_eta0_mean"][k])
        if math.isnan(eta):
            continue
        run_dir = os.path.join(sweep_dir, name)
        if not all(kept(group_of(s, k, run_dir, [key]), value) for key, value in args.only):
            continue
        finished = "status" not in s or s["status"][k] == "completed"
        if not finished and not args.unfinished:
            left_out += 1
            continue
        x = number(s[args.x][k]) if args.x in s else from_config(run_dir, args.x)
        if math.isnan(x):
            fail(f"{sweep_dir}/summary.csv: {args.x} of {name} is not a number")
        group = group_of(s, k, run_dir, args.by.split(","))
        out.append((x, group, eta, number(s["eta_over_eta0_error"][k]),
                    int(number(s["broken"][k]) == 1), run_dir, finished))
    return out, left_out


def realisations(points):
    """One (x, mean, sample std, n, broken count, unfinished count) per x of points
    (x, eta, broken, finished)."""
    out = []
    for x in sorted(set(p[0] for p in points)):
        at_x = [p for p in points if p[0] == x]
        n = len(at_x)
        mean = sum(p[1] for p in at_x) / n
        std = math.sqrt(sum((p[1] - mean) ** 2 for p in at_x) / (n - 1)) if n > 1 else math.nan
        out.append((x, mean, std, n, sum(p[2] for p in at_x), sum(not p[3] for p in at_x)))
    return out


def draw_points(ax, x, y, e, broken, g, unfinished=()):
    """Error bars, with the broken ones open and the unfinished ones crossed."""
    line = ax.errorbar(x, y, yerr=e, marker="o", ms=4, capsize=3, lw=1, label=g)
    ox = [xi for xi, b in zip(x, broken) if b]
    if ox:
        ax.plot(ox, [yi for yi, b in zip(y, broken) if b], "o", ms=8, mfc="white",
                color=line[0].get_color(), label=f"{g}: chain broke" if g else "chain broke")
    ux = [xi for xi, u in zip(x, unfinished) if u]
    if ux:
        ax.plot(ux, [yi for yi, u in zip(y, unfinished) if u], "x", ms=9,
                color=line[0].get_color(), label=f"{g}: not finished" if g else "not finished")


def martin_anderson(ax, x, y, g):
    """The fitted line 1 + c/x through the points with eta/eta0 > 1 (log-log mean of c)."""
    pts = [(xi, yi - 1) for xi, yi in zip(x, y) if yi > 1 and xi > 0]
    if len(pts) >= 2:
        c = math.exp(sum(math.log(yi * xi) for xi, yi in pts) / len(pts))
        xs = sorted(xi for xi, _ in pts)
        ax.plot(xs, [1 + c / xi for xi in xs], "k--", lw=0.8, label=rf"{g or ''} fit: $1 + {c:.3g}/Mn$")
        print(f"{g or ''} fit: eta/eta0 = 1 + {c:.4g} / x")


def rigid_chain(ax, rows, rmax):
    """Fits eta/eta0 = A - s B / r (r = gamma_dot/omega_H, s = +1 co, -1 counter) by least
    squares in 1/r to the co-rotating rows with r <= rmax; prints every row against the law and
    draws the law for each sense present. The wall stress of a rigid chain turning at the
    field's rate is linear in gamma_dot and omega_H, so its time average is
    eta0 gamma_dot (A - s B omega_H / gamma_dot) while the chain stays rigid and synchronous."""
    fit = [(1 / r[0], r[2]) for r in rows if r[1] == "co" and 0 < r[0] <= rmax]
    if len(set(u for u, _ in fit)) < 2:
        fail(f"--rigid-chain {rmax}: needs co-rotating rows at two or more ratios <= {rmax}")
    n = len(fit)
    mu, me = sum(u for u, _ in fit) / n, sum(e for _, e in fit) / n
    b = -sum((u - mu) * (e - me) for u, e in fit) / sum((u - mu) ** 2 for u, _ in fit)
    a = me + b * mu
    print(f"rigid chain, fitted to {n} co-rotating rows with ratio <= {rmax:g}: "
          f"eta/eta0 = {a:.4f} -+ {b:.4f} / ratio")
    print(f"{'ratio':>8} {'sense':>8} {'eta/eta0':>9} {'law':>9} {'difference':>10}")
    for x, g, eta, *_ in sorted(rows, key=lambda r: (str(r[1]), r[0])):
        if g in SENSE_SIGN and x > 0:
            law = a - SENSE_SIGN[g] * b / x
            print(f"{x:>8.4g} {g:>8} {eta:>9.4f} {law:>9.4f} {eta - law:>+10.4f}")
    xs_all = [r[0] for r in rows if r[0] > 0]
    lo, hi = min(xs_all), max(xs_all)
    xs = [lo * (hi / lo) ** (i / 99) for i in range(100)]
    for g, style in (("co", "k-"), ("counter", "k:")):
        if any(r[1] == g for r in rows):
            sign = SENSE_SIGN[g]
            ax.plot(xs, [a - sign * b / x for x in xs], style, lw=0.7,
                    label=rf"rigid chain, {g}: ${a:.3f} {'-' if sign > 0 else '+'} {b:.3f}\,\omega_H/\dot\gamma$")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("sweep_dir", nargs="+",
                    help="sweep directories (each holds summary.csv); their rows are drawn together")
    ap.add_argument("--x", default="magnetics.groups.ratio",
                    help="abscissa: a column, phi, mason, chains, or a dotted config key")
    ap.add_argument("--by", default="magnetics.sense",
                    help="column that separates the curves, numbers to four digits in numeric "
                    "order; several joined by commas, field_period,magnetics.sense (a name that "
                    "is no column: one curve)")
    ap.add_argument("--only", type=only_pair, action="append", default=[], metavar="KEY=VALUE",
                    help="draw only the rows whose KEY (a column or config key) is VALUE; "
                    "repeatable: magnetics.sense=co")
    ap.add_argument("--xlabel", help="abscissa label (default: from --x)")
    ap.add_argument("--log", action="store_true", help="log-log axes")
    ap.add_argument("--realisations", action="store_true",
                    help="mean and sample standard deviation over the rows of one x")
    ap.add_argument("--error-of-mean", action="store_true",
                    help="with --realisations, draw the mean's standard error sigma/sqrt(N) "
                    "(default: sigma)")
    ap.add_argument("--martin-anderson", action="store_true", help="fit eta/eta0 - 1 = c / x")
    ap.add_argument("--phi", help="draw eta/eta0 = 1 + Mn*/x with Mn* = (1/5)(3/2)^(5/2) PHI "
                    "('auto': the runs' mean phi)")
    ap.add_argument("--rigid-chain", type=float, metavar="RMAX",
                    help="fit eta/eta0 = A - s B/ratio to the co-rotating rows with ratio <= RMAX "
                    "and draw it for both senses (needs --by magnetics.sense)")
    ap.add_argument("--unfinished", action="store_true",
                    help="draw the rows of runs not completed too (their means so far), crossed")
    ap.add_argument("--output", help="image (PNG or PDF; both are written); default "
                    "sweep.png in the first SWEEP_DIR")
    args = ap.parse_args()

    if args.error_of_mean and not args.realisations:
        fail("--error-of-mean: needs --realisations (a single run's error is its own)")
    if args.phi and args.phi != "auto" and not number(args.phi) > 0:
        fail(f"--phi {args.phi}: needs a positive volume fraction or 'auto'")
    rows, left_out = [], 0
    for sweep_dir in args.sweep_dir:
        path = os.path.join(sweep_dir, "summary.csv")
        s = read_table(path)
        for col in ("name", "eta_over_eta0_mean", "eta_over_eta0_error", "broken"):
            if col not in s:
                fail(f"{path} has no column {col!r}")
        sweep_rows, n = rows_of(sweep_dir, s, args)
        rows += sweep_rows
        left_out += n
    if left_out:
        print(f"note: {left_out} row(s) of runs not completed left out (--unfinished draws them)")
    if not rows and args.only:
        fail(f"no row of {', '.join(args.sweep_dir)} with an eta/eta0 average has "
             + " and ".join(f"{k} = {v}" for k, v in args.only))
    if not rows:
        fail(f"no row of {', '.join(args.sweep_dir)} has an eta/eta0 average of a completed run yet"
             + (" (--unfinished: of the runs so far)" if left_out else ""))
    groups = sorted(set(r[1] for r in rows), key=group_order)
    fig, ax = plt.subplots(figsize=(6, 4))
    by = args.by if groups != [None] else ""
    w = max(10, len(by))
    if args.realisations:
        print(f"{args.x:>24} {by:>{w}} {'N':>3} {'eta/eta0':>9} {'sigma_eta':>9} {'error':>7} broken"
              + (" unfinished" if args.unfinished else ""))
    else:
        print(f"{args.x:>24} {by:>{w}} {'eta/eta0':>9} {'error':>7} broken"
              + (" finished" if args.unfinished else ""))
    all_x = []
    for g in groups:
        pts = sorted((r[0], r[2], r[3], r[4], r[6]) for r in rows if r[1] == g)
        if args.realisations:
            table = realisations([(p[0], p[1], p[3], p[4]) for p in pts])
            for x, mean, std, n, nb, nu in table:
                sd = f"{std:.4f}" if n > 1 else "-"
                se = f"{std / math.sqrt(n):.4f}" if n > 1 else "-"
                print(f"{x:>24.6g} {g or '':>{w}} {n:>3} {mean:>9.4f} {sd:>9} {se:>7} {nb:>6}"
                      + (f" {nu:>10}" if args.unfinished else ""))
            x, y = [t[0] for t in table], [t[1] for t in table]
            e = [(t[2] / math.sqrt(t[3]) if args.error_of_mean else t[2]) if t[3] > 1 else 0.0
                 for t in table]
            broken = [t[4] > 0 for t in table]
            unfinished = [t[5] > 0 for t in table]
        else:
            for p in pts:
                print(f"{p[0]:>24.6g} {g or '':>{w}} {p[1]:>9.4f} {p[2]:>7.4f} {p[3]}"
                      + (f" {'yes' if p[4] else 'no':>13}" if args.unfinished else ""))
            x, y, e, broken, finished = ([p[i] for p in pts] for i in range(5))
            e = [0.0 if math.isnan(v) else v for v in e]
            unfinished = [not f for f in finished]
        draw_points(ax, x, y, e, broken, g, unfinished)
        all_x += x
        if args.martin_anderson:
            martin_anderson(ax, x, y, g)
    if args.phi:
        phis = [from_config(r[5], "phi") for r in rows]
        phi = sum(phis) / len(phis) if args.phi == "auto" else number(args.phi)
        if args.phi == "auto" and max(phis) - min(phis) > 1e-3 * phi:
            print(f"note: the runs' phi ranges over [{min(phis):.4g}, {max(phis):.4g}]; using the mean")
        if not any(v > 0 for v in all_x):
            fail("--phi: the line 1 + Mn*/x needs positive x")
        lo, hi = min(v for v in all_x if v > 0), max(all_x)
        xs = [lo * (hi / lo) ** (i / 99) for i in range(100)]
        ax.plot(xs, [1 + MN_STAR * phi / v for v in xs], "k-", lw=0.8,
                label=rf"$1 + Mn^*/Mn$, $Mn^* = {MN_STAR * phi:.3g}$")
        print(f"Martin & Anderson: phi = {phi:.4g}, Mn* = {MN_STAR * phi:.4g}")
    if args.rigid_chain is not None:
        rigid_chain(ax, rows, args.rigid_chain)
    ax.axhline(1.0, color="0.6", lw=0.6)
    if args.log:
        ax.set_xscale("log")
        ax.set_yscale("log")
    ax.set_xlabel(args.xlabel or XLABELS.get(args.x, args.x))
    ax.set_ylabel(r"$\langle\eta\rangle/\eta_0$")
    if groups != [None] or args.martin_anderson or args.phi or args.rigid_chain is not None:
        ax.legend(fontsize=8, title=by or None, title_fontsize=8)
    save(fig, args.output, os.path.join(args.sweep_dir[0], "sweep.png"))


if __name__ == "__main__":
    main()
