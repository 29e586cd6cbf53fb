#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Turn the CSV traces written by aug_sim into figures (PNG by default).

Reads DIR/metrics.csv (one row per run: its `scenario` and `controller` name the trace
DIR/<scenario>_<controller>.csv) and writes, for every scenario, one multi-panel figure per topic
with every controller of that scenario overlaid (stw and vgstw are labelled STW and VGSTW, any other
controller by its name):

  <scenario>_pitch_buoyancy.<fmt>  theta and m_em with their references (paper Figs. 2, 5, 8a)
  <scenario>_commands.<fmt>        w1 and u_b (paper Figs. 3, 6, 8b)
  <scenario>_sliding.<fmt>         s1 and s2 (paper Figs. 4, 7, 9)
  <scenario>_internal.<fmt>        r_p1, r_p1_dot, V, v1, alpha, xi (not shown in the paper)
  <scenario>_glide_path.<fmt>      depth z against x (equal scales, depth axis pointing down),
                                   depth against time and the vertical speed

--pilot-units shows what a glider pilot reads: the net buoyancy in cm^3, buoyant positive
(-m_em / rho, rho from the trace's rho column when present, else 1025 kg/m^3), the pump rate in
cm^3/s (buoyant positive) and the battery (moving-mass) position in mm.

Columns are found by name in each file's header; only the ones the figures use are required
(PLOTTED_COLUMNS, METRICS_REQUIRED), others are ignored.

Exit status: 0 figures written, 1 data error (missing/malformed CSV, a column the plots need
missing, a trace listed in metrics.csv missing, no traces), 2 usage error (bad arguments, missing
DIR, unknown scenario), 3 matplotlib not available.
Only the standard library, numpy and matplotlib (Agg backend) are used.
"""

import argparse
import csv
import math
import os
import re
import sys

PROG = "plot_traces.py"

# The trace columns the figures use (aug_sim writes more: docs/aug_sim.md, "Trace columns").
PLOTTED_COLUMNS = ("t", "theta", "theta_ref", "m_em", "m_em_ref", "w1", "u_b", "delta1", "delta2",
                   "s1", "s2", "r_p1", "r_p1_dot", "V", "v1", "alpha", "xi", "x", "z")
# Used when present (rho: the pilot units' density).
OPTIONAL_COLUMNS = ("rho",)
# metrics.csv: what finds the traces and marks envelope exits; the rest is optional.
METRICS_REQUIRED = ("scenario", "controller", "status")
METRICS_NUMERIC = {"t_end", "first_exit_time", "theta_settling_time", "theta_sse",
                   "m_em_settling_time", "m_em_sse", "s1_band", "s2_band", "iae_theta",
                   "w1_total_variation", "u_b_total_variation"}
KNOWN_CONTROLLERS = {"stw": ("STW", "tab:blue"), "vgstw": ("VGSTW", "tab:orange")}
OTHER_COLORS = ("tab:green", "tab:red", "tab:purple", "tab:brown", "tab:pink", "tab:olive",
                "tab:cyan", "tab:gray")
# Without metrics.csv (--no-metrics): <scenario>_<controller>.csv, the controller after the last _.
TRACE_NAME = re.compile(r"^(?P<scenario>.+)_(?P<controller>[^_]+)\.csv$")
STRUCTURE_WORDS = ((re.compile(r"(^|[_\-.])cascade([_\-.]|$)", re.I), "cascade"),
                   (re.compile(r"(^|[_\-.])single[_\-.]?loop([_\-.]|$)", re.I), "single-loop"))
TOPICS = ("pitch_buoyancy", "commands", "sliding", "internal", "glide_path")
RAD2DEG = 180.0 / math.pi


class DataError(Exception):
    """An expected problem with the input files (exit status 1)."""


class UsageError(Exception):
    """An expected problem with the command line (exit status 2)."""


# --------------------------------------------------------------------------------------------------
# reading

def _parse_float(text):
    """float(text) for numbers, nan and inf; raises ValueError for anything else (incl. empty)."""
    s = text.strip()
    if not s or "_" in s:
        raise ValueError(text)
    return float(s)


def _read_header(path, reader):
    try:
        header = next(reader)
    except StopIteration:
        raise DataError(f"{path}: file is empty (no header row)") from None
    header = [h.strip() for h in header]
    if header and all(_is_number(h) for h in header):
        raise DataError(f"{path}: no header row (the first line holds numbers, expected column "
                        f"names)")
    seen = set()
    for h in header:
        if h in seen:
            raise DataError(f"{path}: wrong header: column '{h}' appears twice")
        seen.add(h)
    return header


def _is_number(text):
    try:
        _parse_float(text)
        return True
    except ValueError:
        return False


def _open_csv(path):
    try:
        return open(path, newline="", encoding="utf-8-sig")
    except OSError as e:
        raise DataError(f"{path}: cannot open: {e.strerror or e}") from None


def read_trace(path, columns=PLOTTED_COLUMNS, optional=()):
    """Return {column: numpy array} for the named columns of a trace, found by name in its header
    (other columns are ignored; `optional` ones are read when present); non-finite values are
    kept (nan/inf)."""
    import numpy as np
    with _open_csv(path) as f:
        try:
            reader = csv.reader(f)
            header = _read_header(path, reader)
            missing = [c for c in columns if c not in header]
            if missing:
                raise DataError(f"{path}: wrong header: missing column(s) the plots need: "
                                f"{', '.join(missing)}")
            wanted = list(columns) + [c for c in optional if c in header and c not in columns]
            index = {c: header.index(c) for c in wanted}
            cols = {c: [] for c in wanted}
            for row in reader:
                if not row or all(not cell.strip() for cell in row):
                    continue  # blank line
                line = reader.line_num
                if len(row) != len(header):
                    raise DataError(f"{path}: line {line}: {len(row)} fields, expected "
                                    f"{len(header)} (as in the header)")
                for c, i in index.items():
                    try:
                        cols[c].append(_parse_float(row[i]))
                    except ValueError:
                        raise DataError(f"{path}: line {line}, column '{c}': not a number: "
                                        f"{row[i]!r}") from None
        except csv.Error as e:
            raise DataError(f"{path}: not a valid CSV file: {e}") from None
        except UnicodeDecodeError as e:
            raise DataError(f"{path}: not a UTF-8 text file: {e}") from None
    if not cols["t"]:
        raise DataError(f"{path}: no data rows (header only)")
    if not any(math.isfinite(v) for v in cols["t"]):
        raise DataError(f"{path}: column 't' has no finite value")
    return {c: np.asarray(v, dtype=float) for c, v in cols.items()}


def read_metrics(path):
    """Return a list of dicts (text columns as str, the others as float; empty -> nan)."""
    rows = []
    with _open_csv(path) as f:
        try:
            reader = csv.reader(f)
            header = _read_header(path, reader)
            missing = [c for c in METRICS_REQUIRED if c not in header]
            if missing:
                raise DataError(f"{path}: wrong header: missing column(s): {', '.join(missing)}")
            for row in reader:
                if not row or all(not cell.strip() for cell in row):
                    continue
                line = reader.line_num
                if len(row) != len(header):
                    raise DataError(f"{path}: line {line}: {len(row)} fields, expected "
                                    f"{len(header)} (as in the header)")
                rec = {}
                for name, cell in zip(header, row):
                    if name in METRICS_NUMERIC:
                        if not cell.strip() and name != "t_end":
                            rec[name] = float("nan")  # metric not defined for this run
                            continue
                        try:
                            rec[name] = _parse_float(cell)
                        except ValueError:
                            raise DataError(f"{path}: line {line}, column '{name}': not a number: "
                                            f"{cell!r}") from None
                    else:
                        rec[name] = cell.strip()  # text (scenario, controller, status, ...)
                rec["_line"] = line
                rows.append(rec)
        except csv.Error as e:
            raise DataError(f"{path}: not a valid CSV file: {e}") from None
        except UnicodeDecodeError as e:
            raise DataError(f"{path}: not a UTF-8 text file: {e}") from None
    return rows


class Run:
    """One trace file plus what metrics.csv says about it."""

    def __init__(self, path, scenario, controller):
        self.path = path
        self.scenario = scenario          # as in the file name (may contain the structure)
        self.controller = controller      # as in metrics.csv and the file name
        self.name, self.color = KNOWN_CONTROLLERS.get(controller.lower(),
                                                      (controller, OTHER_COLORS[0]))
        self.data = None
        self.metrics = None
        self.structure = None
        self.exit_time = None             # where the run left the envelope (None: it did not)
        self.exit_reason = None

    @property
    def label(self):
        integ = (self.metrics or {}).get("integrator", "")
        return f"{self.name} ({integ})" if integ else self.name


def assign_styles(runs):
    """Labels and colours for any number of controllers, the same in every figure: stw and vgstw
    keep STW (blue) and VGSTW (orange); the others are labelled by their name and take the next
    colours in order of first appearance. Returns the plotting order {controller: rank}."""
    seen = []
    for r in runs:
        if r.controller not in seen:
            seen.append(r.controller)
    known = [c for k in KNOWN_CONTROLLERS for c in seen if c.lower() == k]
    order = known + [c for c in seen if c not in known]
    colors = {}
    others = 0
    for c in order:
        if c.lower() in KNOWN_CONTROLLERS:
            colors[c] = KNOWN_CONTROLLERS[c.lower()][1]
        else:
            colors[c] = OTHER_COLORS[others % len(OTHER_COLORS)]
            others += 1
    for r in runs:
        r.color = colors[r.controller]
    return {c: i for i, c in enumerate(order)}


def find_runs(directory):
    """Without metrics.csv: every DIR/<scenario>_<controller>.csv (controller after the last _)."""
    runs = []
    for name in sorted(os.listdir(directory)):
        m = TRACE_NAME.match(name)
        path = os.path.join(directory, name)
        if m and name != "metrics.csv" and os.path.isfile(path):
            runs.append(Run(path, m.group("scenario"), m.group("controller")))
    return runs


def runs_from_metrics(directory, metrics, metrics_path):
    """One run per trace that metrics.csv names: row (scenario, controller) -> the file
    DIR/<scenario>_<controller>.csv, or <scenario> joined with its `structure` (either order, by
    _ - or .). A row whose trace is missing is a data error; a CSV in DIR that no row names is
    reported and skipped."""
    runs, by_path = [], {}
    for rec in metrics:
        controller = rec.get("controller", "")
        scenario = rec.get("scenario", "")
        if not controller or not scenario:
            raise DataError(f"{metrics_path}: line {rec['_line']}: empty scenario or controller")
        keys = [scenario] + sorted(_metrics_keys(rec) - {scenario})
        names = [f"{k}_{controller}.csv" for k in keys]
        found = [n for n in names if os.path.isfile(os.path.join(directory, n))]
        if not found:
            raise DataError(f"{metrics_path}: line {rec['_line']}: no trace for scenario "
                            f"'{scenario}', controller '{controller}' (expected "
                            f"{os.path.join(directory, names[0])})")
        path = os.path.join(directory, found[0])
        if path in by_path:
            warn(f"{metrics_path}: lines {by_path[path].metrics['_line']} and {rec['_line']} "
                 f"both name {found[0]}; using line {by_path[path].metrics['_line']}")
            continue
        run = Run(path, found[0][:-len(f"_{controller}.csv")], controller)
        run.metrics = rec
        by_path[path] = run
        runs.append(run)
    for name in sorted(os.listdir(directory)):
        path = os.path.join(directory, name)
        if (name.lower().endswith(".csv") and name not in ("metrics.csv", "yos.csv") and path not in by_path
                and os.path.isfile(path)):
            warn(f"{os.path.join(directory, name)}: not named by {metrics_path}; skipped")
    return runs


def _metrics_keys(rec):
    sc = rec.get("scenario", "")
    st = rec.get("structure", "")
    keys = {sc}
    if st:
        for sep in "_-.":
            keys.add(sc + sep + st)
            keys.add(st + sep + sc)
    return keys


def attach_metrics(runs, metrics, metrics_path):
    for run in runs:
        matches = [r for r in metrics if r.get("controller", "") == run.controller
                   and run.scenario in _metrics_keys(r)]
        if len(matches) > 1:
            exact = [r for r in matches if r.get("scenario") == run.scenario]
            matches = exact or matches
        if not matches:
            warn(f"{metrics_path}: no row for scenario '{run.scenario}', controller "
                 f"'{run.controller}'; no envelope mark for {os.path.basename(run.path)}")
            continue
        if len(matches) > 1:
            warn(f"{metrics_path}: {len(matches)} rows match {os.path.basename(run.path)}; using "
                 f"line {matches[0]['_line']}")
        run.metrics = matches[0]


def infer_structure(run):
    st = (run.metrics or {}).get("structure", "")
    if st:
        return st
    for pattern, name in STRUCTURE_WORDS:
        if pattern.search(run.scenario):
            return name
    return None


def infer_exit(run):
    """Set run.exit_time / exit_reason from metrics (first_exit_time, else status != ok)."""
    m = run.metrics
    if not m:
        return
    status = m.get("status", "")
    first = m.get("first_exit_time", float("nan"))
    if isinstance(first, float) and math.isfinite(first):
        run.exit_time = first
        run.exit_reason = status if status.lower() != "ok" else "left the envelope"
    elif status.lower() != "ok":
        t_end = m.get("t_end", float("nan"))
        if not math.isfinite(t_end):
            t = run.data["t"]
            t_end = float(t[finite(t)][-1])
        run.exit_time = t_end
        run.exit_reason = status or "not ok"


def warn(msg):
    print(f"{PROG}: warning: {msg}", file=sys.stderr)


# --------------------------------------------------------------------------------------------------
# plotting helpers

def finite(a):
    import numpy as np
    return np.isfinite(a)


def clean(a, scale=1.0):
    """Copy with non-finite values replaced by nan (matplotlib leaves gaps), optionally scaled."""
    import numpy as np
    out = np.array(a, dtype=float) * scale
    out[~np.isfinite(out)] = np.nan
    return out


def t_span(runs):
    import numpy as np
    lo = min(float(np.nanmin(clean(r.data["t"]))) for r in runs)
    hi = max(float(np.nanmax(clean(r.data["t"]))) for r in runs)
    return lo, hi


def tight_ylim(ax, arrays, pad=0.1):
    import numpy as np
    vals = [a[np.isfinite(a)] for a in arrays]
    vals = [v for v in vals if v.size]
    if not vals:
        return
    lo = min(float(v.min()) for v in vals)
    hi = max(float(v.max()) for v in vals)
    span = hi - lo
    if span <= 0:
        span = abs(hi) if hi != 0 else 1e-12
    ax.set_ylim(lo - pad * span, hi + pad * span)
    robust_ylim(ax, arrays)


def mark_exits(ax, runs, annotate=False):
    """Vertical line where a run left the envelope; optional text with the reason."""
    for k, run in enumerate(runs):
        if run.exit_time is None:
            continue
        xlo, xhi = ax.get_xlim()
        if not (xlo <= run.exit_time <= xhi):
            continue
        ax.axvline(run.exit_time, color=run.color, linestyle=":", linewidth=1.5,
                   label=f"{run.name} left envelope "
                         f"(t={run.exit_time:.3g} s)")
        if annotate:
            reason = run.exit_reason
            if len(reason) > 70:
                reason = reason[:67] + "..."
            right_half = run.exit_time > 0.5 * (xlo + xhi)
            ax.annotate(f"{run.name}: {reason}",
                        xy=(run.exit_time, 0.97 - 0.09 * k), xycoords=("data", "axes fraction"),
                        xytext=(-4 if right_half else 4, 0), textcoords="offset points",
                        va="top", ha="right" if right_half else "left", fontsize=8,
                        color=run.color,
                        bbox=dict(boxstyle="round,pad=0.2", fc="white", ec=run.color, alpha=0.85))


def collect_legend(axes):
    """Handles and labels of all axes, each label once."""
    seen, h2, l2 = set(), [], []
    for ax in axes:
        for h, lab in zip(*ax.get_legend_handles_labels()):
            if lab and not lab.startswith("_") and lab not in seen:
                seen.add(lab)
                h2.append(h)
                l2.append(lab)
    return h2, l2


def robust_ylim(ax, arrays, ratio=1e3):
    """A run that diverged (values growing by orders of magnitude in its last samples, e.g. the
    paper's law continued past the envelope) would flatten everything else: clip the axis to the
    1-99 % range of the values and say so."""
    import numpy as np
    vals = [a[np.isfinite(a)] for a in arrays]
    vals = np.concatenate([v for v in vals if v.size]) if any(v.size for v in vals) else None
    if vals is None or vals.size < 20:
        return
    lo, hi = np.percentile(vals, [1.0, 99.0])
    typical = max(abs(lo), abs(hi))
    if typical <= 0 or np.max(np.abs(vals)) <= ratio * typical:
        return
    span = (hi - lo) or typical
    ax.set_ylim(lo - 0.15 * span, hi + 0.15 * span)
    ax.text(0.99, 0.02, "diverging values beyond the axis", transform=ax.transAxes, ha="right",
            va="bottom", fontsize=7, color="dimgray")


def window(run, t0, t1):
    t = run.data["t"]
    return (t >= t0) & (t <= t1)


def plot_series(ax, runs, col, scale=1.0, ref=None, ref_label=None, mask_fn=None, absval=False):
    """Overlay one column of every run (and its reference); returns the plotted arrays."""
    import numpy as np
    plotted = []
    for run in runs:
        t = run.data["t"]
        y = clean(run.data[col], scale)
        if absval:
            y = np.abs(y)
        sel = mask_fn(run) if mask_fn else np.ones_like(t, dtype=bool)
        ax.plot(clean(t)[sel], y[sel], color=run.color, linewidth=1.0, label=run.label)
        plotted.append(y[sel])
    if ref:
        # The reference of the longest run, in black; another run's own reference (dashed, in its
        # colour) only where it differs from that one.
        drawn = []  # (t, r) already on the axes
        for run in sorted(runs, key=lambda r: -int(np.isfinite(r.data["t"]).sum())):
            sel = mask_fn(run) if mask_fn else np.ones_like(run.data["t"], dtype=bool)
            t = clean(run.data["t"])[sel]
            r = clean(run.data[ref], scale)[sel]
            ok = np.isfinite(t) & np.isfinite(r)
            if not ok.any():
                continue
            same = False
            for td, rd in drawn:
                okd = np.isfinite(td) & np.isfinite(rd)
                if okd.sum() >= 1:
                    base = np.interp(t[ok], td[okd], rd[okd])
                    tol = 1e-6 * max(1.0, float(np.max(np.abs(rd[okd]))))
                    if np.allclose(base, r[ok], rtol=0, atol=tol):
                        same = True
                        break
            if same:
                continue
            lab = ref_label if not drawn else f"{ref_label} ({run.name})"
            ax.plot(t, r, color="black" if not drawn else run.color, linestyle="--",
                    linewidth=1.0, label=lab)
            drawn.append((t, r))
            plotted.append(r)
    robust_ylim(ax, plotted)
    return plotted


# --------------------------------------------------------------------------------------------------
# figures

def to_pilot_units(run):
    """Net buoyancy and pump rate in cm^3 (buoyant positive), battery position in mm: the trace's
    columns rewritten in place (the figures' labels follow Units)."""
    import numpy as np
    d = run.data
    rho = d.get("rho")
    rho = rho if rho is not None and np.isfinite(rho).any() else np.full_like(d["t"], 1025.0)
    for col in ("m_em", "m_em_ref", "u_b", "delta2"):
        d[col] = -d[col] / rho * 1e6
    for col in ("r_p1", "r_p1_dot"):
        d[col] = d[col] * 1e3


class Units:
    """Axis labels of the columns whose units --pilot-units changes."""
    def __init__(self, pilot):
        self.pilot = pilot
        self.m_em = "net buoyancy [cm^3, buoyant +]" if pilot else "m_em [kg]"
        self.m_em_name = "net buoyancy (pilot units)" if pilot else "net buoyancy m_em"
        self.u_b = "pump rate [cm^3/s, buoyant +]" if pilot else "u_b [kg/s]"
        self.r_p1 = "battery position [mm]" if pilot else "r_p1 [m]"
        self.r_p1_dot = "battery speed [mm/s]" if pilot else "r_p1_dot [m/s]"


class FigureSet:
    def __init__(self, plt, scenario, runs, out_dir, fmt, dpi, tail_fraction, head_fraction,
                 units=None):
        self.units = units or Units(False)
        self.plt = plt
        self.scenario = scenario
        self.runs = runs
        self.out_dir = out_dir
        self.fmt = fmt
        self.dpi = dpi
        self.t0, self.t1 = t_span(runs)
        dur = max(self.t1 - self.t0, 1e-12)
        self.tail = (self.t1 - tail_fraction * dur, self.t1)
        self.head = (self.t0, self.t0 + head_fraction * dur)
        self.title_base = self._title_base()

    def _title_base(self):
        base = {(r.metrics or {}).get("scenario") for r in self.runs} - {None, ""}
        name = base.pop() if len(base) == 1 else self.scenario
        structures = {r.name: r.structure for r in self.runs if r.structure}
        title = f"Scenario '{name}'"
        if structures:
            vals = set(structures.values())
            if len(vals) == 1:
                title += f", structure '{vals.pop()}'"
            else:
                title += ", structure " + ", ".join(
                    f"{c}: '{s}'" for c, s in sorted(structures.items()))
        if name != self.scenario:
            title += f" [{self.scenario}]"
        return title

    def new(self, nrows, ncols, topic, height=3.0, width=6.5, **kw):
        fig, axes = self.plt.subplots(nrows, ncols, figsize=(width * ncols, height * nrows + 1.3),
                                      squeeze=False, **kw)
        fig.suptitle(f"{self.title_base}: {topic}", fontsize=12)
        return fig, axes

    def save(self, fig, topic):
        # One legend for the whole figure, under the title: the panels stay free of boxes.
        handles, labels = collect_legend(fig.axes)
        height = fig.get_figheight()
        top = 1.0 - 0.45 / height
        if handles:
            ncol = min(len(handles), 4)
            rows = -(-len(handles) // ncol)
            fig.legend(handles, labels, loc="upper center", ncol=ncol, fontsize=8,
                       bbox_to_anchor=(0.5, top), frameon=False)
            top -= (0.05 + 0.17 * rows) / height
        fig.tight_layout(rect=(0, 0, 1, top))
        path = os.path.join(self.out_dir, f"{self.scenario}_{topic}.{self.fmt}")
        try:
            fig.savefig(path, dpi=self.dpi)
        except OSError as e:
            raise DataError(f"{path}: cannot write: {e.strerror or e}") from None
        finally:
            self.plt.close(fig)
        return path

    def finish_time_axis(self, ax, ylabel, annotate=False, window_name=None):
        ax.set_xlabel("t [s]")
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
        mark_exits(ax, self.runs, annotate=annotate)
        if window_name:
            import numpy as np
            start = ax.get_xlim()[0]
            ended = [r for r in self.runs if float(np.nanmax(clean(r.data["t"]))) < start]
            for r in ended:
                ax.text(0.01, 0.02 + 0.08 * self.runs.index(r),
                        f"{r.name}: trace ends before this window",
                        transform=ax.transAxes, fontsize=8, color=r.color)

    # ----------------------------------------------------------------------------------------------
    def pitch_buoyancy(self):
        fig, ax = self.new(2, 2, "pitch and net buoyancy (cf. paper Figs. 2, 5, 8a)")
        a = ax[0][0]
        plot_series(a, self.runs, "theta", RAD2DEG, ref="theta_ref", ref_label="theta_ref")
        a.set_title("pitch angle theta")
        a.set_xlim(self.t0, self.t1)
        self.finish_time_axis(a, "theta [deg]", annotate=True)

        a = ax[0][1]
        tail = lambda r: window(r, *self.tail)
        arrays = []
        for run in self.runs:
            sel = tail(run)
            err = clean(run.data["theta"] - run.data["theta_ref"], RAD2DEG)[sel]
            a.plot(clean(run.data["t"])[sel], err, color=run.color, linewidth=1.0, label=run.label)
            arrays.append(err)
        a.axhline(0.0, color="black", linewidth=0.8, linestyle="--")
        a.set_xlim(*self.tail)
        tight_ylim(a, arrays)
        a.set_title("tracking error theta - theta_ref, last part of the run")
        self.finish_time_axis(a, "theta - theta_ref [deg]", window_name="tail")

        a = ax[1][0]
        plot_series(a, self.runs, "m_em", ref="m_em_ref", ref_label="m_em_ref")
        a.set_title(self.units.m_em_name)
        a.set_xlim(self.t0, self.t1)
        self.finish_time_axis(a, self.units.m_em)

        a = ax[1][1]
        arrays = plot_series(a, self.runs, "m_em", ref="m_em_ref", ref_label="m_em_ref",
                             mask_fn=lambda r: window(r, *self.head))
        a.set_xlim(*self.head)
        tight_ylim(a, arrays)
        a.set_title(f"{self.units.m_em_name}, first part of the run")
        self.finish_time_axis(a, self.units.m_em)
        return self.save(fig, "pitch_buoyancy")

    def _full_and_tail(self, ax_full, ax_tail, col, ylabel, name, band_key=None,
                       overlay=None, overlay_label=None, annotate=False):
        import numpy as np
        plot_series(ax_full, self.runs, col)
        if overlay:
            self._overlay(ax_full, overlay, overlay_label)
        ax_full.set_xlim(self.t0, self.t1)
        ax_full.set_title(f"{name}")
        self.finish_time_axis(ax_full, ylabel, annotate=annotate)

        # Last part of the run, tight y-range. If the controllers differ by more than a factor 20
        # there, show |value| on a log axis so that both bands stay visible.
        tail = lambda r: window(r, *self.tail)
        peaks = []
        for run in self.runs:
            y = clean(run.data[col])[tail(run)]
            y = np.abs(y[np.isfinite(y)])
            if y.size and y.max() > 0:
                peaks.append(float(y.max()))
        use_log = len(peaks) > 1 and max(peaks) / min(peaks) > 20.0
        arrays = plot_series(ax_tail, self.runs, col, mask_fn=tail, absval=use_log)
        ax_tail.set_xlim(*self.tail)
        if use_log:
            ax_tail.set_yscale("log")
            ylab = f"|{ylabel.split(' [')[0]}| [{ylabel.split(' [')[1]}" if " [" in ylabel \
                else f"|{ylabel}|"
        else:
            tight_ylim(ax_tail, arrays)
            ylab = ylabel
        if band_key:
            for run in self.runs:
                if not np.isfinite(clean(run.data[col])[tail(run)]).any():
                    continue
                band = (run.metrics or {}).get(band_key, float("nan"))
                if isinstance(band, float) and math.isfinite(band) and band > 0:
                    lab = f"{run.name} {band_key} = {band:.3g}"
                    ax_tail.axhline(band, color=run.color, linestyle="--", linewidth=0.8,
                                    label=lab)
                    if not use_log:
                        ax_tail.axhline(-band, color=run.color, linestyle="--", linewidth=0.8)
        ax_tail.set_title(f"{name}, last part of the run" + (" (log |.|)" if use_log else ""))
        self.finish_time_axis(ax_tail, ylab, window_name="tail")

    def _overlay(self, ax, col, label):
        """Disturbance in the same units (only if it is not identically zero)."""
        import numpy as np
        for run in self.runs:
            d = clean(run.data[col])
            if np.any(np.nan_to_num(d) != 0):
                ax.plot(clean(run.data["t"]), d, color=run.color, linewidth=0.8, alpha=0.6,
                        linestyle=":", label=f"{label} ({run.name})")

    def commands(self):
        fig, ax = self.new(2, 2, "control commands (cf. paper Figs. 3, 6, 8b)")
        self._full_and_tail(ax[0][0], ax[0][1], "w1", "w1 [m/s^2]",
                            "moving-mass acceleration command w1 (u1)", overlay="delta1",
                            overlay_label="disturbance delta1", annotate=True)
        self._full_and_tail(ax[1][0], ax[1][1], "u_b", self.units.u_b,
                            "ballast rate command u_b (u2)",
                            overlay="delta2", overlay_label="disturbance delta2")
        return self.save(fig, "commands")

    def sliding(self):
        fig, ax = self.new(2, 2, "sliding variables (cf. paper Figs. 4, 7, 9)")
        self._full_and_tail(ax[0][0], ax[0][1], "s1", "s1 [rad/s]", "pitch sliding variable s1",
                            band_key="s1_band", annotate=True)
        self._full_and_tail(ax[1][0], ax[1][1], "s2", "s2 [kg]", "buoyancy sliding variable s2",
                            band_key="s2_band")
        return self.save(fig, "sliding")

    def internal(self):
        fig, ax = self.new(3, 2, "internal states (not shown in the paper)", height=2.8)
        panels = [
            (ax[0][0], "r_p1", 1.0, self.units.r_p1, "moving-mass position r_p1"),
            (ax[0][1], "r_p1_dot", 1.0, self.units.r_p1_dot, "moving-mass speed r_p1_dot"),
            (ax[1][0], "V", 1.0, "V [m/s]", "speed V"),
            (ax[1][1], "v1", 1.0, "v1 [m/s]", "surge velocity v1 (envelope: v1 > 0)"),
            (ax[2][0], "alpha", RAD2DEG, "alpha [deg]", "angle of attack alpha"),
            (ax[2][1], "xi", RAD2DEG, "xi [deg]", "glide angle xi"),
        ]
        for k, (a, col, scale, ylabel, title) in enumerate(panels):
            plot_series(a, self.runs, col, scale)
            if col == "v1":
                a.axhline(0.0, color="red", linewidth=0.8, linestyle="--", label="v1 = 0")
            a.set_xlim(self.t0, self.t1)
            a.set_title(title)
            self.finish_time_axis(a, ylabel, annotate=(k == 0))
        return self.save(fig, "internal")

    def glide_path(self):
        import numpy as np
        fig = self.plt.figure(figsize=(13.0, 7.3))
        fig.suptitle(f"{self.title_base}: glide path, depth and vertical speed", fontsize=12)
        grid = fig.add_gridspec(2, 2, width_ratios=(1.3, 1.0))
        a = fig.add_subplot(grid[:, 0])
        for run in self.runs:
            x, z, t = clean(run.data["x"]), clean(run.data["z"]), clean(run.data["t"])
            a.plot(x, z, color=run.color, linewidth=1.2, label=run.label)
            ok = np.isfinite(x) & np.isfinite(z)
            if ok.any():
                i0 = int(np.argmax(ok))
                a.plot(x[i0], z[i0], "o", color=run.color, markersize=5)
            if run.exit_time is not None:
                cand = ok & np.isfinite(t)
                if cand.any():
                    idx = np.where(cand)[0]
                    i = int(idx[np.argmin(np.abs(t[idx] - run.exit_time))])
                    a.plot(x[i], z[i], "X", color=run.color, markersize=10, markeredgecolor="k",
                           label=f"{run.name} left envelope "
                                 f"(t={run.exit_time:.3g} s)")
        a.set_xlabel("x [m] (horizontal)")
        a.set_ylabel("z [m] (depth, positive down)")
        a.set_aspect("equal", adjustable="datalim")  # the glide angle as flown: equal scales
        if not a.yaxis_inverted():
            a.invert_yaxis()
        a.grid(True, alpha=0.3)
        a.set_title("depth z against horizontal position x (o = start, equal scales)")

        d = fig.add_subplot(grid[0, 1])
        plot_series(d, self.runs, "z")
        if not d.yaxis_inverted():
            d.invert_yaxis()
        d.set_xlim(self.t0, self.t1)
        d.set_title("depth z")
        self.finish_time_axis(d, "z [m] (down)")

        w = fig.add_subplot(grid[1, 1])
        for run in self.runs:
            t, z = clean(run.data["t"]), clean(run.data["z"])
            ok = np.isfinite(t) & np.isfinite(z)
            if ok.sum() >= 2:  # the depth rate over ground, in cm/s
                w.plot(t[ok], np.gradient(z[ok], t[ok]) * 100.0, color=run.color, linewidth=1.0,
                       label=run.label)
        w.axhline(0.0, color="black", linewidth=0.8)
        w.set_xlim(self.t0, self.t1)
        w.set_title("vertical speed dz/dt (sinking positive)")
        self.finish_time_axis(w, "dz/dt [cm/s]")
        return self.save(fig, "glide_path")


# --------------------------------------------------------------------------------------------------
# command line

class _Parser(argparse.ArgumentParser):
    def error(self, message):
        self.print_usage(sys.stderr)
        print(f"{PROG}: error: {message}", file=sys.stderr)
        sys.exit(2)


def make_parser():
    p = _Parser(
        prog=PROG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
        description="Plot the CSV traces written by aug_sim: for every scenario, every "
                    "controller\nin metrics.csv overlaid, one multi-panel figure per topic.",
        epilog="Input: DIR/metrics.csv, whose rows (scenario, controller) name the traces\n"
               "DIR/<scenario>_<controller>.csv (with --no-metrics: every such file, the "
               "controller\nafter the last '_'). Columns are found by name in the headers.\n"
               "Output, per scenario: <scenario>_pitch_buoyancy, _commands, _sliding, _internal "
               "and\n_glide_path, with the chosen extension. Runs that left the envelope "
               "(metrics.csv status\nnot 'ok', or a finite first_exit_time) are marked with a "
               "dotted vertical line.\n"
               "Exit status: 0 ok, 1 data error, 2 usage error, 3 matplotlib missing.")
    p.add_argument("dir", metavar="DIR", help="folder with the traces and metrics.csv")
    p.add_argument("--out", metavar="FIGDIR",
                   help="folder for the figures (created if needed; default: DIR/figures)")
    p.add_argument("--scenario", metavar="NAME", nargs="+", action="extend", default=None,
                   help="plot only these scenarios (the <scenario> part of the trace file "
                        "names); may be repeated; default: every scenario found")
    p.add_argument("--format", default="png", choices=("png", "svg", "pdf"),
                   help="image format (default: png)")
    p.add_argument("--dpi", type=int, default=110, help="resolution of raster images (default: 110)")
    p.add_argument("--tail-fraction", type=float, default=0.25, metavar="F",
                   help="the 'last part of the run' panels cover the last F of the "
                        "scenario's time span (default: 0.25; the m_em zoom always shows the "
                        "first 10%%)")
    p.add_argument("--pilot-units", action="store_true",
                   help="net buoyancy and pump rate in cm^3 and cm^3/s (buoyant positive), "
                        "battery position in mm")
    p.add_argument("--no-metrics", action="store_true",
                   help="do not require DIR/metrics.csv (no envelope marks, no band lines)")
    return p


def run(argv):
    args = make_parser().parse_args(argv)
    directory = args.dir
    if not os.path.exists(directory):
        raise UsageError(f"{directory}: no such directory")
    if not os.path.isdir(directory):
        raise UsageError(f"{directory}: not a directory")
    if not 0.0 < args.tail_fraction <= 1.0:
        raise UsageError("--tail-fraction must be in (0, 1]")
    if args.dpi <= 0:
        raise UsageError("--dpi must be positive")

    metrics_path = os.path.join(directory, "metrics.csv")
    if os.path.exists(metrics_path):
        runs = runs_from_metrics(directory, read_metrics(metrics_path), metrics_path)
        if not runs:
            raise DataError(f"{metrics_path}: no runs listed, so no traces (one row per trace "
                            f"<scenario>_<controller>.csv expected)")
    else:
        runs = find_runs(directory)
        if not runs:
            raise DataError(f"{directory}: no traces (expected metrics.csv and files named "
                            f"<scenario>_<controller>.csv)")
        if not args.no_metrics:
            raise DataError(f"{metrics_path}: missing (aug_sim writes it next to the traces and "
                            f"it names them; use --no-metrics to plot every "
                            f"<scenario>_<controller>.csv without it)")
    scenarios = sorted({r.scenario for r in runs})
    if args.scenario:
        unknown = [s for s in args.scenario if s not in scenarios]
        if unknown:
            raise UsageError(f"unknown scenario(s): {', '.join(unknown)} (traces in {directory}: "
                             f"{', '.join(scenarios)})")
        scenarios = [s for s in scenarios if s in args.scenario]
        runs = [r for r in runs if r.scenario in scenarios]

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import numpy  # noqa: F401  (a dependency of python3-matplotlib)
    except ImportError as e:
        print(f"{PROG}: error: matplotlib is not available to {sys.executable} ({e}); "
              f"install python3-matplotlib: scripts/install-deps.sh --plots", file=sys.stderr)
        return 3

    for r in runs:
        r.data = read_trace(r.path, PLOTTED_COLUMNS, OPTIONAL_COLUMNS)
        if args.pilot_units:
            to_pilot_units(r)
    for r in runs:
        r.structure = infer_structure(r)
        infer_exit(r)
    order = assign_styles(runs)

    out_dir = args.out or os.path.join(directory, "figures")
    try:
        os.makedirs(out_dir, exist_ok=True)
    except OSError as e:
        raise DataError(f"{out_dir}: cannot create the figure folder: {e.strerror or e}") from None

    for sc in scenarios:
        sruns = sorted((r for r in runs if r.scenario == sc), key=lambda r: order[r.controller])
        figs = FigureSet(plt, sc, sruns, out_dir, args.format, args.dpi, args.tail_fraction, 0.1,
                         Units(args.pilot_units))
        for topic in TOPICS:
            print(getattr(figs, topic)())
    return 0


def main(argv=None):
    try:
        return run(sys.argv[1:] if argv is None else argv)
    except UsageError as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return 2
    except DataError as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":
    sys.exit(main())
