"""Build a shipped network with netconvert and check that the built net keeps what its sources draw.

A network lives in ``networks/<name>/``: plain-XML sources (``*.nod.xml`` with z, ``*.edg.xml`` with 3-D
shapes, ``*.con.xml``, ``*.typ.xml``), the netconvert config ``<name>.netccfg`` and the built
``<name>.net.xml``. Source edges describe themselves with two ``<param>`` children that netconvert copies into
the net: ``sumo_ai2.role`` (an :class:`EdgeRole`) and ``sumo_ai2.direction`` (e.g. ``eb``/``wb``).

:func:`check_network` verifies, on the built net:

* elevation as drawn: every lane shape point's z equals the source edge's z at the same plan position
  (linear interpolation along the source polyline) within ``z_tol_m``;
* grades: ``|dz / ds_xy| <= max_grade`` on every lane segment longer than 1 m;
* freeway: every freeway edge has at least ``min_lanes`` lanes; each direction is ``>= min_length_m`` long;
* overpass: every overpass edge crosses a freeway edge in plan, shares no node with any freeway edge, and
  clears it by more than ``min_clearance_m`` at every crossing point.
"""

from __future__ import annotations

import dataclasses
import enum
import json
import math
import re
import os
import subprocess
import tempfile
from pathlib import Path

import numpy as np
from lxml import etree

from sumo_ai2.atomic import atomic_write_text
from sumo_ai2.errors import UserError
from sumo_ai2.sim._libsumo import sumo_binary
from sumo_ai2.paths import networks_dir, routes_dir

ROLE_KEY = "sumo_ai2.role"
DIRECTION_KEY = "sumo_ai2.direction"


class EdgeRole(str, enum.Enum):
    """What a source edge is (its ``sumo_ai2.role`` param)."""

    FREEWAY = "freeway"
    RAMP = "ramp"
    OVERPASS = "overpass"


@dataclasses.dataclass(frozen=True)
class NetworkLimits:
    """What :func:`check_network` demands of a built network.

    Attributes:
        max_grade: largest allowed |dz/ds| on any lane segment (dimensionless, 0.06 = 6 %).
        z_tol_m: largest allowed |z_built - z_source| at a lane shape point [m].
        min_lanes: fewest lanes on a freeway edge.
        min_length_m: shortest allowed freeway length per direction [m].
        min_clearance_m: smallest allowed z difference where an overpass crosses the freeway [m].
    """

    max_grade: float = 0.06
    z_tol_m: float = 0.10
    min_lanes: int = 3
    min_length_m: float = 4000.0
    min_clearance_m: float = 5.0


@dataclasses.dataclass(frozen=True)
class NetworkSummary:
    """What :func:`check_network` measured.

    Attributes:
        length_m: freeway length per direction (sum of lane-0 lengths, 3-D) [m].
        max_grade: largest |dz/ds| over all lane segments.
        max_z_error_m: largest |z_built - z_source| over all lane shape points [m].
        min_clearance_m: smallest overpass-freeway z difference at a crossing point [m].
        crossings: number of overpass-lane / freeway-lane crossing points found.
    """

    length_m: dict[str, float]
    max_grade: float
    max_z_error_m: float
    min_clearance_m: float
    crossings: int


@dataclasses.dataclass(frozen=True)
class _Edge:
    """A parsed edge: role/direction from its params, end nodes, lane shapes ``(P, 3)`` in metres."""

    id: str
    from_node: str
    to_node: str
    role: str
    direction: str
    lanes: tuple[np.ndarray, ...]
    lane_lengths_m: tuple[float, ...]


def _parse_xml(path: Path) -> etree._ElementTree:
    try:
        return etree.parse(str(path))
    except (OSError, etree.XMLSyntaxError) as exc:
        raise UserError(f"{path}: cannot read XML ({exc})") from None


def _shape(text: str | None, where: str) -> np.ndarray:
    """``"x,y,z x,y,z ..."`` -> ``(P, 3)`` float array (z = 0 where missing), ``P >= 2``."""
    try:
        pts = [[float(v) for v in p.split(",")] for p in (text or "").split()]
        shape = np.array([p + [0.0] * (3 - len(p)) for p in pts], dtype=float)
    except ValueError:
        shape = np.empty((0, 3))
    if shape.ndim != 2 or shape.shape[0] < 2 or shape.shape[1] != 3:
        raise UserError(f"{where}: malformed shape {(text or '')[:40]!r}")
    return shape


def _number(elem: etree._Element, key: str, where: str, default: str | None = None) -> float:
    try:
        return float(elem.get(key, default))
    except (TypeError, ValueError):
        raise UserError(f"{where}: attribute {key}={elem.get(key)!r} is not a number") from None


def _params(elem: etree._Element) -> dict[str, str]:
    return {p.get("key"): p.get("value") for p in elem.findall("param")}


