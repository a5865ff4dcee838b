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
import re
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


# VTK's names of the DataArray types and numpy's (the byte order is added per file)
_VTK_TYPES = {"Int8": "i1", "UInt8": "u1", "Int16": "i2", "UInt16": "u2", "Int32": "i4",
              "UInt32": "u4", "Int64": "i8", "UInt64": "u8", "Float32": "f4", "Float64": "f8"}


def _vtu_tree(path):
    """The XML of a .vtu and its appended raw bytes (from the byte after the '_'; None
    when it has none), the array dtypes' byte order ('<' or '>') and the binary headers'
    dtype (UInt32, or header_type)."""
    import xml.etree.ElementTree as ET
    try:
        with open(path, "rb") as f:
            s = f.read()
    except OSError as e:
        raise RunDataError("%s: cannot read (%s)" % (path, e))
    appended = None
    i = s.find(b"<AppendedData")
    if i >= 0:
        m = re.compile(rb'<AppendedData\s+encoding="([^"]*)"\s*>\s*_').match(s, i)
        if not m:
            raise RunDataError("%s: <AppendedData> without its '_' marker" % path)
        if m.group(1) != b"raw":
            raise RunDataError("%s: AppendedData encoding '%s' (only raw is read)"
                               % (path, m.group(1).decode()))
        appended = memoryview(s)[m.end():]
        s = s[:i] + b"</VTKFile>"
    try:
        root = ET.fromstring(s)
    except ET.ParseError as e:
        raise RunDataError("%s: not a VTK XML file (%s)" % (path, e))
    if root.tag != "VTKFile":
        raise RunDataError("%s: not a VTK XML file (<%s>)" % (path, root.tag))
    if root.get("compressor") not in (None, "vtkZLibDataCompressor"):
        raise RunDataError("%s: compressed by %s (vtkZLibDataCompressor is read)" % (path, root.get("compressor")))
    order = ">" if root.get("byte_order") == "BigEndian" else "<"
    header_type = root.get("header_type", "UInt32")
    if header_type not in ("UInt32", "UInt64"):
        raise RunDataError("%s: header_type '%s' (UInt32 or UInt64)" % (path, header_type))
    header = np.dtype(order + _VTK_TYPES[header_type])
    return root, appended, order, header, root.get("compressor") is not None


def _inflated(path, appended, off, header):
    """A zlib-compressed array's bytes (vtkZLibDataCompressor) from its header at `off`:
    [blocks, block size, last block's size, each block's compressed size], then the blocks."""
    import zlib
    h = header.itemsize
    if off < 0 or off + 3 * h > len(appended):
        raise RunDataError("%s: DataArray offset %d not in the appended data" % (path, off))
    blocks, size, last = (int(v) for v in np.frombuffer(appended, header, 3, off))
    if off + (3 + blocks) * h > len(appended):
        raise RunDataError("%s: DataArray at offset %d: truncated header" % (path, off))
    sizes = np.frombuffer(appended, header, blocks, off + 3 * h).astype(np.int64)
    at = off + (3 + blocks) * h
    parts = []
    for k, n in enumerate(sizes):
        if at + n > len(appended):
            raise RunDataError("%s: DataArray at offset %d: truncated block %d" % (path, off, k))
        try:
            b = zlib.decompress(appended[at:at + n])
        except zlib.error as e:
            raise RunDataError("%s: DataArray at offset %d: block %d: %s" % (path, off, k, e))
        want = last if k == blocks - 1 and last else size
        if len(b) != want:
            raise RunDataError("%s: DataArray at offset %d: block %d inflates to %d bytes, not %d"
                               % (path, off, k, len(b), want))
        parts.append(b)
        at += n
    return b"".join(parts)


