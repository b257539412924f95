"""Leader-chain features: the first few vehicles ahead of each vehicle in its own lane band.

Why: on a freeway a vehicle's next 5 s follow from the vehicles in front of it, and those are often outside
the scene (the host's nearest neighbours within 40 m). On the simulated highway, with the full traffic state
the irreducible 5 s error is 0.5-1.0 m while constant velocity scores 4.3-5.1 m; a small regression on the
vehicle's own speed history scores 3.11 m (longitudinal) and 2.83 / 2.67 / 2.63 m with its first 1 / 2 / 3
leaders (measured on the training recording, held-out frames 4500-5999). So every agent carries these
features, computed from *all* vehicles of its frame, not only those of its scene.

Definition (documented choice): for vehicle i at one frame, a leader candidate j is in the same frame, ahead
of i's centre along i's heading (dx > 0.1 m), within ``band_m`` of i's heading line (|dy| < 1.6 m: half a
lane), on the same level (|dz| <= 3 m: not on an overpass) and heading the same way (cos of the heading
difference > 0.7), within ``reach_m`` (150 m); candidates are ordered by dx and the first
``n_leaders`` are the chain k = 1, 2, 3. Features (SI units, scaled to O(1)):

======  =====================================================================================
index   meaning
======  =====================================================================================
0       own length / 10 m
1+5k    leader k present (1 or 0; the rest of its block is 0 when absent)
2+5k    bumper gap to the vehicle before it in the chain (i for k = 1) / 50 m, clipped to [-5, 150] m
3+5k    leader speed minus own speed / 10 m/s
4+5k    leader's speed change over the last 1 s / 10 m/s (0 where its speed 1 s ago is unknown)
5+5k    leader length / 10 m
======  =====================================================================================

They contain no signed lateral quantity, so they are unchanged by mirroring a scene across the host's
heading (the training augmentation).
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

N_LEADERS = 3
LEAD_BLOCK = 5
LEAD_WIDTH = 1 + LEAD_BLOCK * N_LEADERS
LANE_HALF_WIDTH_M = 1.6  # "in the same lane": within this distance of a vehicle's heading line

_LEN_SCALE_M = 10.0
_GAP_SCALE_M = 50.0
_SPEED_SCALE_MPS = 10.0


def leader_features(group: np.ndarray, x_m: np.ndarray, y_m: np.ndarray, z_m: np.ndarray,
                    heading_rad: np.ndarray, speed_mps: np.ndarray, speed_1s_ago_mps: np.ndarray,
                    length_m: np.ndarray, band_m: float = LANE_HALF_WIDTH_M, dz_max_m: float = 3.0,
                    reach_m: float = 150.0, k_query: int = 48) -> np.ndarray:
    """Leader-chain features (R, LEAD_WIDTH) float32 of R vehicle rows; see the module docstring.

    Args:
        group: (R,) int frame of each row; only rows of the same group are each other's leaders.
        x_m, y_m, z_m, heading_rad, speed_mps, length_m: (R,) state of each row (SI, world frame).
        speed_1s_ago_mps: (R,) speed 1 s earlier, NaN where unknown.
        k_query: nearest rows examined per row (enough for three leaders in a jam on six lanes).

    Rows with a NaN position or heading have no leaders and lead nobody; other NaN values become 0.
    """
    r = len(x_m)
    out = np.zeros((r, LEAD_WIDTH), np.float32)
    if r == 0:
        return out
    out[:, 0] = length_m / _LEN_SCALE_M
    _, gid = np.unique(np.asarray(group), return_inverse=True)
    separation = 10.0 * reach_m + float(np.ptp(x_m) + np.ptp(y_m))
    tree = cKDTree(np.column_stack([x_m, y_m, gid * separation]))
    k = min(k_query + 1, r)
    _, nb = tree.query(tree.data, k=k, distance_upper_bound=reach_m)
    nb = nb.reshape(r, k)
    found = nb < r
    j = np.where(found, nb, 0)
    c, s = np.cos(heading_rad)[:, None], np.sin(heading_rad)[:, None]
    ddx, ddy = x_m[j] - x_m[:, None], y_m[j] - y_m[:, None]
    dx, dy = c * ddx + s * ddy, c * ddy - s * ddx
    same_way = np.cos(heading_rad[j] - heading_rad[:, None]) > 0.7
    cand = found & (dx > 0.1) & (np.abs(dy) < band_m) & (np.abs(z_m[j] - z_m[:, None]) <= dz_max_m) & same_way
    key = np.where(cand, dx, np.inf)
    if key.shape[1] < N_LEADERS:  # fewer vehicles than leader slots (a frame of one or two vehicles)
        pad = N_LEADERS - key.shape[1]
        key = np.pad(key, ((0, 0), (0, pad)), constant_values=np.inf)
        j = np.pad(j, ((0, 0), (0, pad)))
    order = np.argsort(key, axis=1)[:, :N_LEADERS]
    rows = np.arange(r)[:, None]
    lead_dx, lead_j = key[rows, order], j[rows, order]  # (R, n)
    present = np.isfinite(lead_dx)
    prev_dx = np.concatenate([np.zeros((r, 1)), np.where(present, lead_dx, 0.0)[:, :-1]], axis=1)
    prev_len = np.concatenate([length_m[:, None], length_m[lead_j][:, :-1]], axis=1)
    gap = np.clip(lead_dx - prev_dx - 0.5 * (length_m[lead_j] + prev_len), -5.0, 150.0) / _GAP_SCALE_M
    dv = (speed_mps[lead_j] - speed_mps[:, None]) / _SPEED_SCALE_MPS
    dv_1s = np.nan_to_num(speed_mps[lead_j] - speed_1s_ago_mps[lead_j], nan=0.0) / _SPEED_SCALE_MPS
    block = np.stack([np.ones_like(gap), gap, dv, dv_1s, length_m[lead_j] / _LEN_SCALE_M], axis=-1)  # (R, n, 5)
    block = np.where(present[..., None], block, 0.0)
    out[:, 1:] = block.reshape(r, -1)
    return np.nan_to_num(out, nan=0.0, posinf=0.0, neginf=0.0)  # a NaN state never reaches the model