def _built_edges(net_path: Path) -> dict[str, _Edge]:
    """Non-internal edges of a ``.net.xml``."""
    edges = {}
    for e in _parse_xml(net_path).getroot().iterfind("edge"):
        if e.get("function") == "internal":
            continue
        params = _params(e)
        lanes = e.findall("lane")
        edges[e.get("id")] = _Edge(
            e.get("id"), e.get("from"), e.get("to"), params.get(ROLE_KEY, ""), params.get(DIRECTION_KEY, ""),
            tuple(_shape(ln.get("shape"), f"{net_path}: lane {ln.get('id')}") for ln in lanes),
            tuple(_number(ln, "length", f"{net_path}: lane {ln.get('id')}") for ln in lanes),
        )
    return edges


def _source_shapes(src_dir: Path) -> dict[str, np.ndarray]:
    """Source edge id -> 3-D polyline ``(P, 3)`` (its shape, or from-node to to-node)."""
    nodes = {}
    for f in sorted(src_dir.glob("*.nod.xml")):
        for n in _parse_xml(f).getroot().iterfind("node"):
            nodes[n.get("id")] = np.array([_number(n, k, f"{f}: node {n.get('id')}", "0") for k in "xyz"])
    shapes = {}
    for f in sorted(src_dir.glob("*.edg.xml")):
        for e in _parse_xml(f).getroot().iterfind("edge"):
            if e.get("shape"):
                shapes[e.get("id")] = _shape(e.get("shape"), f"{f}: edge {e.get('id')}")
            elif e.get("from") in nodes and e.get("to") in nodes:
                shapes[e.get("id")] = np.stack([nodes[e.get("from")], nodes[e.get("to")]])
            else:
                raise UserError(f"{f}: edge {e.get('id')!r} has no shape and unknown end nodes")
    if not shapes:
        raise UserError(f"{src_dir}: no *.edg.xml source edges found")
    return shapes


def z_on_polyline(poly: np.ndarray, xy: np.ndarray) -> np.ndarray:
    """z of a 3-D polyline at the plan projection of points.

    Args:
        poly: polyline vertices ``(P, 3)`` [m].
        xy: query points ``(..., 2)`` [m].

    Returns:
        ``(...)`` z [m] of the nearest point (in plan) on the polyline, linearly interpolated on its segment.
    """
    a, b = poly[:-1], poly[1:]  # (S, 3)
    d = b[:, :2] - a[:, :2]
    q = xy[..., None, :] - a[:, :2]  # (..., S, 2)
    t = np.clip((q * d).sum(-1) / np.maximum((d * d).sum(-1), 1e-12), 0.0, 1.0)  # (..., S)
    dist = np.linalg.norm(q - t[..., None] * d, axis=-1)
    k = dist.argmin(-1)[..., None]
    tk = np.take_along_axis(t, k, -1)[..., 0]
    return a[k[..., 0], 2] + tk * (b[k[..., 0], 2] - a[k[..., 0], 2])


def segment_crossings(p: np.ndarray, q: np.ndarray) -> list[tuple[float, float]]:
    """Plan crossings of two 3-D polylines ``p (P, 3)``, ``q (Q, 3)``: list of ``(z_p, z_q)`` [m] there."""
    a, b = p[:-1, None], p[1:, None]  # (P-1, 1, 3)
    c, d = q[None, :-1], q[None, 1:]  # (1, Q-1, 3)
    r, s = (b - a)[..., :2], (d - c)[..., :2]
    den = r[..., 0] * s[..., 1] - r[..., 1] * s[..., 0]
    w = (c - a)[..., :2]
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (w[..., 0] * s[..., 1] - w[..., 1] * s[..., 0]) / den
        u = (w[..., 0] * r[..., 1] - w[..., 1] * r[..., 0]) / den
    hit = (np.abs(den) > 1e-12) & (t >= 0) & (t <= 1) & (u >= 0) & (u <= 1)
    i, j = np.nonzero(hit)
    zp = a[i, 0, 2] + t[i, j] * (b - a)[i, 0, 2]
    zq = c[0, j, 2] + u[i, j] * (d - c)[0, j, 2]
    return list(zip(zp.tolist(), zq.tolist()))


def _max_grade(lane: np.ndarray) -> float:
    seg = np.diff(lane, axis=0)
    ds = np.hypot(seg[:, 0], seg[:, 1])
    keep = ds > 1.0
    return float(np.max(np.abs(seg[keep, 2] / ds[keep]), initial=0.0))


