#!/usr/bin/python3
"""Self-test of the post-processing tools on synthetic records.

  selftest.py [--keep DIR]

Builds records whose answers are known, writes them as fake run directories
and checks that the library functions and the command-line scripts recover
them:
  * Stokes-2 wave, 3 % too high and 0.05 T late: MAE_a ~ 3 %, MAE_p ~ 5 %
  * incident + 10 % reflected wave at four gauges: Kr ~ 0.10 (within 0.01);
    the height envelope of a partial standing wave
  * the measured bar records, shifted by a known time, as a fake run:
    shift recovered within 5 ms and nRMS ~ 0
  * plot_gauges.py writes a figure, and fails cleanly on missing/empty data
  * an irregular sea 4 % too high and 0.1 s late: Hs ratio 1.04, r_max = 1 at lag 0.1 s
  * incident and reflected waves and a PTO's power: the capture-width ratio (owc_capture.py)
  * an incident wave decaying 0.3 % per metre with a 5 % reflection at five gauges: the
    decay from the split (sph_wave_decay.py, within 0.01 % per metre)
  * a budget's works and energies: each term's decay rate (sph_budget.py)
  * Mansard & Funke's three-gauge split (reflection.py) of a regular wave with a 20 %
    reflection, and of an irregular sea reflected at 30 %: K_r within 0.002; its own
    --selftest (regular waves at K_r 0, 0.2, 0.5 and a few-component sea, with noise:
    K_r within 0.005, H_i within 0.5 %; poorly placed triplets flagged; the command line)
  * a damped oscillation: its period and decay (sph_standing_wave.py); the exact
    hydrostatic column and a corner 1 % high (sph_hydrostatic.py)
  * a 3D surface .vts in ASCII and compressed Float32, and its .pvd (runio.read_vts,
    read_pvd): the values written, shaped (ny, nx); a .vtu and a layered extent refused;
  * fields in ASCII and appended raw binary .vtu (runio.read_vtu): the values written,
    bit for bit in binary; truncated or other encodings refused
  * whalin.py and berkhoff.py (the 3D shoals against their data) pass their own
    --selftest: harmonic amplitudes within 1e-6 m, heights within 1e-4
Exits 1 when any check fails.
"""

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

import bar_compare
import selfcheck
import wavemetrics

TOOLS = os.path.dirname(os.path.abspath(__file__))
CHECKS = selfcheck.Checks(48, digits=5)
check, check_true = CHECKS.near, CHECKS.true
FAILURES = CHECKS.failures


def run_tool(script, *args):
    """Run a tool script with this interpreter: (returncode, stdout, stderr)."""
    proc = subprocess.run([sys.executable, os.path.join(TOOLS, script)]
                          + [str(a) for a in args],
                          capture_output=True, text=True)
    return proc.returncode, proc.stdout, proc.stderr


def write_run(run_dir, t, columns, theory=None, summary=None):
    """Write gauges.csv (and theory.csv, summary.json) like the solver."""
    os.makedirs(run_dir, exist_ok=True)
    selfcheck.write_csv(os.path.join(run_dir, "gauges.csv"), t, columns, fmt="%.9g")
    if theory is not None:
        selfcheck.write_csv(os.path.join(run_dir, "theory.csv"), t, theory, fmt="%.9g")
    if summary is not None:
        with open(os.path.join(run_dir, "summary.json"), "w") as f:
            json.dump(summary, f)


# ---------------------------------------------------------------------------

def stokes2(t, x, height, period, depth):
    """Second-order Stokes elevation (crest at x = 0, t = 0)."""
    k = wavemetrics.dispersion_wavenumber(period, depth)
    a = height / 2
    kd = k * depth
    a2 = (k * a * a / 4) * math.cosh(kd) * (2 + math.cosh(2 * kd)) \
        / math.sinh(kd) ** 3
    theta = k * x - 2 * math.pi / period * t
    return a * np.cos(theta) + a2 * np.cos(2 * theta)


def test_regular_wave_errors(work):
    """3 % height and 0.05 T phase errors against a Stokes-2 theory."""
    print("\n-- MAE_a / MAE_p (Stokes-2, H 0.1 m, T 2 s, d 0.66 m)")
    period, height, depth = 2.0, 0.1, 0.66
    lag = 0.05 * period
    # a sampling interval that does not divide the lag, to test the
    # parabolic crest refinement and the interpolated crossings
    for dt in (0.01, 0.0137):
        t = np.arange(0.0, 30.0 + 1e-9, dt)
        ramp = np.clip(t / 4.0, 0.0, 1.0)          # like the solver's ramp
        theory = {x: stokes2(t, x, height, period, depth) for x in (20, 25)}
        num = {x: 1.03 * ramp * stokes2(t - lag, x, height, period, depth)
               for x in (20, 25)}
        res = wavemetrics.regular_wave_errors(t, num[25], t, theory[25],
                                              period)
        check("MAE_a, dt %g s" % dt, res["mae_a"], 0.03, 0.001)
        check("MAE_p, dt %g s" % dt, res["mae_p"], 0.05, 0.001)
        check("mean lag [s], dt %g s" % dt, res["mean_lag"], lag, 0.002)
    # the last crest before t_end counts only when its wave is whole
    check_true("4-5 whole waves in the last 5 periods",
               res["n_waves"] in (4, 5), "%d waves" % res["n_waves"])

    run_dir = os.path.join(work, "stokes")
    write_run(run_dir, t, {"g20": num[20], "g25": num[25]},
              theory={"g20": theory[20], "g25": theory[25]},
              summary={"name": "synthetic_stokes2",
                       "gauges": [{"name": "g20", "x": 20.0},
                                  {"name": "g25", "x": 25.0}]})
    rc, out, err = run_tool("wavemetrics.py", run_dir, "--gauge", "g25",
                            "--period", period, "--window", 20, 30, "--json")
    check_true("wavemetrics.py --json runs", rc == 0, err.strip())
    if rc == 0:
        res = json.loads(out)
        check("CLI MAE_a (window 20-30 s)", res["mae_a"], 0.03, 0.001)
        check("CLI MAE_p (window 20-30 s)", res["mae_p"], 0.05, 0.001)
        # the same theory given as another run's gauge record (--reference)
        ref_dir = os.path.join(work, "stokes_reference")
        write_run(ref_dir, t, {"g20": theory[20], "g25": theory[25]},
                  summary={"name": "synthetic_reference",
                           "gauges": [{"name": "g20", "x": 20.0},
                                      {"name": "g25", "x": 25.0}]})
        rc, out, err = run_tool("wavemetrics.py", run_dir, "--gauge", "g25",
                                "--period", period, "--window", 20, 30,
                                "--reference", ref_dir, "--json")
        check_true("wavemetrics.py --reference runs", rc == 0, err.strip())
        if rc == 0:
            ref = json.loads(out)
            check("--reference MAE_a = theory.csv's", ref["mae_a"], res["mae_a"], 1e-12)
            check("--reference MAE_p = theory.csv's", ref["mae_p"], res["mae_p"], 1e-12)
        rc, out, err = run_tool("wavemetrics.py", run_dir, "--gauge", "g30",
                                "--period", period, "--reference", ref_dir)
        check_true("--reference without the gauge is an error naming it",
                   rc == 1 and "no gauge 'g30'" in err, err.strip())
    exact = wavemetrics.regular_wave_errors(t, theory[25], t, theory[25],
                                            period)
    check("MAE_a + MAE_p of the theory itself", exact["mae_a"]
          + exact["mae_p"], 0.0, 1e-9)
    return run_dir


