#!/usr/bin/python3
"""The plot scripts on fabricated run and sweep directories whose answers are known: a period
average of eta(t) = 0.9 + 0.3 cos(2 omega t) over whole field periods is 0.9, a volume
fraction of 3 unit beads in a 10 x 5 x 10 box is 4 pi / 500, a Mason number is
6 pi eta0 a^2 gamma_dot / F0, realisations combine into their mean and sample standard
deviation, and the rigid-chain law A - s B / ratio fitted to exact co-rotating points returns
their A and B and predicts the counter-rotating ones, and the shear moment of a lattice at rest
is 0.8822 at every fluid particle (solvent_moment.py), a checkerboard on a linear shear is the
only velocity noise that velocity_noise.py sees, and stress parts averaged over the field
phases that two runs both define are those phases' mean (stress_parts_by_phase.py), and a stress
profile's planes averaged over the last field period give each plane's parts
(plot_stress_profile.py), and two bursts of a bead's force are found as two episodes
(bead_force_bursts.py). Run by
ctest (label unit); exits non-zero on the first failure."""
import math
import os
import subprocess
import sys
import tempfile

SCRIPTS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts")
OMEGA, SHEAR, F0, ETA0 = 0.004, 0.002, 4.0, 0.5


def write_run(d, ly=5.0, chains=1, mean=0.9, omega=OMEGA, cz=5.0):
    os.makedirs(d)
    beads = "".join(f"\n[[beads.bead]]\ncenter = [{3.0 + 2.004 * b}, {ly / 2}, {3.0 + 3 * c}]\n"
                    f"radius = 1.0\nchain = {c}\n" for c in range(chains) for b in range(3))
    with open(os.path.join(d, "config.resolved.toml"), "w") as f:
        f.write(f"[box]\nkind = \"walls\"\nlx = 10.0\nly = {ly}\nlz = 10.0\n[fluid]\neta0 = {ETA0}\n"
                f"[flow]\nshear_rate = {SHEAR}\n[magnetics]\nfield = \"rotating\"\nf0 = {F0}\n"
                f"omega = {omega}\n{beads}")
    period = 2 * math.pi / omega
    n = 4 * 400
    with open(os.path.join(d, "series.csv"), "w") as s, open(os.path.join(d, "chains.csv"), "w") as c:
        s.write("step,time[T],eta_over_eta0\n")
        c.write("step,time[T],chain,theta[rad],field_angle[rad],lag[rad],end_to_end[L],"
                "largest_gap[L],broken,cx[L],cy[L],cz[L],clusters\n")
        for k in range(n + 1):
            t = 4 * period * k / n
            s.write(f"{k},{t!r},{mean + 0.3 * math.cos(2 * omega * t)!r}\n")
            c.write(f"{k},{t!r},0,{omega * t - 0.2},{omega * t},0.2,4.0,0.004,0,5,{ly / 2},{cz!r},1\n")


def call(*args):
    """Runs scripts/ARGS[0] with the rest as its arguments."""
    return subprocess.run([sys.executable, os.path.join(SCRIPTS, args[0]), *args[1:]],
                          capture_output=True, text=True)


def run(*args):
    out = call(*args)
    if out.returncode != 0:
        sys.exit(f"FAIL {args[0]}: exit {out.returncode}\n{out.stdout}\n{out.stderr}")
    return out.stdout


def run_failing(*args):
    """A script run expected to fail: its exit status and stderr."""
    out = call(*args)
    return out.returncode, out.stderr


def check(condition, what):
    print(("ok   " if condition else "FAIL ") + what)
    if not condition:
        sys.exit(1)


def main():
    with tempfile.TemporaryDirectory(prefix="magsph_plots_") as tmp:
        checks(tmp)
    print("all plot-script checks passed")