def check_network(net_path: Path, src_dir: Path, limits: NetworkLimits = NetworkLimits()) -> NetworkSummary:
    """Check a built network against its plain-XML sources (see the module docstring).

    Raises:
        UserError: one line naming the edge/lane and the value that failed.
    """
    net_path, src_dir = Path(net_path), Path(src_dir)
    edges = _built_edges(net_path)
    sources = _source_shapes(src_dir)
    max_grade = max_err = 0.0
    for e in edges.values():
        if e.id not in sources:
            raise UserError(f"{net_path}: edge {e.id!r} is not in the sources of {src_dir}")
        for k, lane in enumerate(e.lanes):
            grade = _max_grade(lane)
            if grade > limits.max_grade:
                raise UserError(f"{net_path}: lane {e.id}_{k} grade {grade:.3f} exceeds {limits.max_grade}")
            err = float(np.max(np.abs(lane[:, 2] - z_on_polyline(sources[e.id], lane[:, :2]))))
            if err > limits.z_tol_m:
                raise UserError(f"{net_path}: lane {e.id}_{k} z differs from the source by {err:.3f} m")
            max_grade, max_err = max(max_grade, grade), max(max_err, err)
    freeway = [e for e in edges.values() if e.role == EdgeRole.FREEWAY.value]
    if not freeway:
        raise UserError(f"{net_path}: no edge has param {ROLE_KEY}={EdgeRole.FREEWAY.value}")
    length_m: dict[str, float] = {}
    for e in freeway:
        if len(e.lanes) < limits.min_lanes:
            raise UserError(f"{net_path}: freeway edge {e.id} has {len(e.lanes)} lanes (< {limits.min_lanes})")
        length_m[e.direction] = length_m.get(e.direction, 0.0) + e.lane_lengths_m[0]
    for direction, length in length_m.items():
        if length < limits.min_length_m:
            raise UserError(f"{net_path}: freeway direction {direction!r} is {length:.0f} m long "
                            f"(< {limits.min_length_m:.0f} m)")
    clearance, crossings = _check_overpasses(net_path, edges, freeway, limits)
    return NetworkSummary(length_m, max_grade, max_err, clearance, crossings)


def _check_overpasses(net_path: Path, edges: dict[str, _Edge], freeway: list[_Edge],
                      limits: NetworkLimits) -> tuple[float, int]:
    freeway_nodes = {n for e in freeway for n in (e.from_node, e.to_node)}
    clearance, count = np.inf, 0
    for e in (e for e in edges.values() if e.role == EdgeRole.OVERPASS.value):
        shared = freeway_nodes & {e.from_node, e.to_node}
        if shared:
            raise UserError(f"{net_path}: overpass edge {e.id} shares node {sorted(shared)[0]!r} with the freeway")
        hits = [(f.id, zp - zq) for f in freeway for lp in e.lanes for lq in f.lanes
                for zp, zq in segment_crossings(lp, lq)]
        if not hits:
            raise UserError(f"{net_path}: overpass edge {e.id} does not cross the freeway")
        fid, dz = min(hits, key=lambda h: abs(h[1]))
        if abs(dz) <= limits.min_clearance_m:
            raise UserError(f"{net_path}: overpass edge {e.id} clears freeway edge {fid} by only {abs(dz):.2f} m")
        clearance, count = min(clearance, abs(dz)), count + len(hits)
    if count == 0:
        raise UserError(f"{net_path}: no edge has param {ROLE_KEY}={EdgeRole.OVERPASS.value}")
    return float(clearance), count


def _sumo_home() -> str:
    """``SUMO_HOME`` of the ``eclipse-sumo`` wheel."""
    import sumo

    return sumo.SUMO_HOME


def netconvert_binary() -> str:
    """Absolute path of SUMO's netconvert (from the ``eclipse-sumo`` wheel)."""
    return str(sumo_binary("netconvert"))


def _stamp_header(net_path: Path, cfg_name: str) -> None:
    """Replace netconvert's header comment (date, absolute paths) by a reproducible one."""
    text = net_path.read_text(encoding="utf-8")
    start, end = text.find("<!--"), text.find("-->")
    if 0 <= start < end:
        stamp = f"<!-- built by `sumo-ai2 build-network` from {cfg_name} (see that file for the options) -->"
        net_path.write_text(text[:start] + stamp + text[end + 3:], encoding="utf-8")