def test_reflection(work):
    """Incident + 10 % reflected wave, with a bound harmonic and noise."""
    print("\n-- reflection (T 2 s, d 0.66 m, Kr 0.10)")
    period, depth, a_inc, kr, phase = 2.0, 0.66, 0.05, 0.10, 1.1
    k = wavemetrics.dispersion_wavenumber(period, depth)
    omega = 2 * math.pi / period
    t = np.arange(0.0, 30.0 + 1e-9, 0.01)
    positions = [20.0, 20.37, 20.81, 21.5]
    rng = np.random.default_rng(1980)
    records = {}
    for n, x in enumerate(positions):
        records["r%d" % n] = (a_inc * np.cos(omega * t - k * x)
                              + kr * a_inc * np.cos(omega * t + k * x + phase)
                              + 0.004 * np.cos(2 * (omega * t - k * x))
                              + 0.0005 * rng.standard_normal(len(t)))
    window = (10.3, 29.9)       # not a whole number of periods on purpose
    res = wavemetrics.reflection_coefficient(t, list(records.values()),
                                             positions, period, k, window)
    check("Kr", res["kr"], kr, 0.01)
    check("incident amplitude [m]", res["incident_amplitude"], a_inc, 0.001)

    run_dir = os.path.join(work, "flume")
    write_run(run_dir, t, records, summary={
        "gauges": [{"name": n, "x": x} for n, x in zip(records, positions)]})
    rc, out, err = run_tool("wavemetrics.py", run_dir, "--reflection",
                            "--gauges", ",".join(records), "--period", period,
                            "--depth", depth, "--window", *window, "--json")
    check_true("wavemetrics.py --reflection (x from summary)", rc == 0,
               err.strip())
    if rc == 0:
        check("CLI Kr", json.loads(out)["kr"], kr, 0.01)

    # envelope of a linear partial standing wave: H(x) = 2 |A(x)|
    xs = np.linspace(20.0, 23.0, 13)
    lin = [a_inc * np.cos(omega * t - k * x)
           + kr * a_inc * np.cos(omega * t + k * x + phase) for x in xs]
    env = wavemetrics.height_envelope(t, lin, xs, window)
    expected = 2 * np.abs(a_inc * np.exp(-1j * k * xs)
                          + kr * a_inc * np.exp(1j * (k * xs + phase)))
    worst = np.max(np.abs(np.array(env["height"]) - expected) / expected)
    check("envelope height, worst relative error", worst, 0.0, 0.005)


def periodic_fit(t, eta, period, harmonics=5):
    """Least-squares Fourier series of a record: callable eta(t)."""
    omega = 2 * math.pi / period

    def basis(tt):
        cols = [np.ones_like(tt)]
        for m in range(1, harmonics + 1):
            cols += [np.cos(m * omega * tt), np.sin(m * omega * tt)]
        return np.column_stack(cols)

    coef, *_ = np.linalg.lstsq(basis(t), eta, rcond=None)
    return lambda tt: basis(tt) @ coef


def test_bar(work):
    """The measured records shifted by a known time form a fake run."""
    print("\n-- bar comparison (measured data as a fake run)")
    data_dir = bar_compare.default_data_dir()
    measured = bar_compare.read_measured(data_dir)
    shift = -5.4321             # sim time = measured time + shift
    t_end = max(tm[-1] for tm, _ in measured.values()) + shift \
        + 0.4 * bar_compare.PERIOD
    # digitised records have kinks at every sample; a fine sampling keeps the
    # linear re-interpolation error at those kinks well below 0.1 %
    dt = 0.001
    t = np.arange(0.0, t_end, dt)
    columns = {}
    for k, (tm, em) in measured.items():
        # the digitised samples inside their window (one sample more each
        # side, so interpolating near the ends stays exact), a periodic
        # extension elsewhere (so only the true shift matches exactly)
        eta = periodic_fit(tm, em, bar_compare.PERIOD)(t - shift)
        inside = (t - shift >= tm[0] - dt) & (t - shift <= tm[-1] + dt)
        eta[inside] = np.interp(t[inside] - shift, tm, em)
        columns["g%d" % k] = eta
    run_dir = os.path.join(work, "bar")
    write_run(run_dir, t, columns, summary={"name": "synthetic_bar"})
    other_dir = os.path.join(work, "bar_other")
    write_run(other_dir, t, {n: 1.1 * e for n, e in columns.items()})

    res = bar_compare.compare_run(run_dir, measured)
    check("fitted shift [s]", res["shift"], shift, 0.005)
    worst = max(g["nrms"] for g in res["gauges"])
    check("worst nRMS of the exact data", worst, 0.0, 0.002)
    check("worst own-shift nRMS of the exact data",
          max(g["nrms_own_shift"] for g in res["gauges"]), 0.0, 0.002)
    check("gauge 7's own shift [s]", res["gauges"][3]["own_shift"], shift, 0.005)

    png = os.path.join(work, "bar.png")
    rc, out, err = run_tool("bar_compare.py", run_dir, "--data", data_dir,
                            "--png", png, "--label", "exact",
                            "--other", other_dir, "--other-label", "x1.1")
    check_true("bar_compare.py runs", rc == 0, err.strip())
    if rc == 0:
        with open(os.path.join(run_dir, "bar_compare.json")) as f:
            report = json.load(f)
        check("CLI shift [s]", report["shift"], shift, 0.005)
        check_true("other run scored worse",
                   report["other"]["mean_nrms"] > report["mean_nrms"],
                   "%.2f %% vs %.2f %%" % (100 * report["other"]["mean_nrms"],
                                           100 * report["mean_nrms"]))
        check_true("bar figure written", os.path.getsize(png) > 10000, png)
        print(out.rstrip())


