"""Reading a hywave run directory (docs/design.md section 5, output contract).

A run directory DIR holds
  gauges.csv    header ``t,<gauge names>``, one row per sample, eta in m
  theory.csv    optional, same header and times: the case's wave theory at
                each gauge, evaluated without the ramp
  summary.json  run statistics; may carry ``name`` and
                ``gauges: [{"name": ..., "x": ...}, ...]``

Every failure raises RunDataError with a message that names the file, so the
command-line scripts can print it and exit non-zero.
"""

import json
import os
import warnings

import numpy as np


class RunDataError(Exception):
    """A run directory file is missing, empty or malformed."""


class GaugeRecords:
    """Time series of several gauges sharing one time base.

    Attributes: ``path`` (the CSV read), ``t`` (1-D array, s), ``names``
    (gauge names in file order) and ``eta`` (dict name -> 1-D array, m).
    """

    def __init__(self, path, t, names, eta):
        self.path = path
        self.t = t
        self.names = names
        self.eta = eta

    def __getitem__(self, name):
        if name not in self.eta:
            raise RunDataError("%s: no gauge '%s' (columns: %s)"
                               % (self.path, name, ", ".join(self.names)))
        return self.eta[name]

    def __contains__(self, name):
        return name in self.eta


def read_gauge_csv(path):
    """Read a ``t,<names>`` CSV (gauges.csv or theory.csv) into GaugeRecords."""
    if not os.path.isfile(path):
        raise RunDataError("%s: file not found" % path)
    with open(path) as f:
        header = f.readline().strip()
    if not header:
        raise RunDataError("%s: file is empty (no header line)" % path)
    columns = [c.strip() for c in header.split(",")]
    if columns[0] != "t" or len(columns) < 2:
        raise RunDataError("%s: header must be 't,<gauge names>', got '%s'"
                           % (path, header))
    try:
        with warnings.catch_warnings():     # header only: reported below
            warnings.simplefilter("ignore", UserWarning)
            data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    except ValueError as e:
        raise RunDataError("%s: cannot parse numbers (%s)" % (path, e))
    if data.shape[0] == 0:
        raise RunDataError("%s: header only, no samples" % path)
    if data.shape[1] != len(columns):
        raise RunDataError("%s: %d columns in header but %d in the rows"
                           % (path, len(columns), data.shape[1]))
    names = columns[1:]
    eta = {name: data[:, i + 1] for i, name in enumerate(names)}
    return GaugeRecords(path, data[:, 0], names, eta)


def read_gauges(run_dir):
    """The numerical gauges of a run: DIR/gauges.csv."""
    return read_gauge_csv(os.path.join(run_dir, "gauges.csv"))


def read_theory(run_dir, required=False):
    """DIR/theory.csv, or None when absent (unless ``required``)."""
    path = os.path.join(run_dir, "theory.csv")
    if not os.path.isfile(path) and not required:
        return None
    return read_gauge_csv(path)


def read_summary(run_dir):
    """DIR/summary.json as a dict; {} when absent (it is optional here)."""
    path = os.path.join(run_dir, "summary.json")
    if not os.path.isfile(path):
        return {}
    try:
        with open(path) as f:
            return json.load(f)
    except ValueError as e:
        raise RunDataError("%s: invalid JSON (%s)" % (path, e))


def case_name(summary):
    """The case name recorded in summary.json, or None."""
    for key in ("name", "case", "case_name"):
        value = summary.get(key)
        if isinstance(value, str) and value:
            return value
    return None


def gauge_positions(summary):
    """Gauge x positions from summary.json ``gauges: [{name, x}]``: dict."""
    positions = {}
    for entry in summary.get("gauges", []) or []:
        if isinstance(entry, dict) and "name" in entry and "x" in entry:
            positions[str(entry["name"])] = float(entry["x"])
    return positions


def parse_list(text, kind=str):
    """Split a comma-separated command-line value: 'g1,g2' -> ['g1', 'g2']."""
    return [kind(item.strip()) for item in text.split(",") if item.strip()]


def read_vtu(path):
    """An ASCII particle .vtu written by hywave (fields/sph_*.vtu): dict of 1-D arrays,
    every point-data array by name plus ``x`` and ``z`` (the points are (x, 0, z))."""
    import re
    try:
        s = open(path).read()
    except OSError as e:
        raise RunDataError("%s: cannot read (%s)" % (path, e))
    out = {}
    for m in re.finditer(r'<DataArray[^>]*Name="([^"]+)"[^>]*>(.*?)</DataArray>', s, re.S):
        out[m.group(1)] = np.array(m.group(2).split(), dtype=float)
    m = re.search(r"<Points>\s*<DataArray[^>]*>(.*?)</DataArray>", s, re.S)
    if not m:
        raise RunDataError("%s: no <Points>" % path)
    xyz = np.array(m.group(1).split(), dtype=float).reshape(-1, 3)
    out["x"], out["z"] = xyz[:, 0], xyz[:, 2]
    return out
