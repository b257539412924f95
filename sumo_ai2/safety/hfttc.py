"""High-fidelity time-to-collision (HF-TTC, paper Section 3.3).

For a host path ``[x_i, y_i, psi_i](t)`` and an ambient mode ``[x_j, y_j](t)`` sampled at ``t0 + k dt``, the
separation is resolved in the host's frame::

    d(t)      = p_j(t) - p_i(t)
    dlong(t)  = |d . ( cos psi_i, sin psi_i)|      (along the host heading)
    dlat(t)   = |d . (-sin psi_i, cos psi_i)|      (across it)

On a straight road along x these are the paper's |dx| and |dy|. A collision is assumed when
``dlong <= r_long`` and ``dlat <= r_lat``, and

    HF-TTC = min { t >= t0 : dlong(t) <= r_long and dlat(t) <= r_lat } - t0      (inf if none in the horizon)

Choices where the paper is silent (documented):
- Between samples the signed longitudinal and lateral offsets are interpolated linearly, and the first breach
  is solved exactly on that interpolant (each condition is an interval of the step; the breach starts where both
  hold), so the time is not rounded to the sample grid. With dt = 0.1 s this is second-order accurate.
- The kernel is compiled with numba: it walks each pair-mode forward and stops at its first breach, so the
  cost is proportional to the time actually scanned (a per-element numpy formulation has to materialise every
  pair x mode x step and ran ~10x slower at network size).
- Already inside both thresholds at t0 gives HF-TTC = 0.
- Levels: a sample whose vertical separation |dz| exceeds ``dz_max_m`` (an overpass) cannot be a breach; an
  interval counts only if at least one of its end samples is on the same level.
- Default thresholds from the two vehicles' sizes: r_long = (L_i + L_j) / 2, r_lat = (W_i + W_j) / 2
  (:func:`default_thresholds`): the ambient centre inside the host box inflated by the ambient box, i.e.
  overlapping boxes when both are aligned with the host heading.
"""

from __future__ import annotations

import numpy as np
from numba import njit, prange

from sumo_ai2.arrays import broadcast_lead, check_array

DEFAULT_DZ_MAX_M = 3.0
"""Vertical separation above which two vehicles are on different levels [m] (bridge clearance ~5 m)."""


def default_thresholds(host_length_m, host_width_m, ambient_length_m, ambient_width_m,
                       margin_long_m: float = 0.0, margin_lat_m: float = 0.0):
    """r_long = (L_i + L_j)/2 + margin_long, r_lat = (W_i + W_j)/2 + margin_lat (shapes broadcast) [m]."""
    r_long = 0.5 * (np.asarray(host_length_m) + np.asarray(ambient_length_m)) + margin_long_m
    r_lat = 0.5 * (np.asarray(host_width_m) + np.asarray(ambient_width_m)) + margin_lat_m
    return r_long, r_lat


@njit(cache=True, nogil=True)
def _entry(f0: float, f1: float, r: float):
    """Sub-interval [lo, hi] of tau in [0, 1] where |f0 + tau (f1 - f0)| <= r (lo > hi when empty)."""
    df = f1 - f0
    if abs(df) < 1e-12:
        return (0.0, 1.0) if abs(f0) <= r else (1.0, 0.0)
    t1 = (-r - f0) / df
    t2 = (r - f0) / df
    return max(min(t1, t2), 0.0), min(max(t1, t2), 1.0)


@njit(cache=True, nogil=True)
def _outcode(lon: float, lat: float, rl: float, rq: float) -> int:
    """Cohen-Sutherland outcode of (lon, lat) against the rectangle |lon| <= rl, |lat| <= rq."""
    code = 0
    if lon > rl:
        code |= 1
    elif lon < -rl:
        code |= 2
    if lat > rq:
        code |= 4
    elif lat < -rq:
        code |= 8
    return code