def test_plot_gauges(work, stokes_dir):
    """Figure from a run; clean failures for missing and empty data."""
    print("\n-- plot_gauges.py")
    rc, out, err = run_tool("plot_gauges.py", stokes_dir)
    png = os.path.join(stokes_dir, "gauges.png")
    check_true("default DIR/gauges.png", rc == 0 and os.path.isfile(png),
               err.strip() or png)
    rc, out, err = run_tool("plot_gauges.py", stokes_dir, "--gauges", "g25",
                            "--tmin", 10, "--tmax", 20, "--png",
                            os.path.join(work, "g25.png"))
    check_true("--gauges/--tmin/--tmax/--png", rc == 0, err.strip())
    rc, out, err = run_tool("plot_gauges.py", os.path.join(work, "nowhere"))
    check_true("missing gauges.csv -> non-zero exit",
               rc != 0 and "gauges.csv" in err, err.strip())
    empty = os.path.join(work, "empty")
    os.makedirs(empty)
    with open(os.path.join(empty, "gauges.csv"), "w") as f:
        f.write("t,g1\n")
    rc, out, err = run_tool("plot_gauges.py", empty)
    check_true("header-only gauges.csv -> non-zero exit",
               rc != 0 and "no samples" in err, err.strip())
    rc, out, err = run_tool("plot_gauges.py", stokes_dir, "--gauges", "g99")
    check_true("unknown gauge -> non-zero exit", rc != 0, err.strip())
    for script in ("plot_gauges.py", "wavemetrics.py", "bar_compare.py"):
        rc, out, err = run_tool(script, "--help")
        check_true("%s --help" % script, rc == 0 and "usage" in out)


def test_irregular(work):
    """irregular_compare.py: a known scale and lag of a random sea are recovered."""
    import irregular_compare
    rng = np.random.default_rng(3)
    t = np.arange(0.0, 60.0, 0.01)
    f = np.linspace(0.3, 1.2, 40)
    amp = 0.01 * np.exp(-((f - 0.5) / 0.12) ** 2)
    ph = rng.uniform(0, 2 * math.pi, f.size)
    def sea(tt):
        return np.sum(amp[:, None] * np.cos(2 * math.pi * f[:, None] * tt[None, :]
                                            + ph[:, None]), axis=0)
    run = os.path.join(work, "irregular")
    write_run(run, t, {"g15": 1.04 * sea(t - 0.1)}, theory={"g15": sea(t)})
    res, _ = irregular_compare.compare(run, "g15", (20.0, 60.0))
    check("irregular: Hs ratio", res["hs_ratio"], 1.04, 0.002)
    check("irregular: lag [s]", res["lag_s"], 0.1, 0.011)
    check("irregular: r_max", res["r_max"], 1.0, 1e-3)
    check_true("irregular: r(0) < r_max", res["r"] < res["r_max"])
    rc, out, err = run_tool("irregular_compare.py", run, "--gauge", "g15",
                            "--window", 20, 60)
    check_true("irregular_compare.py runs and writes its figure",
               rc == 0 and os.path.isfile(os.path.join(run, "irregular_g15.png")), err.strip())


def test_validation_tables(work, stokes_dir):
    """validation_tables.py: case 6 against theory and against the FNPF-only run; the
    reference here is the theory itself, so both columns must agree."""
    print("\n-- validation_tables.py (case 6 against theory and against case 10)")
    import shutil
    out = os.path.join(work, "tables")
    shutil.copytree(stokes_dir, os.path.join(out, "regular_coupled_dx0.02"))
    shutil.copytree(os.path.join(work, "stokes_reference"), os.path.join(out, "case10"))
    with open(os.path.join(out, "regular_coupled_dx0.02", "summary.json"), "w") as f:
        json.dump({"status": "completed", "wall_seconds": 10.0, "threads": 1,
                   "timers": {"sph": 9.0, "fnpf": 0.5, "coupling": 0.5}}, f)
    rc, text, err = run_tool("validation_tables.py", out)
    check_true("validation_tables.py runs", rc == 0, err.strip())
    row = [l for l in text.splitlines() if l.startswith("| 6 | coupled, dx 0.02 |")]
    cells = [c.strip() for c in row[0].split("|")] if row else []
    check_true("case 6 row: the same MAE against theory and against the reference",
               len(cells) > 5 and cells[4] == cells[5] and cells[4] != "-",
               row[0] if row else "no case 6 row")


def test_stokes3_lead():
    """Deep water: omega^2 = g k (1 + (kA)^2), so at a fixed period k3 (1 + (k3 A)^2) = k0
    (solved here by fixed-point iteration), and the crest lead over X is (k0 - k3) X / omega."""
    T, A, X = 1.0, 0.02, 10.0
    omega = 2 * math.pi / T
    k0 = omega ** 2 / 9.81
    code, out, err = run_tool("stokes3_lead.py", "--height", 2 * A, "--period", T, "--depth", 50,
                              "--x0", 0, X)
    check_true("stokes3_lead runs", code == 0, err.strip())
    lead = float(out.strip().splitlines()[-1].split()[-2]) if code == 0 else float("nan")
    k3 = k0
    for _ in range(100):
        k3 = k0 / (1 + (k3 * A) ** 2)
    expected = (k0 - k3) * X / omega
    check("stokes3_lead: deep-water lead [s]", lead, expected, 1e-3 * expected)


def write_vtu(path, x, z, arrays):
    """A particle .vtu as hywave writes it (ASCII; points (x, 0, z))."""
    with open(path, "w") as f:
        f.write('<VTKFile type="UnstructuredGrid"><UnstructuredGrid><Piece NumberOfPoints="%d">\n'
                % x.size)
        f.write('<PointData>\n')
        for name, a in arrays.items():
            f.write('<DataArray type="Float64" Name="%s" format="ascii">%s</DataArray>\n'
                    % (name, " ".join("%.10g" % v for v in a)))
        f.write('</PointData><Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">')
        f.write(" ".join("%.10g 0 %.10g" % (a, b) for a, b in zip(x, z)))
        f.write('</DataArray></Points></Piece></UnstructuredGrid></VTKFile>\n')