def checks(tmp):
    one = os.path.join(tmp, "one")
    write_run(one)
    out = run("plot_rheology.py", one, "--output", os.path.join(tmp, "r.png"))
    words = out.split("eta/eta0 = ")[1].split()
    # 400 samples per period: a sample more or less at the window's ends moves the mean by
    # 0.3/1200 = 2.5e-4; the period means are equal, so the error bar is round-off.
    check(abs(float(words[0]) - 0.9) < 5e-4 and float(words[2]) < 5e-4,
          f"period average of 0.9 + 0.3 cos 2wt: {out.strip()}")
    check(os.path.exists(os.path.join(tmp, "r.pdf")), "PNG and PDF written")
    # 1.5 periods after a transient of 2.5: three half periods, each a whole oscillation of
    # cos 2wt, so the mean is 0.9 again (over periods it would not be averaged at all). 600
    # samples in the window: a sample more or less at its ends moves the mean by 0.3/600.
    period = 2 * math.pi / OMEGA
    out = run("plot_rheology.py", one, "--transient", repr(2.5 * period), "--output",
              os.path.join(tmp, "h.png"))
    words = out.split("eta/eta0 = ")[1].split()
    check(abs(float(words[0]) - 0.9) < 1e-3 and float(words[2]) < 1e-3
          and f"whole half periods after t = {2.5 * period:.1f}" in out,
          f"half-period average with 1.5 periods after the transient: {out.strip()}")
    # The stress parts of stress_planes.csv: viscous 0.8 + 0.1 cos 2wt, pressure 0.1, averaged
    # over the same whole periods; a NaN (every plane blocked) in the window stops the average.
    def write_planes(run_dir, blocked, pressure, viscous, omega=OMEGA):
        """stress_planes.csv at write_run's samples: NaN where blocked(k, t), else the parts."""
        with open(os.path.join(run_dir, "stress_planes.csv"), "w") as f:
            f.write("step,time[T],planes,pressure_part,viscous_part,total\n")
            for k in range(1601):
                t = 4 * (2 * math.pi / omega) * k / 1600
                if blocked(k, t):
                    f.write(f"{k},{t!r},0,nan,nan,nan\n")
                else:
                    p, v = pressure(t), viscous(t)
                    f.write(f"{k},{t!r},16,{p!r},{v!r},{p + v!r}\n")
    def write_one(nan_every):
        write_planes(one, lambda k, t: nan_every and k % nan_every == 4, lambda t: 0.1,
                     lambda t: 0.8 + 0.1 * math.cos(2 * OMEGA * t))
    write_one(0)
    out = run("plot_rheology.py", one, "--output", os.path.join(tmp, "s.png"))
    words = out.split("stress parts: viscous ")[1].split()
    check(abs(float(words[0]) - 0.8) < 1e-3 and abs(float(words[4]) - 0.1) < 1e-4,
          "stress parts averaged over whole periods: " + out.splitlines()[1])
    write_one(9)
    out = run("plot_rheology.py", one, "--output", os.path.join(tmp, "s.png"))
    check("stress parts: not averaged" in out, "stress parts with blocked samples are not averaged")
    os.remove(os.path.join(one, "stress_planes.csv"))
    # stress_parts_by_phase.py: two runs with the pressure part 0.1 + 0.05 sin 2wt, one of them
    # blocked (NaN) over the first half of every half turn. Over the phases both define, the
    # second half, both give 0.1 - 0.1/pi and the wall 0.9 + 0.3 cos 2wt gives 0.9; a plain
    # mean would give the unblocked run 0.1.
    for name, blocked in (("pa", True), ("pb", False)):
        write_run(os.path.join(tmp, name))
        write_planes(os.path.join(tmp, name),
                     lambda k, t, b=blocked: b and (OMEGA * t) % math.pi < math.pi / 2,
                     lambda t: 0.1 + 0.05 * math.sin(2 * OMEGA * t), lambda t: 0.8)
    out = run("stress_parts_by_phase.py", os.path.join(tmp, "pa"), os.path.join(tmp, "pb"))
    lines = out.splitlines()
    parts = [[float(w) for w in line.split()[2:9:2]] for line in lines[1:]]
    want = 0.1 - 0.1 / math.pi
    agree = all(abs(q[0] - want) < 2e-3 and abs(q[1] - 0.8) < 1e-9 and abs(q[3] - 0.9) < 2e-3
                for q in parts)
    check(lines[0].startswith("18 of 36") and len(parts) == 2 and agree,
          f"stress parts over the phases both runs define: {want:.4f}, 0.8, wall 0.9: "
          f"{out.strip()}")
    # plot_period_means.py over the same two runs: four whole periods each (the sample at t = 4P
    # opens a fifth, left out). Over a whole period of 400 evenly spaced samples cos 2wt and
    # sin 2wt average to round-off, so the wall gives 0.9 and pb's parts 0.1 and 0.8 in every
    # period; pa's pressure part, blocked over the first half of each half turn, averages its
    # second halves, 0.1 - 0.1/pi, as above.
    out = run("plot_period_means.py", os.path.join(tmp, "pa"), os.path.join(tmp, "pb"),
              "--labels", "pa", "pb", "--print", "--output", os.path.join(tmp, "pm.png"))
    means = {line.split(":")[0]: [float(w) for w in line.split(":")[1].split(",")]
             for line in out.splitlines() if ":" in line and not line.startswith("wrote")}
    expect = {"pa  eta/eta0": 0.9, "pa  structure stress": want, "pa  viscous part": 0.8,
              "pb  eta/eta0": 0.9, "pb  structure stress": 0.1, "pb  viscous part": 0.8}
    check(set(means) == set(expect) and all(len(m) == 4 for m in means.values())
          and all(abs(x - expect[k]) < 2e-3 for k, m in means.items() for x in m)
          and os.path.exists(os.path.join(tmp, "pm.pdf")),
          f"period means of the wall and of the stress parts, four periods: {out.strip()}")
    # --fit-z on pb with a profile.csv whose v_x is 0.97 gamma_dot (z - 5) in the bins clear of
    # the walls and the chain (z = 1.5..3.5, 6.5..8.5) and 0 at the wall and chain bins: the
    # clear fluid shears at 0.97 gamma_dot in every period, and the viscous part per unit of it
    # is 0.8 / 0.97 (a fit over all bins would give 0.49).
    zs = [0.5 + k for k in range(10)]
    with open(os.path.join(tmp, "pb", "profile.csv"), "w") as f:
        f.write("step,time[T]," + ",".join(f"vx@z={z}[L T^-1]" for z in zs) + "\n")
        for k in range(4 * 100 + 1):
            t = 4 * (2 * math.pi / OMEGA) * k / 400
            v = [SHEAR * (z - 5) * (0.97 if 1 < z < 4 or 6 < z < 9 else 0.0) for z in zs]
            f.write(f"{k},{t!r}," + ",".join(repr(x) for x in v) + "\n")
    out = run("plot_period_means.py", os.path.join(tmp, "pb"), "--labels", "pb", "--print",
              "--fit-z", "1", "4", "6", "9", "--output", os.path.join(tmp, "pf.png"))
    means = {line.split(":")[0]: [float(w) for w in line.split(":")[1].split(",")]
             for line in out.splitlines() if ":" in line and not line.startswith("wrote")}
    rate = means.get("pb  clear-fluid shear rate")
    per = means.get("pb  viscous part per unit local rate")
    check(rate is not None and per is not None and len(rate) == 4
          and all(abs(x - 0.97) < 1e-9 for x in rate)
          and all(abs(x - 0.8 / 0.97) < 2e-3 for x in per),
          f"clear-fluid shear rate 0.97 and viscous part per unit of it 0.8/0.97: {out.strip()}")
    # --chain-height: the chain of pb sits on the mid-plane of its 10 L cell (cz = 5), that of
    # a run written with cz = 5.3 0.3 above it, in every period.
    write_run(os.path.join(tmp, "high"), cz=5.3)
    out = run("plot_period_means.py", os.path.join(tmp, "pb"), os.path.join(tmp, "high"),
              "--labels", "pb", "high", "--print", "--chain-height", "--output",
              os.path.join(tmp, "ph.png"))
    means = {line.split(":")[0]: [float(w) for w in line.split(":")[1].split(",")]
             for line in out.splitlines() if ":" in line and not line.startswith("wrote")}
    low, high = (means.get(f"{r}  chain height above the mid-plane") for r in ("pb", "high"))
    check(low is not None and high is not None and len(low) == len(high) == 4
          and all(abs(x) < 1e-12 for x in low) and all(abs(x - 0.3) < 1e-12 for x in high),
          f"chain height above the mid-plane: 0 and 0.3 in each of four periods: {out.strip()}")
    # plot_stress_profile.py: five planes over four field periods; the structure stress is 0.5
    # everywhere in the first three, then 0.05 at the two outer planes and 0.1 inside, plus
    # 0.03 cos 2wt, and the viscous part 0.95 minus it; the middle plane is near a bead (NaN)
    # over the first half of every half turn. Over the last period the means are 0.05 and 0.1
    # (the oscillation averages out over the samples of whole half turns) and the sum 0.95 at
    # every plane; over every sample the transient would show.
    # The same with the samples' times shrunk by 2e-5, so that the series ends a hair short of
    # its fourth period (an end time written to a few digits): that period still counts as
    # whole (PERIOD_SLACK in magsph_csv.py), and the means are the same.
    period = 2 * math.pi / OMEGA
    zs = [1.0, 3.0, 5.0, 7.0, 9.0]
    want = [0.05, 0.1, 0.1, 0.1, 0.05]
    for name, scale in (("sp", 1.0), ("sq", 1.0 - 2e-5)):
        prof = os.path.join(tmp, name)
        write_run(prof)
        with open(os.path.join(prof, "stress_profile.csv"), "w") as f:
            f.write("step,time[T]," + ",".join(f"pressure@z={z}" for z in zs) + ","
                    + ",".join(f"viscous@z={z}" for z in zs) + "\n")
            for k in range(4 * 400 + 1):
                t = 4 * period * k / 1600
                base = [0.5] * 5 if t < 3 * period else [0.05, 0.1, 0.1, 0.1, 0.05]
                sp = [b + 0.03 * math.cos(2 * OMEGA * t) for b in base]
                if (OMEGA * t) % math.pi < math.pi / 2:
                    sp[2] = math.nan
                f.write(f"{k},{t * scale!r}," + ",".join(repr(x) for x in sp) + ","
                        + ",".join(repr(0.95 - x) for x in sp) + "\n")
        out = run("plot_stress_profile.py", prof, "--print", "--output",
                  os.path.join(tmp, name + ".png"))
        rows = [[float(w) for w in line.split()] for line in out.splitlines()
                if line[:1].isdigit()]
        check(len(rows) == 5 and all(abs(r[1] - w) < 2e-3 and abs(r[3] - 0.95) < 1e-9
                                     for r, w in zip(rows, want))
              and rows[2][4] < rows[1][4] and os.path.exists(os.path.join(tmp, name + ".pdf")),
              f"stress profile over the last period (times x {scale}): 0.05 at the outer "
              f"planes, 0.1 inside, sum 0.95: {out.strip()}")
    # bead_force_bursts.py: three beads with |F| = 0.05 + 0.01 sin t, and two alternating
    # bursts: +-2 at t = 100 and 102 (one episode), 3 at t = 300 (another).
    bursts = os.path.join(tmp, "bursts")
    os.makedirs(bursts)
    with open(os.path.join(bursts, "beads.csv"), "w") as f:
        f.write("step,time[T],body,fx[M L T^-2],fy[M L T^-2],fz[M L T^-2]\n")
        for k in range(500):
            t = 2.0 * k
            for b in range(3):
                fx = 0.05 + 0.01 * math.sin(t)
                if b == 1 and t in (100.0, 102.0):
                    fx = 2.0 if t == 100.0 else -2.0
                if b == 2 and t == 300.0:
                    fx = 3.0
                f.write(f"{k},{t!r},{b},{fx!r},0,0\n")
    out = run("bead_force_bursts.py", bursts)
    check("3 burst samples in 2 episodes" in out and "t = 100 .. 102 [T]: 2 burst samples, "
          "largest |F| 2" in out and "t = 300 .. 300 [T]: 1 burst samples, largest |F| 3" in out
          and "largest outside the episodes 0.06" in out,
          f"bead_force_bursts: two episodes, at 100-102 and 300: {out.strip()}")
    # The scripts' window: a sample written at its end time a few ulp late is in it
    # (WINDOW_SLACK), one a millionth of a period late or before its start is not.
    sys.path.insert(0, SCRIPTS)
    from magsph_csv import in_window
    start, end = period, 3 * period
    check(in_window(end * (1 + 4e-16), start, end, period) and in_window(start, start, end, period)
          and not in_window(end + 1e-6 * period, start, end, period)
          and not in_window(start * (1 - 4e-16), start, end, period),
          "in_window takes the end a few ulp late, not a millionth of a period late")
    prof = os.path.join(tmp, "sp")
    out = run("plot_stress_profile.py", prof, "--all", "--print", "--output",
              os.path.join(tmp, "sp2.png"))
    rows = [[float(w) for w in line.split()] for line in out.splitlines()
            if line[:1].isdigit()]
    check(len(rows) == 5 and rows[0][1] > 0.3, f"--all keeps the transient: {rows[0]}")
    # A run with twice the field period, whose pressure part is 0.5 over its own first period
    # and 0.1 after: the default transient is one period of each run, so it gives 0.1 (with the
    # first run's period as its transient it would give about 0.16); with --periods, a
    # transient of 2 periods of each run gives 0.1 too.
    slow = os.path.join(tmp, "pc")
    write_run(slow, omega=OMEGA / 2)
    write_planes(slow, lambda k, t: False, lambda t: 0.5 if t < 4 * math.pi / OMEGA else 0.1,
                 lambda t: 0.8, omega=OMEGA / 2)
    for extra in ([], ["--periods", "--transient", "2"]):
        out = run("stress_parts_by_phase.py", os.path.join(tmp, "pb"), slow, *extra)
        got = float(out.splitlines()[2].split()[2])
        check(abs(got - 0.1) < 1e-9, f"transient in periods of each run {extra}: {out.strip()}")
    out = run("plot_rheology.py", one, "--mark-orientations", "--output", os.path.join(tmp, "m.png"))
    check("vertical" in out and "horizontal" in out, "orientation marks found")
    run("plot_eta_runs.py", one, one, "--periods", "2", "--output", os.path.join(tmp, "e.png"))

    sweep = os.path.join(tmp, "sweep")
    rows = [("0000_a", 5.0, 1, 0.80), ("0001_b", 5.0, 1, 0.84), ("0002_c", 10.0, 2, 0.90),
            ("0003_d", 10.0, 2, 0.94)]
    with open(os.path.join(tmp, "summary.csv"), "w") as f:
        f.write("index,name,box.ly,eta_over_eta0_mean,eta_over_eta0_error,eta_over_eta0_min,"
                "eta_over_eta0_max,n_blocks,averaged_over,field_period[T],broken,wall_seconds,status\n")
        for k, (name, ly, chains, mean) in enumerate(rows):
            write_run(os.path.join(sweep, name), ly, chains, mean)
            f.write(f"{k},{name},{ly},{mean},0.01,0.5,1.2,2,periods,1570.8,0,10,completed\n")
    os.replace(os.path.join(tmp, "summary.csv"), os.path.join(sweep, "summary.csv"))
    out = run("plot_sweep.py", sweep, "--x", "phi", "--by", "none", "--output", os.path.join(tmp, "p.png"))
    phi = 3 * 4 * math.pi / 3 / 500
    check(f"{phi:.6g}" in out or f"{phi:.4g}" in out, f"phi of 3 unit beads in 10 x 5 x 10 = {phi:.6g}")
    out = run("plot_sweep.py", sweep, "--x", "mason", "--by", "none", "--output", os.path.join(tmp, "n.png"))
    mason = 6 * math.pi * ETA0 * SHEAR / F0
    check(f"{mason:.4g}" in out, f"Mason number {mason:.4g} from the resolved config")
    out = run("plot_sweep.py", sweep, "--x", "chains", "--realisations", "--by", "none",
              "--output", os.path.join(tmp, "c.png"))
    std = math.sqrt(2 * 0.02 ** 2)  # sample standard deviation of {m - 0.02, m + 0.02}
    check("0.8200" in out and "0.9200" in out and f"{std:.4f}" in out,
          f"realisations: means 0.82 and 0.92, std {std:.4f}")
    check(f"{std / math.sqrt(2):.4f}" in out, f"realisations: error of the mean {std / 2 ** 0.5:.4f}")
    out = run("plot_sweep.py", sweep, "--x", "chains", "--realisations", "--error-of-mean",
              "--by", "none", "--output", os.path.join(tmp, "c.png"))
    check("0.8200" in out, "--error-of-mean draws the same means")
    code, err = run_failing("plot_sweep.py", sweep, "--error-of-mean", "--output",
                            os.path.join(tmp, "c.png"))
    check(code != 0 and "needs --realisations" in err, "--error-of-mean alone is refused")

    law = os.path.join(tmp, "law")
    os.makedirs(law)
    a, b = 1.36, 0.26
    pts = [(0.16, "co", a - b / 0.16), (0.5, "co", a - b / 0.5), (1.0, "co", a - b),
           (3.6, "co", a - b / 3.6 - 0.1), (0.5, "counter", a + b / 0.5 + 0.03)]
    def ratio_summary(sweep, rows, status="completed"):  # (ratio, sense, eta/eta0) per run
        with open(os.path.join(sweep, "summary.csv"), "w") as f:
            f.write("index,name,magnetics.groups.ratio,magnetics.sense,eta_over_eta0_mean,"
                    "eta_over_eta0_error,eta_over_eta0_min,eta_over_eta0_max,n_blocks,"
                    "averaged_over,field_period[T],broken,wall_seconds,status\n")
            for k, (r, sense, eta) in enumerate(rows):
                f.write(f"{k},run{k},{r},{sense},{eta!r},0.01,0,2,2,periods,1000,0,10,"
                        f"{status if k == len(rows) - 1 else 'completed'}\n")

    ratio_summary(law, pts)
    out = run("plot_sweep.py", law, "--rigid-chain", "1", "--output", os.path.join(tmp, "l.png"))
    check(f"{a:.4f} -+ {b:.4f} / ratio" in out, f"rigid-chain fit over ratio <= 1: A = {a}, B = {b}")
    check("-0.1000" in out and "+0.0300" in out,
          "rigid-chain law: the excluded co row 0.1 below it, the counter row 0.03 above it")
    # A second sweep's rows are drawn and fitted with the first's: a counter-rotating run of
    # its own sweep, 0.05 above the law.
    other = os.path.join(tmp, "law_counter")
    os.makedirs(other)
    ratio_summary(other, [(1.0, "counter", a + b + 0.05)])
    out = run("plot_sweep.py", law, other, "--rigid-chain", "1", "--output", os.path.join(tmp, "l2.png"))
    check(f"{a:.4f} -+ {b:.4f} / ratio" in out and "+0.0500" in out and "+0.0300" in out,
          "two sweep directories: the second's counter row 0.05 above the first's law")
    # A run not completed (its mean so far, 1.2345) is left out unless --unfinished.
    part = os.path.join(tmp, "part")
    os.makedirs(part)
    ratio_summary(part, [(1.0, "co", 1.1), (2.0, "co", 1.2345)], status="interrupted")
    out = run("plot_sweep.py", part, "--output", os.path.join(tmp, "u.png"))
    check("1 row(s) of runs not completed left out" in out and "1.2345" not in out,
          "an unfinished run's row is left out by default")
    out = run("plot_sweep.py", part, "--unfinished", "--output", os.path.join(tmp, "u.png"))
    check("1.2345" in out and out.count(" yes") == 1 and out.count(" no") == 1,
          "--unfinished draws it and says which rows are finished")
    # Pooled as realisations, a group that holds an unfinished run says how many it holds.
    pool = os.path.join(tmp, "pool")
    os.makedirs(pool)
    ratio_summary(pool, [(1.0, "co", 1.1), (1.0, "co", 1.3)], status="interrupted")
    out = run("plot_sweep.py", pool, "--realisations", "--by", "none", "--output",
              os.path.join(tmp, "r.png"))
    header = [l for l in out.split("\n") if "sigma_eta" in l]
    check("1.1000" in out and len(header) == 1 and "unfinished" not in header[0],
          "realisations without --unfinished pool the finished run only")
    out = run("plot_sweep.py", pool, "--realisations", "--unfinished", "--by", "none",
              "--output", os.path.join(tmp, "r.png"))
    line = [l for l in out.split("\n") if "1.2000" in l]
    check(len(line) == 1 and line[0].split()[1] == "2" and line[0].split()[-1] == "1",
          "realisations with --unfinished: N = 2, mean 1.2, one of them unfinished")
    # --by a numeric column: one curve per value to four digits (two runs of one field period
    # that differ in the seventh digit share a curve), the curves in numeric order (as text
    # 1.303e+04 would come before 1629).
    rates = os.path.join(tmp, "rates")
    os.makedirs(rates)
    with open(os.path.join(rates, "summary.csv"), "w") as f:
        f.write("index,name,magnetics.groups.ratio,eta_over_eta0_mean,eta_over_eta0_error,"
                "broken,field_period[T],status\n")
        for k, (r, period, eta) in enumerate([(1.0, 13028.82, 1.24), (1.0, 1628.600, 1.10),
                                              (2.0, 1628.601, 1.19), (1.0, 3257.2, 1.13)]):
            f.write(f"{k},run{k},{r},{eta},0.01,0,{period},completed\n")
    out = run("plot_sweep.py", rates, "--by", "field_period", "--output", os.path.join(tmp, "f.png"))
    order = [l.split()[1] for l in out.split("\n")[1:] if len(l.split()) == 5]
    check(order == ["1629", "1629", "3257", "1.303e+04"],
          f"--by field_period: three curves in numeric order: {order}")
    # --by two keys, one a column of the second sweep only (the first did not vary the sense):
    # the first's rows take it from their config.resolved.toml, and a counter-rotating run of
    # one field period is a curve of its own, after the co-rotating one of that period.
    for k in range(4):
        os.makedirs(os.path.join(rates, f"run{k}"))
        with open(os.path.join(rates, f"run{k}", "config.resolved.toml"), "w") as f:
            f.write('[magnetics]\nsense = "co"\n')
    senses = os.path.join(tmp, "senses")
    os.makedirs(senses)
    with open(os.path.join(senses, "summary.csv"), "w") as f:
        f.write("index,name,magnetics.groups.ratio,magnetics.sense,eta_over_eta0_mean,"
                "eta_over_eta0_error,broken,field_period[T],status\n")
        f.write("0,run0,0.16,counter,1.4321,0.01,0,3257.2,completed\n")
        f.write("1,run1,1.5,co,1.1776,0.01,0,3257.2,completed\n")
    out = run("plot_sweep.py", rates, senses, "--by", "field_period,magnetics.sense", "--output",
              os.path.join(tmp, "f2.png"))
    rows = [l.split() for l in out.split("\n")[1:] if len(l.split()) == 6]
    groups = [" ".join(r[1:3]) for r in rows]
    check(groups == ["1629, co", "1629, co", "3257, co", "3257, co", "3257, counter",
                     "1.303e+04, co"] and rows[4][3] == "1.4321" and rows[3][3] == "1.1776",
          f"--by field_period,magnetics.sense: one curve per pair, in order: {groups}")
    # --only keeps the rows of one value, from a column or from the config: the co-rotating
    # rows of both sweeps, and of those the field period 3257 (a number, to four digits).
    out = run("plot_sweep.py", rates, senses, "--by", "field_period", "--only", "magnetics.sense=co",
              "--output", os.path.join(tmp, "f3.png"))
    rows = [l.split() for l in out.split("\n")[1:] if len(l.split()) == 5]
    check(len(rows) == 5 and "1.4321" not in out and "1.1776" in out,
          f"--only magnetics.sense=co: the five co-rotating rows, not the counter one: {len(rows)}")
    out = run("plot_sweep.py", rates, senses, "--by", "none", "--only", "magnetics.sense=co",
              "--only", "field_period=3257.20", "--output", os.path.join(tmp, "f4.png"))
    rows = [l.split() for l in out.split("\n")[1:] if len(l.split()) == 4 and "wrote" not in l]
    check(sorted(r[1] for r in rows) == ["1.1300", "1.1776"],
          f"--only twice: co-rotating and field period 3257: {[r[1] for r in rows]}")

    # solvent_moment.py on a checkpoint of the lattice at rest between walls: every fluid
    # particle's shear moment is the lattice's, 0.882 (lattice_shear_moment(1, false)), and the
    # solvent estimate 0.882 / 0.9269.
    import h5py
    import numpy as np
    dx, n, nz, layers = 0.5, 8, 12, 3
    ks = np.arange(-layers, nz + layers)
    sites = np.array([((i + 0.5) * dx, (j + 0.5) * dx, (k + 0.5) * dx)
                      for k in ks for j in range(n) for i in range(n)])
    ckpt = os.path.join(tmp, "checkpoint.h5")
    with h5py.File(ckpt, "w") as f:
        f["particles/x"] = sites
        f["bodies/position"] = np.zeros((2, 3))
        f.attrs["config"] = (f"[box]\nkind = \"walls\"\nlx = {n * dx}\nly = {n * dx}\n"
                             f"lz = {nz * dx}\n[fluid]\ndx = {dx}\n")
        f.attrs["time"] = 1234.5
    out = run("solvent_moment.py", ckpt, "--layers", "4")
    check("at t = 1234.5 [T]" in out, "solvent_moment: the file's time is printed")
    check(f"{n * n * nz} fluid particles" in out and "S mean 0.8822" in out
          and "off the lattice planes 0.00" in out,
          "solvent_moment: the lattice at rest has S = 0.8822 everywhere, no particle off its plane")
    check(f"eta_solvent/eta0 = {0.8822 / 0.9269:.4f}" in out,
          f"solvent_moment: eta_solvent/eta0 = 0.8822 / 0.9269 = {0.8822 / 0.9269:.4f}")
    # periodic lattices: 9 sites across take the cell search, 6 the every-particle fallback
    for m in (9, 6):
        grid = (np.indices((m, m, m)).reshape(3, -1).T + 0.5) * dx
        periodic = os.path.join(tmp, f"periodic{m}.h5")
        with h5py.File(periodic, "w") as f:
            f["particles/x"] = grid
            f["bodies/position"] = np.zeros((0, 3))
            f.attrs["config"] = (f"[box]\nkind = \"periodic\"\nlx = {m * dx}\nly = {m * dx}\n"
                                 f"lz = {m * dx}\n[fluid]\ndx = {dx}\n")
        out = run("solvent_moment.py", periodic, "--layers", "3")
        check(f"{m ** 3} fluid particles" in out and "S mean 0.8822" in out
              and "S by layer of z: 0.882 0.882 0.882" in out,
              f"solvent_moment: a periodic lattice {m} sites across has S = 0.8822 everywhere")
    out = run("solvent_moment.py", ckpt, "--layers", "4", "--plot", os.path.join(tmp, "sm.png"))
    check(os.path.exists(os.path.join(tmp, "sm.png"))
          and os.path.exists(os.path.join(tmp, "sm.pdf")),
          "solvent_moment --plot: PNG and PDF written")
    code, err = run_failing("solvent_moment.py", ckpt, "--plot", os.path.join(tmp, "sm.png"),
                            "--labels", "a", "b")
    check(code != 0 and "2 given for 1 runs" in err,
          "solvent_moment --plot: a label count that is not the runs' is refused")
    timeless = os.path.join(tmp, "timeless.h5")
    with h5py.File(ckpt, "r") as f, h5py.File(timeless, "w") as g:
        f.copy("particles", g)
        f.copy("bodies", g)
        g.attrs["config"] = f.attrs["config"]
    code, err = run_failing("solvent_moment.py", timeless, "--plot", os.path.join(tmp, "sm.png"))
    check(code != 0 and "no time attribute" in err,
          "solvent_moment --plot: a file without a time is refused")

    # velocity_noise.py on the same lattice, sheared at SHEAR along x with a checkerboard
    # eps (-1)^(i+j+k) along y on top: the linear shear is its own sphere mean, so in the core
    # every particle's deviation is eps (1 - c/n), c the checkerboard's sum over the n sites of
    # the cut-off sphere (|o| < 3, the particle itself included).
    eps = 0.1 * SHEAR * dx
    idx = np.array([(i, j, k) for k in ks for j in range(n) for i in range(n)])
    vel = np.zeros_like(sites)
    vel[:, 0] = SHEAR * (sites[:, 2] - 0.5 * nz * dx)
    vel[:, 1] = eps * (-1.0) ** idx.sum(axis=1)
    offsets = np.array([(a, b, c) for a in range(-2, 3) for b in range(-2, 3) for c in range(-2, 3)
                        if a * a + b * b + c * c < 9])
    expected = 0.1 * abs(1 - np.sum((-1.0) ** offsets.sum(axis=1)) / len(offsets))
    with h5py.File(ckpt, "a") as f:
        f["particles/v"] = vel
        f.attrs["config"] = f.attrs["config"] + f"[flow]\nshear_rate = {SHEAR}\n"
    out = run("velocity_noise.py", ckpt)
    line = next(l for l in out.split("\n") if "velocity noise rms" in l)
    got = [float(w.rstrip(")")) for w in line.split() if w[0].isdigit() and "." in w][-2:]
    check(len(got) == 2 and all(abs(g - expected) < 6e-5 for g in got),
          f"velocity_noise: a checkerboard of 0.1 gamma_dot dx on the shear gives "
          f"0.1 |1 - c/n| = {expected:.4f} in the core: {got}")
    # by layer, one lattice plane a layer: the plane k + 1/2 from the nearer wall averages over
    # the offsets no further in z than that, so planes 0 and 1 see a disc and a slab of three
    out = run("velocity_noise.py", ckpt, "--layers", str(nz))
    layer = [float(w) for w in out.split("by layer of z:")[1].split()]

    def sphere_part(k):
        near = min(k, nz - 1 - k) + 0.5
        part = offsets[np.abs(offsets[:, 2]) <= near]
        return 0.1 * abs(1 - np.sum((-1.0) ** part.sum(axis=1)) / len(part))

    want = [sphere_part(k) for k in range(nz)]
    check(len(layer) == nz and all(abs(g - w) < 6e-4 for g, w in zip(layer, want))
          and abs(want[0] - want[2]) > 0.01,
          f"velocity_noise --layers: each plane's checkerboard seen through its part of the "
          f"sphere, {want[0]:.3f}, {want[1]:.3f}, {want[2]:.3f} from the wall: {layer[:3]}")
    out = run("velocity_noise.py", ckpt, "--plot", os.path.join(tmp, "vn.png"))
    check(os.path.exists(os.path.join(tmp, "vn.png"))
          and os.path.exists(os.path.join(tmp, "vn.pdf")),
          "velocity_noise --plot: PNG and PDF written")


    # stress_planes.py on a lattice between no walls, sheared at SHEAR: with the pressure
    # uniform, the pressure part vanishes by symmetry and the viscous part is the lattice's
    # shear moment at rest over the sliding lattice's, 0.882186 / 0.926914 = 0.9517 (d = 1 per
    # site). The same lattice deformed affinely (x += eps z) carries a pressure shear stress,
    # odd in eps: the SPH structure stress.
    def snapshot(name, eps, v_shear, p_value):
        d = os.path.join(tmp, name)
        os.makedirs(os.path.join(d, "snapshots"))
        with open(os.path.join(d, "config.resolved.toml"), "w") as f:
            f.write(f"[fluid]\ndx = {dx}\neta0 = {ETA0}\nrho0 = 1.0\n")
        nz = 16
        sites = np.array([((i + 0.5) * dx, (j + 0.5) * dx, (k + 0.5) * dx)
                          for k in range(nz) for j in range(n) for i in range(n)])
        sites[:, 0] += eps * (sites[:, 2] - nz * dx / 2)
        vel = np.zeros_like(sites)
        vel[:, 0] = v_shear * (sites[:, 2] - nz * dx / 2)
        path = os.path.join(d, "snapshots", "snap_0000000000.h5")
        with h5py.File(path, "w") as f:
            f["particles/x"], f["particles/v"] = sites, vel
            f["particles/p"] = np.full(len(sites), p_value)
            f["particles/rho"] = np.full(len(sites), 1.0)
            f["particles/kind"] = np.zeros(len(sites), np.int8)
            for k, val in (("dx", dx), ("lx", n * dx), ("ly", n * dx), ("lz", nz * dx),
                           ("shear_rate", SHEAR), ("time", 0.0)):
                f.attrs[k] = val
        return path

    out = run("stress_planes.py", snapshot("lattice", 0.0, SHEAR, 0.04), "--planes", "5")
    check("5 planes: pressure 0.0000 viscous 0.9517" in out or
          "5 planes: pressure -0.0000 viscous 0.9517" in out,
          f"stress_planes: a sheared lattice carries 0.9517 eta0 gamma_dot, all viscous: {out.strip()}")
    plus = run("stress_planes.py", snapshot("plus", 0.05, 0.0, 0.04), "--planes", "5")
    minus = run("stress_planes.py", snapshot("minus", -0.05, 0.0, 0.04), "--planes", "5")
    sp = float(plus.split("pressure ")[1].split()[0])
    sm = float(minus.split("pressure ")[1].split()[0])
    check(abs(sp) >= 1e-3 and abs(sp + sm) < 1e-3 * abs(sp) and "viscous 0.0000" in plus,
          f"stress_planes: a deformed lattice's pressure stress is odd in the strain ({sp}, {sm})")

if __name__ == "__main__":
    main()
