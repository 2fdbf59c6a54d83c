"""Reading magsph's outputs for the plot scripts: the CSV files (series.csv, chains.csv,
summary.csv: a header row whose names carry their unit in brackets ("time[T]"), then rows of
numbers, or text in a sweep summary) and a run's config.resolved.toml."""
import csv
import math
import os
import sys


def fail(message):
    """Stops the script with a one-line message naming it."""
    sys.exit(f"{os.path.basename(sys.argv[0])}: {message}")


def read_table(path):
    """Columns of a CSV file as a dict: bare name (unit dropped) -> list of floats, or of
    strings where a column is not numeric. A last row cut short (a run still writing, or
    killed) is left out."""
    if not os.path.exists(path):
        fail(f"no {path}")
    with open(path, newline="") as f:
        text = f.read()
    if len(text.splitlines()) > 1 and not text.endswith("\n"):
        text = text[:text.rfind("\n") + 1]
    rows = [r for r in csv.reader(text.splitlines()) if r]
    if not rows:
        fail(f"{path} is empty")
    names = [h.split("[")[0] for h in rows[0]]
    table = {}
    for k, name in enumerate(names):
        values = [r[k] if k < len(r) else "" for r in rows[1:]]
        try:
            table[name] = [float(v) for v in values]
        except ValueError:
            table[name] = values
    return table


def columns(table, path, *names):
    """The named numeric columns of a table read from path; stops when one is missing."""
    for name in names:
        if name not in table:
            fail(f"{path} has no column {name!r}")
        if table[name] and not isinstance(table[name][0], float):
            fail(f"{path}: column {name!r} is not numeric")
    return [table[name] for name in names]


def z_columns(table, path, prefix):
    """[(z, column name)] of a table's columns named prefix + z ("vx@z=0.75",
    "pressure@z=1.5"), in increasing z; stops when there is none."""
    found = sorted((float(name[len(prefix):]), name) for name in table if name.startswith(prefix))
    if not found:
        fail(f"{path} has no {prefix}... columns")
    return found


def read_config(run_dir):
    """A run's config.resolved.toml as a dict (tomllib, Python >= 3.11)."""
    path = os.path.join(run_dir, "config.resolved.toml")
    if not os.path.exists(path):
        fail(f"no {path}")
    try:
        import tomllib
    except ImportError:
        fail("reading config.resolved.toml needs Python >= 3.11 (tomllib)")
    with open(path, "rb") as f:
        try:
            return tomllib.load(f)
        except tomllib.TOMLDecodeError as e:
            fail(f"{path}: {e}")


_REQUIRED = object()


def config_value(config, key, run_dir="", default=_REQUIRED):
    """The value of a dotted key ("flow.shear_rate") of a resolved config; when absent, the
    default if one is given, else stops."""
    value = config
    for part in key.split("."):
        if not isinstance(value, dict) or part not in value:
            if default is not _REQUIRED:
                return default
            fail(f"no {key} in {os.path.join(run_dir, 'config.resolved.toml')}")
        value = value[part]
    return value


def field_omega(run_dir):
    """omega_H of a run (magnetics.omega of its resolved config), or None without a config
    file or a rotating/oscillating field."""
    if not os.path.exists(os.path.join(run_dir, "config.resolved.toml")):
        return None
    omega = read_config(run_dir).get("magnetics", {}).get("omega", 0)
    return float(omega) if isinstance(omega, (int, float)) and omega > 0 else None


def field_period(run_dir):
    """2pi/omega_H of a run; stops when the run has no rotating or oscillating field."""
    omega = field_omega(run_dir)
    if omega is None:
        fail(f"{run_dir}: no config.resolved.toml with magnetics.omega > 0: no field period")
    return 2 * math.pi / omega


# A field period that a series' samples miss by less than this fraction of it counts as whole:
# an end time written to a few digits (48858 for thirty periods of 1628.6003) falls a hair short.
PERIOD_SLACK = 1e-4


def whole_periods(t_first, t_last, period, n):
    """(start, end, n) of the last n whole field periods [k P, (k + n) P] inside the series
    (fewer, with a message, when the series is shorter; None when not one fits); a period the
    samples miss by less than PERIOD_SLACK of it counts."""
    end = math.floor(t_last / period + PERIOD_SLACK) * period
    have = math.floor((end - t_first) / period + PERIOD_SLACK)
    if have < 1:
        print(f"note: fewer than one whole field period in t = [{t_first:g}, {t_last:g}]; "
              "showing everything")
        return None
    if have < n:
        print(f"note: only {have} whole field periods in t = [{t_first:g}, {t_last:g}]")
        n = have
    return end - n * period, end, n


# A window's end widened by this fraction of a time scale (a field period): a sample written
# at the end time itself, a float sum of steps, may lie a few ulp past it.
WINDOW_SLACK = 1e-9


def in_window(t, start, end, scale):
    """Whether time t lies in [start, end], the end widened by WINDOW_SLACK of scale."""
    return start <= t <= end + WINDOW_SLACK * scale


def save(fig, output, default):
    """Saves a figure as PNG and PDF (the extension of output picks the first)."""
    path = output or default
    root, ext = os.path.splitext(path)
    if os.path.dirname(path):
        os.makedirs(os.path.dirname(path), exist_ok=True)
    fig.savefig(path, dpi=150, bbox_inches="tight")
    other = root + (".pdf" if ext.lower() != ".pdf" else ".png")
    fig.savefig(other, dpi=150, bbox_inches="tight")
    print(f"wrote {path} and {other}")