def write_vtu_binary(path, pieces, header="UInt64", compressed=False, real="Float64", block=4096):
    """A .vtu as hywave writes it with output.fields_format: binary (VTK XML appended raw
    data: for each DataArray, at its offset from the byte after the '_', a byte count of
    type ``header`` and the little-endian values) or compressed (there instead zlib blocks of
    ``block`` bytes: [blocks, block size, last block's size, compressed sizes], then the
    blocks); ``pieces``: [(x, z, {name: values})], each point a vertex cell; the reals
    ``real`` (Float64 or Float32), the arrays named ``id`` Int64."""
    import zlib
    head = np.dtype("<u8" if header == "UInt64" else "<u4")
    data, xml = bytearray(), []

    def array(kind, values, dtype, extra=""):
        b = np.ascontiguousarray(values, dtype=dtype).tobytes()
        xml.append('<DataArray type="%s"%s format="appended" offset="%d"/>\n'
                   % (kind, extra, len(data)))
        if not compressed:
            data.extend(np.array([len(b)], dtype=head).tobytes() + b)
            return
        parts = [zlib.compress(b[k:k + block]) for k in range(0, len(b), block)]
        last = len(b) - (len(parts) - 1) * block if parts else 0
        data.extend(np.array([len(parts), block, last] + [len(c) for c in parts], dtype=head).tobytes())
        data.extend(b"".join(parts))

    rdt = "<f8" if real == "Float64" else "<f4"
    for x, z, arrays in pieces:
        xml.append('<Piece NumberOfPoints="%d" NumberOfCells="%d">\n<PointData>\n'
                   % (x.size, x.size))
        for name, a in arrays.items():
            if name == "id":
                array("Int64", a, "<i8", ' Name="%s"' % name)
            else:
                array(real, a, rdt, ' Name="%s"' % name)
        xml.append("</PointData>\n<Points>\n")
        array(real, np.column_stack([x, 0 * x, z]), rdt, ' NumberOfComponents="3"')
        xml.append("</Points>\n<Cells>\n")
        array("Int32", np.arange(x.size), "<i4", ' Name="connectivity"')
        array("Int32", np.arange(1, x.size + 1), "<i4", ' Name="offsets"')
        array("UInt8", np.ones(x.size), "u1", ' Name="types"')
        xml.append("</Cells>\n</Piece>\n")
    version = '1.0" header_type="UInt64' if header == "UInt64" else "0.1"
    if compressed:
        version += '" compressor="vtkZLibDataCompressor'
    with open(path, "wb") as f:
        f.write(('<?xml version="1.0"?>\n<VTKFile type="UnstructuredGrid" version="%s" '
                 'byte_order="LittleEndian">\n<UnstructuredGrid>\n%s</UnstructuredGrid>\n'
                 '<AppendedData encoding="raw">\n_' % (version, "".join(xml))).encode())
        f.write(bytes(data))
        f.write(b"\n</AppendedData>\n</VTKFile>\n")


def test_vtu_reader(work):
    """runio.read_vtu: appended raw binary .vtu files (UInt64 and UInt32 byte counts, two
    pieces) read back bit for bit, the ASCII form to its printed digits; damaged files
    refused with the file named."""
    import runio
    rng = np.random.default_rng(8)
    special = np.array([0.0, -0.0, np.nan, np.inf, -np.inf, 5e-324, 1.7976931348623157e308])
    pieces = []
    for n in (37, 5):
        x, z = rng.standard_normal(n), rng.standard_normal(n) * 1e-7
        p = np.concatenate([special, rng.standard_normal(n - special.size)]) if n > 7 \
            else rng.standard_normal(n)
        pieces.append((x, z, {"p": p, "id": np.arange(n, dtype=float)}))
    bits = lambda a: np.asarray(a, dtype="<f8").view("<u8")  # noqa: E731
    for header in ("UInt64", "UInt32"):
        path = os.path.join(work, "binary_%s.vtu" % header)
        write_vtu_binary(path, pieces, header)
        got = runio.read_vtu_pieces(path)
        same = len(got) == 2 and all(
            all(np.array_equal(bits(g[k]), bits(v)) for k, v in
                list(arrays.items()) + [("x", x), ("z", z)])
            and np.array_equal(g["connectivity"], np.arange(x.size))
            and np.array_equal(g["types"], np.ones(x.size))
            for g, (x, z, arrays) in zip(got, pieces))
        check_true("read_vtu_pieces: binary (%s) bit for bit" % header, same)
        both = runio.read_vtu(path)
        check_true("read_vtu: binary (%s) pieces in order" % header,
                   both["p"].size == 42 and np.array_equal(bits(both["x"][37:]), bits(pieces[1][0])))
    for header in ("UInt64", "UInt32"):  # zlib blocks, Float32 reals, Int64 ids
        path = os.path.join(work, "zlib_%s.vtu" % header)
        write_vtu_binary(path, pieces, header, compressed=True, real="Float32", block=64)
        got = runio.read_vtu_pieces(path)
        same = len(got) == 2 and all(
            all(np.array_equal(g[k], np.asarray(v, dtype="<f4").astype(float), equal_nan=True)
                for k, v in list(arrays.items()) + [("x", x), ("z", z)] if k != "id")
            and np.array_equal(g["id"], arrays["id"]) and g["id"].dtype.kind == "i"
            and g["p"].dtype == np.float64
            for g, (x, z, arrays) in zip(got, pieces))
        check_true("read_vtu_pieces: compressed (%s), Float32 and Int64" % header, same)
    x, z, arrays = pieces[0]
    path = os.path.join(work, "ascii.vtu")
    write_vtu(path, x, z, arrays)
    a = runio.read_vtu(path)
    printed = lambda v: np.array(["%.10g" % e for e in v], dtype=float)  # noqa: E731
    check_true("read_vtu: ascii to its printed digits",
               all(np.array_equal(a[k], printed(v), equal_nan=True)
                   for k, v in list(arrays.items()) + [("x", x), ("z", z)]))
    good = open(os.path.join(work, "binary_UInt64.vtu"), "rb").read()
    for label, bad in (("truncated", good[:len(good) - 200]),
                       ("base64", good.replace(b'encoding="raw"', b'encoding="base64"'))):
        path = os.path.join(work, "bad_%s.vtu" % label)
        with open(path, "wb") as f:
            f.write(bad)
        try:
            runio.read_vtu(path)
            ok, msg = False, "read"
        except runio.RunDataError as e:
            ok, msg = path in str(e), str(e)
        check_true("read_vtu: a %s file refused" % label, ok, msg)


