"""Array argument checks shared by the pure functions: a ValueError that names the argument."""

from __future__ import annotations

from typing import Sequence

import numpy as np


def check_array(name: str, value, trailing: Sequence[int | None] = (), allow_nan: bool = False,
                allow_inf: bool = True, keep_float32: bool = False) -> np.ndarray:
    """Return ``value`` as a float array, checking its trailing dimensions and finiteness.

    Args:
        name: argument name used in the error message.
        trailing: required sizes of the last dimensions (None = any size).
        allow_nan: accept NaN entries.
        allow_inf: accept +/-inf entries.
        keep_float32: a float32 array is returned as it is (no float64 copy: for large inputs of compiled
            kernels that read either); anything else becomes float64.

    Raises:
        ValueError: "<name>: ..." for a wrong shape, NaN or inf.
    """
    try:
        keep = keep_float32 and isinstance(value, np.ndarray) and value.dtype == np.float32
        arr = value if keep else np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name}: expected a numeric array, got {type(value).__name__}") from None
    if arr.ndim < len(trailing):
        raise ValueError(f"{name}: expected at least {len(trailing)} dimensions (..., "
                         f"{', '.join('*' if t is None else str(t) for t in trailing)}), got shape {arr.shape}")
    for i, size in enumerate(trailing):
        got = arr.shape[arr.ndim - len(trailing) + i]
        if size is not None and got != size:
            raise ValueError(f"{name}: expected trailing shape (..., "
                             f"{', '.join('*' if t is None else str(t) for t in trailing)}), got {arr.shape}")
    if arr.size and np.isfinite(np.sum(arr)):  # fast path: one pass, no temporaries
        return arr
    if not allow_nan and np.isnan(arr).any():
        raise ValueError(f"{name}: contains NaN")
    if not allow_inf and np.isinf(arr).any():
        raise ValueError(f"{name}: contains inf")
    return arr


def broadcast_lead(names: Sequence[str], shapes: Sequence[tuple]) -> tuple:
    """Broadcast leading shapes, raising a ValueError that names the arguments involved."""
    try:
        return np.broadcast_shapes(*shapes)
    except ValueError:
        desc = ", ".join(f"{n} {s}" for n, s in zip(names, shapes))
        raise ValueError(f"shapes do not broadcast: {desc}") from None


def wrap_angle(angle_rad):
    """Angles wrapped to [-pi, pi) [rad] (element-wise)."""
    return (np.asarray(angle_rad) + np.pi) % (2.0 * np.pi) - np.pi