@njit(cache=True, nogil=True, parallel=True)
def _first_breach(frame, frame_row, amb, amb_row, r_long, r_lat, same_level, dt_s, out):
    """Kernel. frame (Ph, T, 4) [x, y, cos, sin]; amb (Pa, M, T, 2); frame_row, amb_row (P,) map each output
    row to its host / ambient row (broadcasting without copies); r_* (P, M); same_level (P, M, T) bool or
    shape (0, 0, 0) for "one level"; out (P, M).

    Walks each pair-mode forward in time and stops at the first breach. A step whose two end samples lie
    outside the same side of the rectangle (outcodes share a bit) is rejected without arithmetic; otherwise the
    step's linear interpolant of (lon, lat) is solved for its entry into both thresholds.
    """
    n_p, n_m, n_t = frame_row.shape[0], amb.shape[1], amb.shape[2]
    check_level = same_level.shape[0] > 0
    for p in prange(n_p):  # pair-modes in parallel (rows are independent)
        fp = frame_row[p]
        ap = amb_row[p]
        for m in range(n_m):
            rl = r_long[p, m]
            rq = r_lat[p, m]
            result = np.inf
            l_prev = 0.0
            q_prev = 0.0
            code_prev = 0
            lvl_prev = True
            for k in range(n_t):
                dx = amb[ap, m, k, 0] - frame[fp, k, 0]
                dy = amb[ap, m, k, 1] - frame[fp, k, 1]
                c = frame[fp, k, 2]
                s = frame[fp, k, 3]
                lon = dx * c + dy * s
                lat = dy * c - dx * s
                code = _outcode(lon, lat, rl, rq)
                lvl = same_level[p, m, k] if check_level else True
                if k == 0:
                    if lvl and code == 0:
                        result = 0.0
                        break
                elif (lvl or lvl_prev) and (code & code_prev) == 0:
                    lo_l, hi_l = _entry(l_prev, lon, rl)
                    lo_q, hi_q = _entry(q_prev, lat, rq)
                    lo = max(lo_l, lo_q)
                    if lo <= min(hi_l, hi_q):
                        result = (k - 1 + lo) * dt_s
                        break
                l_prev = lon
                q_prev = lat
                code_prev = code
                lvl_prev = lvl
            out[p, m] = result


def _row_map(lead_of: tuple, lead: tuple) -> np.ndarray:
    """Flat row of an array with leading shape ``lead_of`` for every entry of the broadcast ``lead``."""
    n = int(np.prod(lead_of)) if lead_of else 1
    rows = np.arange(n).reshape(lead_of) if lead_of else np.zeros((), int)
    pad = (1,) * (len(lead) - len(lead_of))
    return np.ascontiguousarray(np.broadcast_to(rows.reshape(pad + rows.shape), lead).reshape(-1))


def _host_frames(host: np.ndarray) -> np.ndarray:
    """(H, T, 4) [x, y, cos psi, sin psi] of host paths (..., T, 3), the leading dims flattened."""
    frame = np.concatenate([host[..., :2], np.cos(host[..., 2:]), np.sin(host[..., 2:])], axis=-1)
    return np.ascontiguousarray(frame.reshape(-1, host.shape[-2], 4))