def write_vts(path, x, y, arrays, form="ascii"):
    """A .vts as hywave writes a 3D domain's surface (io/vtk.cpp, write_vts): x, y, the
    arrays (ny, nx), the points (x, y, eta); form ascii, or compressed Float32 with
    UInt64 headers in one zlib block per array."""
    import zlib
    ny, nx = x.shape
    ext = "0 %d 0 %d 0 0" % (nx - 1, ny - 1)
    pts = np.column_stack([x.ravel(), y.ravel(), arrays["eta"].ravel()])
    if form == "ascii":
        body = "".join('<DataArray type="Float64" Name="%s" format="ascii">%s</DataArray>\n'
                       % (k, " ".join("%.9g" % v for v in a.ravel())) for k, a in arrays.items())
        body = "<PointData>\n%s</PointData>\n<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">%s</DataArray></Points>\n" % (
            body, " ".join("%.9g" % v for v in pts.ravel()))
        with open(path, "w") as f:
            f.write('<?xml version="1.0"?>\n<VTKFile type="StructuredGrid" version="0.1" byte_order="LittleEndian">\n'
                    '<StructuredGrid WholeExtent="%s">\n<Piece Extent="%s">\n%s</Piece>\n</StructuredGrid>\n</VTKFile>\n'
                    % (ext, ext, body))
        return
    data, xml = bytearray(), []

    def array(values, extra):
        b = np.ascontiguousarray(values, dtype="<f4").tobytes()
        c = zlib.compress(b)
        xml.append('<DataArray type="Float32"%s format="appended" offset="%d"/>\n' % (extra, len(data)))
        data.extend(np.array([1, len(b), len(b), len(c)], dtype="<u8").tobytes() + c)

    xml.append("<PointData>\n")
    for k, a in arrays.items():
        array(a.ravel(), ' Name="%s"' % k)
    xml.append("</PointData>\n<Points>\n")
    array(pts.ravel(), ' NumberOfComponents="3"')
    xml.append("</Points>\n")
    with open(path, "wb") as f:
        f.write(('<?xml version="1.0"?>\n<VTKFile type="StructuredGrid" version="1.0" byte_order="LittleEndian" '
                 'header_type="UInt64" compressor="vtkZLibDataCompressor">\n<StructuredGrid WholeExtent="%s">\n'
                 '<Piece Extent="%s">\n%s</Piece>\n</StructuredGrid>\n<AppendedData encoding="raw">\n_'
                 % (ext, ext, "".join(xml))).encode())
        f.write(bytes(data))
        f.write(b"\n</AppendedData>\n</VTKFile>\n")


def test_vts_reader(work):
    """runio.read_vts and read_pvd: a 3D surface in ASCII and compressed Float32, shaped
    (ny, nx) with x fastest; a .vtu and a wrong extent refused."""
    import runio
    nx, ny = 7, 4
    x, y = np.meshgrid(np.linspace(0.0, 3.0, nx), np.linspace(-1.0, 1.0, ny))
    eta = 0.01 * np.cos(2.0 * x) * np.cos(np.pi * y)
    arrays = {"eta": eta, "phi_s": 0.1 * x * y, "depth": 0.5 + 0.0 * x}
    for form, tol in (("ascii", 1e-9), ("compressed", 1e-7)):
        path = os.path.join(work, "surface_%s.vts" % form)
        write_vts(path, x, y, arrays, form)
        d = runio.read_vts(path)
        check_true("read_vts: %s, shape (ny, nx)" % form, d["nx"] == nx and d["ny"] == ny and d["eta"].shape == (ny, nx),
                   "%s %s" % (d["nx"], d["ny"]))
        err = max(float(np.abs(d[k] - v).max()) for k, v in list(arrays.items()) + [("x", x), ("y", y), ("z", eta)])
        check("read_vts: %s, values (largest error)" % form, err, 0.0, tol)
    with open(os.path.join(work, "fnpf3d.pvd"), "w") as f:
        f.write('<?xml version="1.0"?>\n<VTKFile type="Collection"><Collection>\n'
                '<DataSet timestep="0" file="surface_ascii.vts"/>\n<DataSet timestep="0.5" file="surface_compressed.vts"/>\n'
                '</Collection></VTKFile>\n')
    frames = runio.read_pvd(os.path.join(work, "fnpf3d.pvd"))
    check_true("read_pvd: times and paths in order",
               [t for t, _ in frames] == [0.0, 0.5] and frames[1][1] == os.path.join(work, "surface_compressed.vts"),
               str(frames))
    vtu = os.path.join(work, "particles.vtu")
    write_vtu(vtu, np.array([0.0, 1.0]), np.array([0.0, 0.1]), {"p": np.array([1.0, 2.0])})
    for label, path, edit in (("a .vtu", vtu, None), ("a two-layer extent", os.path.join(work, "layers.vts"), "0 6 0 3 0 1")):
        if edit:
            text = open(os.path.join(work, "surface_ascii.vts")).read().replace('Extent="0 6 0 3 0 0"', 'Extent="%s"' % edit)
            open(path, "w").write(text)
        try:
            runio.read_vts(path)
            ok, msg = False, "read"
        except runio.RunDataError as e:
            ok, msg = True, str(e)
        check_true("read_vts: %s refused" % label, ok, msg)


def test_open_interfaces(work):
    """open_interfaces.py: the band noise of a hydrostatic lattice is zero, and a known
    particle-to-particle disorder in one band is recovered per snapshot and per period."""
    import open_interfaces
    import runio
    rng = np.random.default_rng(5)
    dx, h, depth, x0, xi = 0.02, 0.0266, 0.4, 3.65, 7.0
    xg, zg = np.meshgrid(np.arange(3.0, 8.0, dx) + dx / 2, np.arange(-depth, 0.0, dx) + dx / 2)
    x, z = xg.ravel(), zg.ravel()
    rho = np.full(x.size, 1000.0)
    kind = np.where(x < x0, 2.0, 3.0)
    p_hyd = 1000.0 * 9.81 * (-z)
    run = os.path.join(work, "open_noise")
    os.makedirs(os.path.join(run, "fields"), exist_ok=True)
    times = np.arange(5.0, 10.0, 0.25)
    amp = 2.0 + 8.0 * (np.sin(2 * math.pi * times / 2.5) > 0.5)  # 10 Pa twice per period
    band = np.abs(x - x0) < 0.12
    pvd = []
    for k, (t, a) in enumerate(zip(times, amp)):
        # uncorrelated noise: the measure (p_i less its neighbours' kernel mean) returns its
        # RMS to within the neighbours' share (about 2 %), and sampling (about 7 %)
        p = p_hyd + np.where(band, a, 0.5) * rng.standard_normal(x.size) * (k > 0)
        name = "sph_%06d.vtu" % k
        write_vtu(os.path.join(run, "fields", name), x, z,
                  {"p": p, "rho": rho, "kind": kind, "u": 0 * x, "w": 0 * x})
        pvd.append('<DataSet timestep="%.6f" file="%s"/>' % (t, name))
    with open(os.path.join(run, "fields", "sph.pvd"), "w") as f:
        f.write("<VTKFile><Collection>%s</Collection></VTKFile>\n" % "".join(pvd))
    first = runio.read_vtu(os.path.join(run, "fields", "sph_000000.vtu"))
    check("open_interfaces: hydrostatic lattice's noise [Pa]",
          open_interfaces.band_noise(first, x0, h, depth)[0], 0.0, 1e-6)
    table = open_interfaces.period_noise(run, [x0], xi, h, depth, 5.0, 2.5)
    check("open_interfaces: periods from 5 s in 5 s of snapshots", len(table), 2, 0)
    v = table[1][1]
    check("open_interfaces: band's peak in a period [Pa]", v[:, 1].max(), 10.0, 1.5)
    check("open_interfaces: band's mean in a period [Pa]", v[:, 1].mean(),
          amp[times >= 7.5].mean(), 0.15 * amp[times >= 7.5].mean())
    check("open_interfaces: interior's mean [Pa]", v[:, 0].mean(), 0.5, 0.075)
    rc, out, err = run_tool("open_interfaces.py", run, "--interfaces", x0, "--interior", xi,
                            "--h", h, "--depth", depth, "--periods", "5,2.5")
    check_true("open_interfaces.py --periods runs", rc == 0 and "mean ratio" in out, err.strip())