def build_network(name: str = "highway", limits: NetworkLimits = NetworkLimits(),
                  root: Path | None = None) -> Path:
    """Run netconvert on ``<root>/<name>/<name>.netccfg``, check the result, then install it.

    ``root`` defaults to :func:`~sumo_ai2.paths.networks_dir` (the checkout's ``networks/``).

    The net is written to a temporary file beside ``<name>.net.xml``, checked with :func:`check_network`,
    and only then moved over the old one, so a failed build leaves the committed net untouched.

    Returns:
        Path of the built ``<root>/<name>/<name>.net.xml``.

    Raises:
        UserError: unknown network, netconvert failure, or a failed check.
    """
    src_dir = Path(root if root is not None else networks_dir()) / name
    cfg = src_dir / f"{name}.netccfg"
    if not cfg.is_file():
        raise UserError(f"{cfg}: netconvert config not found (unknown network {name!r}?)")
    out = src_dir / f"{name}.net.xml"
    fd, tmp = tempfile.mkstemp(prefix=f".{name}.", suffix=".net.xml", dir=src_dir)
    os.close(fd)
    try:
        proc = subprocess.run([netconvert_binary(), "-c", str(cfg), "--output-file", tmp],
                              capture_output=True, text=True, check=False,
                              env={**os.environ, "SUMO_HOME": _sumo_home()})
        if proc.returncode != 0:
            lines = [ln for ln in proc.stderr.splitlines() if ln.startswith("Error")] or [
                ln for ln in proc.stderr.splitlines() if ln.strip()] or [f"exit status {proc.returncode}"]
            raise UserError(f"netconvert failed on {cfg}: {lines[0]}")
        _stamp_header(Path(tmp), cfg.name)
        check_network(Path(tmp), src_dir, limits)
        os.chmod(tmp, 0o644)
        os.replace(tmp, out)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    return out


#: ``parameters`` keys of ``routes/calibration/calibrated.json`` -> attributes of ``<vType id="car">``.
CALIBRATED_TO_SUMO = {"accel_mps2": "accel", "decel_mps2": "decel", "tau_s": "tau", "min_gap_m": "minGap"}
CALIBRATION_FORMAT = "sumo_ai2/calibration/1"


def apply_calibration(calibrated_json: Path, vtypes_path: Path | None = None, vtype_id: str = "car") -> dict:
    """Write the fitted car-following parameters into the ``car`` vType (the one place that holds them).

    Only the fitted parameters (:data:`CALIBRATED_TO_SUMO`) are copied; sigma, speedFactor and the rest of
    the type stay as they are (the fit holds sigma at 0; the scenarios keep their driver noise).

    Returns:
        The SUMO attributes written, e.g. ``{"accel": 2.5007, "tau": 1.3282, ...}``.

    Raises:
        UserError: unreadable file, wrong ``format``, a missing or non-positive parameter, or no such vType.
    """
    calibrated_json = Path(calibrated_json)
    vtypes_path = Path(vtypes_path) if vtypes_path is not None else routes_dir() / "vtypes.add.xml"
    try:
        doc = json.loads(calibrated_json.read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        raise UserError(f"{calibrated_json}: cannot read JSON ({exc})") from None
    if not isinstance(doc, dict) or doc.get("format") != CALIBRATION_FORMAT:
        raise UserError(f"{calibrated_json}: field 'format' is not {CALIBRATION_FORMAT!r}")
    params = doc.get("parameters") if isinstance(doc.get("parameters"), dict) else {}
    values = {}
    for key, attr in CALIBRATED_TO_SUMO.items():
        value = params.get(key)
        if not isinstance(value, (int, float)) or not math.isfinite(value) or value <= 0:
            raise UserError(f"{calibrated_json}: parameters.{key} = {value!r} is not a positive number")
        values[attr] = float(value)
    tree = _parse_xml(vtypes_path)
    if tree.getroot().xpath("//vTypeDistribution[@id=$id]", id=vtype_id):
        raise UserError(f"{vtypes_path}: {vtype_id!r} is a calibrated driver population (a vTypeDistribution, "
                        "sumo-ai2 calibrate --target safety --ship); a trajectory fit sets one vType")
    if not tree.getroot().xpath("//vType[@id=$id]", id=vtype_id):
        raise UserError(f"{vtypes_path}: no <vType id={vtype_id!r}>")
    # Edit the text in place (not a re-serialisation), so comments and the layout of the file survive.
    text = vtypes_path.read_text(encoding="utf-8")
    comments = [m.span() for m in re.finditer(r"<!--.*?-->", text, flags=re.S)]
    element = next((m for m in re.finditer(r'<vType\b[^>]*\bid="%s"[^>]*>' % re.escape(vtype_id), text)
                    if not any(a <= m.start() < b for a, b in comments)), None)
    if element is None:
        raise UserError(f"{vtypes_path}: <vType id={vtype_id!r}> is not written with double quotes")
    body = element.group(0)
    for attr, value in values.items():
        pattern = r'(\s%s=")[^"]*(")' % re.escape(attr)
        if re.search(pattern, body) is None:
            raise UserError(f"{vtypes_path}: <vType id={vtype_id!r}> has no attribute {attr!r}")
        body = re.sub(pattern, lambda m: f"{m.group(1)}{value:.6g}{m.group(2)}", body)
    atomic_write_text(vtypes_path, text[:element.start()] + body + text[element.end():])
    return values