def hf_ttc_rows(host: np.ndarray, host_row: np.ndarray, ambient: np.ndarray, r_long_m, r_lat_m,
                dt_s: float) -> np.ndarray:
    """HF-TTC of P gathered pair-modes against shared host paths, on one level.

    Args:
        host: (H, T, 3) host paths [x_m, y_m, heading_rad]. host_row: (P,) int, the host path of each pair-mode.
        ambient: (P, T, 2) ambient positions. r_long_m, r_lat_m: (P,) thresholds [m]. dt_s: spacing [s].

    Returns:
        (P,) HF-TTC [s] from the first sample (inf: no breach), as :func:`hf_ttc`.
    """
    host = check_array("host", host, trailing=(None, 3))
    amb = check_array("ambient", ambient, trailing=(None, 2))
    p, n_t = amb.shape[0], amb.shape[1]
    if host.ndim != 3 or host.shape[1] != n_t:
        raise ValueError(f"host: expected (H, {n_t}, 3), got {host.shape}")
    rows = np.ascontiguousarray(np.asarray(host_row, dtype=np.int64).reshape(p))
    r_long = np.ascontiguousarray(np.broadcast_to(np.asarray(r_long_m, float), (p,)).reshape(p, 1))
    r_lat = np.ascontiguousarray(np.broadcast_to(np.asarray(r_lat_m, float), (p,)).reshape(p, 1))
    out = np.empty((p, 1))
    _first_breach(_host_frames(host), rows, np.ascontiguousarray(amb.reshape(p, 1, n_t, 2)), np.arange(p),
                  r_long, r_lat, np.zeros((0, 0, 0), dtype=np.bool_), float(dt_s), out)
    return out[:, 0]


def hf_ttc(host: np.ndarray, ambient: np.ndarray, dt_s: float, r_long_m, r_lat_m,
           dz_m=None, dz_max_m: float = DEFAULT_DZ_MAX_M) -> np.ndarray:
    """HF-TTC of every host-ambient pair and mode.

    Args:
        host: (..., T, 3) host path [x_m, y_m, heading_rad] at t0, t0 + dt, ...
        ambient: (..., M, T, 2) ambient mode positions [x_m, y_m] at the same times.
        dt_s: sample spacing [s].
        r_long_m, r_lat_m: thresholds [m], broadcastable to (..., M).
        dz_m: optional vertical separation [m] broadcastable to (..., M, T).
        dz_max_m: vertical separation above which samples are on different levels [m].

    Returns:
        (..., M) HF-TTC [s] measured from t0; inf where no breach within the horizon.
    """
    host = check_array("host", host, trailing=(None, 3))
    ambient = check_array("ambient", ambient, trailing=(None, None, 2), keep_float32=True)
    n_t, n_m = host.shape[-2], ambient.shape[-3]
    if ambient.shape[-2] != n_t:
        raise ValueError(f"ambient: {ambient.shape[-2]} time samples, host has {n_t} ({host.shape})")
    if not (np.isfinite(dt_s) and dt_s > 0):
        raise ValueError(f"dt_s must be a positive number, got {dt_s!r}")
    r_long = check_array("r_long_m", r_long_m, allow_inf=False)
    r_lat = check_array("r_lat_m", r_lat_m, allow_inf=False)
    lead = broadcast_lead(("host", "ambient"), (host.shape[:-2], ambient.shape[:-3]))
    out_shape = broadcast_lead(("host/ambient", "r_long_m", "r_lat_m"), (lead + (n_m,), r_long.shape, r_lat.shape))
    lead = out_shape[:-1]
    # cos/sin once per host sample; broadcasting over ambient vehicles is done by row maps, not copies
    frame = _host_frames(host)
    frame_row = _row_map(host.shape[:-2], lead)
    amb = np.ascontiguousarray(ambient.reshape(-1, n_m, n_t, 2))
    amb_row = _row_map(ambient.shape[:-3], lead)
    r_long = np.ascontiguousarray(np.broadcast_to(r_long, out_shape).reshape(-1, n_m))
    r_lat = np.ascontiguousarray(np.broadcast_to(r_lat, out_shape).reshape(-1, n_m))
    if dz_m is None:
        same = np.zeros((0, 0, 0), dtype=np.bool_)
    else:
        dz = check_array("dz_m", dz_m)
        same = np.ascontiguousarray(np.broadcast_to(np.abs(dz) <= dz_max_m, out_shape + (n_t,))
                                    .reshape(-1, n_m, n_t))
    out = np.empty((frame_row.shape[0], n_m))
    _first_breach(frame, frame_row, amb, amb_row, r_long, r_lat, same, float(dt_s), out)
    return out.reshape(out_shape)