def test_sph_standing_wave(work):
    """sph_standing_wave.py: a damped oscillation of known period and decay."""
    import sph_standing_wave
    t = np.arange(0.0, 10.0, 0.01)
    T, rate = 1.2, 0.02
    eta = 0.04 * np.exp(-rate * t) * np.cos(2 * math.pi * t / T)
    Tm, rm, _ = sph_standing_wave.period_and_decay(t, eta)
    check("sph_standing_wave: period [s]", Tm, T, 1e-4)
    check("sph_standing_wave: decay [1/s]", rm, rate, 1e-3)
    run = os.path.join(work, "standing")
    write_run(run, t, {"g_left": eta, "g_right": -eta}, summary={"sph": {"c0": 22.0}})
    rc, out, err = run_tool("sph_standing_wave.py", run)
    import re
    m = re.search(r"g_right: T = ([0-9.]+) s", out)
    check_true("sph_standing_wave.py runs", rc == 0 and m is not None, err.strip())
    if m:
        check("sph_standing_wave.py: period of the other gauge [s]", float(m.group(1)), T, 1e-3)
    # a symmetric second harmonic whose phase drifts (it decays faster): each gauge's
    # up-crossings move, the first mode's do not
    second = 0.012 * np.exp(-4 * rate * t) * np.cos(4 * math.pi * t / T + 0.8)
    write_run(run, t, {"g_left": eta + second, "g_right": -eta + second}, summary={"sph": {"c0": 22.0}})
    rc, out, err = run_tool("sph_standing_wave.py", run)
    m = re.search(r"first mode \(g_left - g_right\)/2: T = ([0-9.]+) s \([^)]*\), decay ([0-9.]+) /s", out)
    check_true("sph_standing_wave.py: the first mode", rc == 0 and m is not None, out + err)
    if m:
        check("sph_standing_wave.py: the first mode's period [s]", float(m.group(1)), T, 1e-4)
        check("sph_standing_wave.py: the first mode's decay [1/s]", float(m.group(2)), rate, 1e-3)


def test_sph_wave_decay(work):
    """sph_wave_decay.py: an incident wave decaying at a known rate with a reflected one."""
    T, depth, a, gamma, kr = 2.0, 0.66, 0.05, 0.003, 0.05
    k = wavemetrics.dispersion_wavenumber(T, depth)
    omega = 2.0 * math.pi / T
    t = np.arange(0.0, 14.0, 0.01)
    xs = [2.0, 3.0, 4.0, 5.0, 6.0]
    cols = {}
    for n, x in enumerate(xs):  # the reflection leaves the far end (x = 10 m) as it arrives
        inc = a * np.exp(-gamma * x) * np.cos(omega * t - k * x)
        ref = kr * a * np.exp(-gamma * (20.0 - x)) * np.cos(omega * t + k * x - 20.0 * k + 0.7)
        cols["g%d" % n] = inc + ref + 0.1 * a * a * k * np.cos(2.0 * (omega * t - k * x))
    run = os.path.join(work, "wave_decay")
    write_run(run, t, cols, summary={"gauges": [{"name": "g%d" % n, "x": x} for n, x in enumerate(xs)]})
    rc, out, err = run_tool("sph_wave_decay.py", run, "--window", "10", "14")
    import re
    m = re.search(r"split: incident first harmonic decays ([-0-9.]+) % per metre", out)
    check_true("sph_wave_decay.py runs", rc == 0 and m is not None, out + err)
    if m:
        check("sph_wave_decay.py: the incident wave's decay [% per m]", float(m.group(1)), 100.0 * gamma, 0.01)


def test_sph_budget(work):
    """sph_budget.py: works growing linearly and a wave energy give known rates."""
    run = os.path.join(work, "budget")
    os.makedirs(run, exist_ok=True)
    t = np.arange(0.0, 10.001, 0.01)
    P = {"viscous": -0.1, "viscous_walls": -0.01, "delta": -0.02, "delta_walls": 0.0, "pressure": 0.0,
         "pressure_walls": 0.005, "air": 0.0, "viscous_structures": 0.0, "delta_structures": 0.0,
         "pressure_structures": 0.0}
    names = list(P)
    np.savetxt(os.path.join(run, "sph_budget.csv"), np.column_stack([t] + [P[n] * t for n in names]),
               delimiter=",", fmt="%.10g", header="t," + ",".join(names), comments="")
    ke = 2.0 + 0.0 * t  # E_w = 2 <KE> = 4 J/m
    total = 100.0 + (sum(P.values()) - 0.03) * t  # the residual -0.03 W/m
    np.savetxt(os.path.join(run, "energy.csv"),
               np.column_stack([t, ke, 50.0 + 0 * t, 0 * t, total, 0 * t + 10, 0 * t + 1]), delimiter=",",
               fmt="%.10g", header="t,kinetic,potential,compressible,total,particles,mass", comments="")
    rc, out, err = run_tool("sph_budget.py", run, "--window", "2", "8", "--json", os.path.join(run, "b.json"))
    check_true("sph_budget.py runs", rc == 0, err)
    if rc == 0:
        with open(os.path.join(run, "b.json")) as f:
            b = json.load(f)
        rows = {r["term"]: r for r in b["rows"]}
        check("sph_budget.py: the viscous term's decay rate [1/s]", rows["viscous"]["decay_rate"], 0.1 / 8.0, 1e-9)
        check("sph_budget.py: the residual [W/m]", rows["residual"]["power"], -0.03, 1e-9)