def _vtu_array(path, a, appended, order, header, compressed=False):
    """One DataArray's values (1-D; NumberOfComponents per point in a row when > 1)."""
    kind = a.get("type")
    if kind not in _VTK_TYPES:
        raise RunDataError("%s: DataArray type '%s' not read" % (path, kind))
    dtype = np.dtype(order + _VTK_TYPES[kind])
    form = a.get("format", "ascii")
    if form == "ascii":
        v = np.array((a.text or "").split(), dtype=dtype.newbyteorder("="))
    elif form == "appended":
        if appended is None:
            raise RunDataError("%s: an appended DataArray but no <AppendedData>" % path)
        off = int(a.get("offset", "-1"))
        if compressed:
            raw = _inflated(path, appended, off, header)
            if len(raw) % dtype.itemsize:
                raise RunDataError("%s: DataArray at offset %d: %d bytes, not %s" % (path, off, len(raw), kind))
            v = np.frombuffer(raw, dtype).astype(dtype.newbyteorder("="))
            n = int(a.get("NumberOfComponents", "1"))
            return v.reshape(-1, n) if n > 1 else v
        if off < 0 or off + header.itemsize > len(appended):
            raise RunDataError("%s: DataArray offset %d not in the appended data" % (path, off))
        nbytes = int(np.frombuffer(appended, header, 1, off)[0])
        off += header.itemsize
        if nbytes % dtype.itemsize or off + nbytes > len(appended):
            raise RunDataError("%s: DataArray at offset %d: %d bytes, truncated or not %s"
                               % (path, off - header.itemsize, nbytes, kind))
        v = np.frombuffer(appended, dtype, nbytes // dtype.itemsize, off)
        v = v.astype(dtype.newbyteorder("="))
    else:
        raise RunDataError("%s: DataArray format '%s' (ascii and appended are read)"
                           % (path, form))
    n = int(a.get("NumberOfComponents", "1"))
    return v.reshape(-1, n) if n > 1 else v


def read_vtu_pieces(path):
    """The pieces of a .vtu written by hywave (fields/sph_*.vtu, fnpf_*.vtu), in ASCII or
    appended binary, raw or zlib-compressed (UInt32 or UInt64 headers; output.fields_format;
    Float32 or Float64): per piece a dict
    of 1-D arrays, every point-data array by name, the cells' ``connectivity``,
    ``offsets`` and ``types``, and ``x``, ``z`` (the points are (x, 0, z))."""
    root, appended, order, header, compressed = _vtu_tree(path)
    pieces = root.findall("./UnstructuredGrid/Piece")
    if not pieces:
        raise RunDataError("%s: no UnstructuredGrid <Piece>" % path)
    out = []
    for piece in pieces:
        d = {}
        for a in piece.findall("./PointData/DataArray") + piece.findall("./Cells/DataArray"):
            v = _vtu_array(path, a, appended, order, header, compressed)
            d[a.get("Name")] = v.astype(float) if v.dtype.kind == "f" else v  # (Float32: to double)
        pts = piece.find("./Points/DataArray")
        if pts is None:
            raise RunDataError("%s: no <Points>" % path)
        xyz = _vtu_array(path, pts, appended, order, header, compressed).reshape(-1, 3)
        d["x"], d["z"] = xyz[:, 0].astype(float), xyz[:, 2].astype(float)
        out.append(d)
    return out


def read_vts(path):
    """A structured grid .vts written by hywave (fields/fnpf3d_*.vts: a 3D FNPF domain's
    surface), in ASCII or appended binary, raw or zlib-compressed, Float32 or Float64: a dict
    with ``nx``, ``ny`` and every point-data array by name plus ``x``, ``y``, ``z`` as
    (ny, nx) arrays (x fastest, as the file's points)."""
    root, appended, order, header, compressed = _vtu_tree(path)
    if root.get("type") != "StructuredGrid":
        raise RunDataError("%s: a %s file, not a StructuredGrid" % (path, root.get("type")))
    piece = root.find("./StructuredGrid/Piece")
    if piece is None:
        raise RunDataError("%s: no StructuredGrid <Piece>" % path)
    try:
        e = [int(v) for v in piece.get("Extent", "").split()]
    except ValueError:
        e = []
    if len(e) != 6 or e[0] != 0 or e[2] != 0 or e[4] != e[5] or e[1] < 0 or e[3] < 0:
        raise RunDataError("%s: Extent '%s' is not one layer from 0 (0 nx-1 0 ny-1 k k)"
                           % (path, piece.get("Extent")))
    nx, ny = e[1] + 1, e[3] + 1

    def grid(a, what):
        v = _vtu_array(path, a, appended, order, header, compressed).astype(float)
        if v.size != nx * ny:
            raise RunDataError("%s: %s holds %d values for %d x %d points" % (path, what, v.size, nx, ny))
        return v.reshape(ny, nx)

    d = {"nx": nx, "ny": ny}
    for a in piece.findall("./PointData/DataArray"):
        d[a.get("Name")] = grid(a, "DataArray '%s'" % a.get("Name"))
    pts = piece.find("./Points/DataArray")
    if pts is None:
        raise RunDataError("%s: no <Points>" % path)
    xyz = _vtu_array(path, pts, appended, order, header, compressed).astype(float).reshape(-1, 3)
    if xyz.shape[0] != nx * ny:
        raise RunDataError("%s: %d points for the extent's %d x %d" % (path, xyz.shape[0], nx, ny))
    for k, name in enumerate("xyz"):
        d[name] = xyz[:, k].reshape(ny, nx)
    return d


def read_pvd(path):
    """A .pvd time collection: [(time, file path)] in its order, the paths joined to the
    .pvd's folder."""
    import xml.etree.ElementTree as ET
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as e:
        raise RunDataError("%s: cannot read the time collection (%s)" % (path, e))
    folder = os.path.dirname(path)
    out = []
    for ds in root.iter("DataSet"):
        try:
            out.append((float(ds.get("timestep")), os.path.join(folder, ds.get("file"))))
        except (TypeError, ValueError):
            raise RunDataError("%s: a DataSet without timestep or file" % path)
    return out


def read_vtu(path):
    """A .vtu written by hywave (ASCII or binary, as read_vtu_pieces): dict of 1-D arrays,
    every point-data array by name plus ``x`` and ``z``, over all its pieces in order (the
    FNPF's domains); one piece: its cells' arrays too."""
    pieces = read_vtu_pieces(path)
    if len(pieces) == 1:
        return pieces[0]
    names = [k for k in pieces[0] if k not in ("connectivity", "offsets", "types")]
    return {k: np.concatenate([p[k] for p in pieces]) for k in names}