def test_reflection_mansard_funke(work):
    """reflection.py: known reflections of a regular and an irregular wave."""
    import reflection
    depth = 0.66
    t = np.arange(0.0, 64.0, 0.02)
    xs = [10.0, 10.3, 10.9]  # Delta_12 ~ L/10, Delta_13 ~ L/5.3 for T = 1.6 s
    T = 1.6
    k = wavemetrics.dispersion_wavenumber(T, depth)
    w = 2.0 * math.pi / T
    recs = [0.05 * np.cos(w * t - k * x) + 0.01 * np.cos(w * t + k * x + 0.9) for x in xs]
    out = reflection.separate(t, recs, xs, depth, window=(4.0, 60.0), period=T, band=(0.5 / T, 1.5 / T))
    check("reflection.py: regular wave Kr", out["kr"], 0.2, 2e-3)
    check("reflection.py: regular wave incident amplitude [m]",
          max(c["incident"] for c in out["components"]), 0.05, 1e-4)
    rng = np.random.default_rng(4)
    fs = np.arange(1, 60) / 64.0 + 0.3  # 0.3 to 1.2 Hz, off the record's grid: leakage hits both waves alike
    fs = fs[fs < 1.2]
    amps = 0.01 * np.exp(-((fs - 0.6) / 0.2) ** 2)
    ph = rng.uniform(0, 2 * math.pi, fs.size)
    recs = []
    for x in xs:
        e = np.zeros_like(t)
        for f, a, p in zip(fs, amps, ph):
            kk = wavemetrics.dispersion_wavenumber(1.0 / f, depth)
            e += a * np.cos(2 * math.pi * f * t - kk * x + p) + 0.3 * a * np.cos(2 * math.pi * f * t + kk * x + p + 1.3)
        recs.append(e)
    out = reflection.separate(t, recs, xs, depth, window=(0.0, 64.0), band=(0.3, 1.2))
    check("reflection.py: irregular sea Kr", out["kr"], 0.3, 2e-3)
    run = os.path.join(work, "mansard_funke")
    write_run(run, t, {"a": recs[0], "b": recs[1], "c": recs[2]},
              summary={"gauges": [{"name": n, "x": x} for n, x in zip("abc", xs)]})
    rc, out_s, err = run_tool("reflection.py", run, "--gauges", "a,b,c", "--depth", depth, "--band", 0.3, 1.2)
    check_true("reflection.py runs", rc == 0 and "Kr = 0.300" in out_s, out_s + err)


def test_reflection_selftest():
    """reflection.py --selftest: known K_r and H_i with noise, poor gauge triplets flagged."""
    print("\n-- reflection.py --selftest")
    rc, out, err = run_tool("reflection.py", "--selftest")
    failed = [line for line in out.splitlines() if line.startswith("FAIL")]
    check_true("reflection.py --selftest", rc == 0,
               "; ".join(failed) or (out.strip().splitlines() or [""])[-1] + err.strip()[-300:])


def test_sph_hydrostatic(work):
    """sph_hydrostatic.py: the exact hydrostatic pressure of the weakly compressible column
    gives +g d / 2 c0^2 against rho0 g d and 0 against itself; a corner 1 % high is found."""
    c0, g, d, dx = 20.0, 9.81, 0.5, 0.01
    xg, zg = np.meshgrid(np.arange(0.0, 1.0, dx) + dx / 2, np.arange(-d, 0.0, dx) + dx / 2)
    x, z = xg.ravel(), zg.ravel()
    rho = 1000.0 * np.exp(g * (0.0 - z) / c0 ** 2)
    p = c0 ** 2 * (rho - 1000.0)
    run = os.path.join(work, "hydrostatic")
    os.makedirs(os.path.join(run, "fields"), exist_ok=True)
    zero = 0 * x
    write_vtu(os.path.join(run, "fields", "sph_000000.vtu"), x, z,
              {"p": p, "rho": rho, "kind": zero, "u": zero, "w": zero})
    # the bed pressure 1 % of rho0 g d higher in the bed layer's first two particles
    p1 = p + np.where((z < -d + dx) & (x < 2 * dx), 0.01 * 1000.0 * g * d, 0.0)
    write_vtu_binary(os.path.join(run, "fields", "sph_000001.vtu"),  # the tools read both
                     [(x, z, {"p": p1, "rho": rho, "kind": zero, "u": zero, "w": zero})])
    with open(os.path.join(run, "summary.json"), "w") as f:
        json.dump({"sph": {"c0": c0}}, f)
    rc, out, err = run_tool("sph_hydrostatic.py", run, "--depth", d)
    own = 100.0 * (c0 ** 2 / (g * d) * (math.exp(g * d / c0 ** 2) - 1.0) - 1.0)
    lines = out.splitlines()
    ok = rc == 0 and len(lines) == 2
    check_true("sph_hydrostatic.py runs", ok, err.strip())
    if ok:
        import re
        mx = float(re.search(r"to ([+-][0-9.]+) %, corners", lines[0]).group(1))
        check("sph_hydrostatic: corner against rho0 g d [%]", mx, own + 1.0, 0.01)
        mn = float(re.search(r"mean [+-][0-9.]+ %, ([+-][0-9.]+) to", lines[1]).group(1))
        check("sph_hydrostatic: against the column's own, least [%]", mn, 0.0, 0.01)


def test_sph_structure(work):
    """sph_structure.py: the buoyancy of a rectangle in the compressible column (exact:
    rho0 g (x1 - x0) (exp(k (-z0)) - exp(k (-z1))) / k, k = g / c0^2) and a force record
    0.2 % above it; an L-shaped (non-convex) polygon's area."""
    import sph_structure
    rho0, g, c0 = 1000.0, 9.81, 22.0
    poly = [(0.4, -0.3), (0.6, -0.3), (0.6, -0.2), (0.4, -0.2)]
    k = g / c0 ** 2
    exact = rho0 * 0.2 * (math.exp(k * 0.3) - math.exp(k * 0.2)) / k
    mass, area = sph_structure.displaced_mass(poly, rho0, g, c0)
    check("sph_structure: displaced mass [kg/m]", mass, exact, 1e-4 * exact)
    check("sph_structure: area [m^2]", area, 0.02, 1e-9)
    ell = [(0.0, -1.0), (2.0, -1.0), (2.0, -0.5), (1.0, -0.5), (1.0, 0.0), (0.0, 0.0)]
    check("sph_structure: an L's area [m^2]", sph_structure.displaced_mass(ell, rho0, g, 1e9)[1], 1.5, 1e-3)
    run = os.path.join(work, "structure")
    os.makedirs(run, exist_ok=True)
    t = np.arange(0.0, 2.0, 0.01)
    fz = 1.002 * g * exact + 0.0 * t
    np.savetxt(os.path.join(run, "structures.csv"), np.column_stack([t, 0 * t, fz, 0 * t]),
               delimiter=",", fmt="%.9g", header="t,block.fx,block.fz,block.my", comments="")
    with open(os.path.join(run, "summary.json"), "w") as f:
        json.dump({"sph": {"c0": c0}}, f)
    rc, out, err = run_tool("sph_structure.py", run, "--polygon", "0.4,-0.3 0.6,-0.3 0.6,-0.2 0.4,-0.2")
    import re
    m = re.search(r"fz [-0-9.]+ N/m against [-0-9.]+ \(([-+0-9.]+) %", out)
    check_true("sph_structure.py runs", rc == 0 and m is not None, out + err)
    if m:
        check("sph_structure.py: fz against the buoyancy [%]", float(m.group(1)), 0.2, 1e-3)
    # standing on the bed at z = -0.5: the water presses on the top only, -p(-0.3 m) x 0.2 m
    p_top = c0 ** 2 * rho0 * (np.exp(g * 0.3 / c0 ** 2) - 1.0)
    np.savetxt(os.path.join(run, "structures.csv"), np.column_stack([t, 0 * t, -1.002 * p_top * 0.2 + 0 * t, 0 * t]),
               delimiter=",", fmt="%.9g", header="t,block.fx,block.fz,block.my", comments="")
    rc, out, err = run_tool("sph_structure.py", run, "--standing", "--polygon", "0.4,-0.5 0.6,-0.5 0.6,-0.3 0.4,-0.3")
    m = re.search(r"fz [-0-9.]+ N/m against ([-0-9.]+) \(([-+0-9.]+) %", out)
    check_true("sph_structure.py --standing runs", rc == 0 and m is not None, out + err)
    if m:
        check("sph_structure.py --standing: expected fz [N/m]", float(m.group(1)), -p_top * 0.2, 2e-3)
        check("sph_structure.py --standing: fz against it [%]", float(m.group(2)), 0.2, 1e-3)


def test_sph_chamber(work):
    """sph_chamber.py: a chamber level 19.0 mm below the outside one at 200 Pa
    (P/(rho g) = 20.39 mm: -6.8 %), with an oscillation that averages out."""
    run = os.path.join(work, "chamber")
    t = np.arange(0.0, 10.0, 0.02)
    outside = 0.006 + 0.002 * np.sin(2 * math.pi * t / 2.0)
    level = outside - 0.019
    write_run(run, t, {"outside": outside, "inside": level})
    np.savetxt(os.path.join(run, "chamber.csv"),
               np.column_stack([t, level, 0 * t, 200.0 + 0 * t, 0 * t]), delimiter=",", fmt="%.9g",
               header="t,owc.level,owc.flux,owc.pressure,owc.power", comments="")
    rc, out, err = run_tool("sph_chamber.py", run)
    import re
    m = re.search(r"chamber level = ([0-9.]+) m \(([-+0-9.]+) %", out)
    check_true("sph_chamber.py runs", rc == 0 and m is not None, out + err)
    if m:
        check("sph_chamber.py: the level difference [m]", float(m.group(1)), 0.019, 1e-5)
        check("sph_chamber.py: against P/(rho g) [%]", float(m.group(2)),
              100.0 * (0.019 / (200.0 / 9810.0) - 1.0), 0.01)


def test_owc_capture(work):
    """owc_capture.py: an incident wave a_I = 0.01 m and a reflected one of 0.3 a_I at
    four gauges (kh = 1.2, h = 0.5 m), the PTO's power a known 0.6 of the incident energy
    flux with a ripple at twice the frequency: eta = 0.6, 1 - Kr^2 = 0.91."""
    import wavemetrics
    run = os.path.join(work, "owc")
    depth, period = 0.5, 1.4
    k = wavemetrics.dispersion_wavenumber(period, depth)
    omega = 2.0 * math.pi / period
    t = np.arange(0.0, 16.0, 0.01)
    xs = [1.5, 1.8, 2.1, 2.4]
    a_i, kr = 0.01, 0.3
    cols = {"r%d" % (n + 1): a_i * np.cos(omega * t - k * x) + kr * a_i * np.cos(omega * t + k * x + 0.7)
            for n, x in enumerate(xs)}
    write_run(run, t, cols, summary={"waves": {"period": period, "depth": depth},
                                     "gauges": [{"name": "r%d" % (n + 1), "x": x} for n, x in enumerate(xs)]})
    cg = 0.5 * (omega / k) * (1.0 + 2.0 * k * depth / math.sinh(2.0 * k * depth))
    power = 0.6 * 0.5 * 1000.0 * 9.81 * a_i ** 2 * cg * (1.0 + np.cos(2.0 * omega * t))
    np.savetxt(os.path.join(run, "chamber.csv"),
               np.column_stack([t, 0 * t, 0 * t, 0 * t, power, 0 * t]), delimiter=",", fmt="%.9g",
               header="t,owc.level,owc.flux,owc.pressure,owc.power,owc.flux_w", comments="")
    out_csv = os.path.join(work, "owc_capture.csv")
    rc, out, err = run_tool("owc_capture.py", run, "--out", out_csv, "--window", 4.0, 16.0)
    check_true("owc_capture.py runs", rc == 0 and os.path.exists(out_csv), out + err)
    if rc == 0:
        row = np.genfromtxt(out_csv, delimiter=",", names=True)
        check("owc_capture.py: kA", float(row["kA"]), k * a_i, 1e-4)
        check("owc_capture.py: Kr", float(row["kr"]), kr, 1e-3)
        check("owc_capture.py: eta", float(row["eta"]), 0.6, 3e-3)
        check("owc_capture.py: 1 - Kr^2", float(row["absorbed"]), 1.0 - kr * kr, 1e-3)
        check_true("owc_capture.py: theory at the run's kh", 0.0 < float(row["eta_theory"]) <= 1.0,
                   "%.4f" % float(row["eta_theory"]))
    rc, out, err = run_tool("owc_capture.py", os.path.join(work, "no_such_run"))
    check_true("owc_capture.py: a missing run exits 2", rc == 2, err.strip())


def test_shoal_tools():
    """The 3D shoal comparisons' own self-tests: synthetic gauges with known harmonic
    amplitudes (whalin.py) and heights (berkhoff.py), the data files read as documented."""
    print("\n-- whalin.py, berkhoff.py --selftest")
    for script in ("whalin.py", "berkhoff.py"):
        rc, out, err = run_tool(script, "--selftest")
        failed = [line for line in out.splitlines() if line.startswith("FAIL")]
        check_true("%s --selftest" % script, rc == 0,
                   "; ".join(failed) or (out.strip().splitlines() or [""])[-1] + err.strip()[-300:])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--keep", help="write the fake runs here and keep them")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        work = args.keep or tmp
        os.makedirs(work, exist_ok=True)
        stokes_dir = test_regular_wave_errors(work)
        test_reflection(work)
        test_bar(work)
        test_plot_gauges(work, stokes_dir)
        test_irregular(work)
        test_vtu_reader(work)
        test_vts_reader(work)
        test_open_interfaces(work)
        test_sph_standing_wave(work)
        test_sph_wave_decay(work)
        test_sph_budget(work)
        test_reflection_mansard_funke(work)
        test_reflection_selftest()
        test_sph_hydrostatic(work)
        test_sph_structure(work)
        test_sph_chamber(work)
        test_owc_capture(work)
        test_validation_tables(work, stokes_dir)
        test_stokes3_lead()
        test_shoal_tools()
    if FAILURES:
        print("\nselftest: %d check(s) FAILED: %s"
              % (len(FAILURES), "; ".join(FAILURES)))
        return 1
    print("\nselftest: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
