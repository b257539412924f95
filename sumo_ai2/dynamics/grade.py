"""Road-grade input of a rollout: the gradient angle as a function of distance travelled.

A rollout integrates the distance travelled ``s`` alongside the state, so the grade a vehicle meets changes as
it drives into a sag or over a crest (the gradient is not a constant of the rollout).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Union

import numpy as np

GradeFn = Callable[[np.ndarray], np.ndarray]
"""Maps distance travelled [m], any shape, to the grade angle [rad] of the same shape."""

GradeLike = Union[None, float, GradeFn]


@dataclass(frozen=True)
class GradeProfile:
    """Grade angles ahead of K vehicles, sampled every ``step_m`` from each vehicle's current position.

    Attributes:
        step_m: spacing of the samples along the path [m].
        grade_rad: (K, S) grade angle [rad] at distances ``0, step_m, ..., (S-1) step_m``; beyond the last
            sample the last value holds.

    Calling it with distances of shape (K, ...) interpolates linearly, row k on vehicle k's profile.
    """

    step_m: float
    grade_rad: np.ndarray

    def __post_init__(self):
        g = np.asarray(self.grade_rad, dtype=float)
        if g.ndim != 2 or g.shape[1] < 1:
            raise ValueError(f"grade_rad must be (K, S) with S >= 1, got shape {g.shape}")
        if not self.step_m > 0:
            raise ValueError(f"step_m must be > 0, got {self.step_m}")
        object.__setattr__(self, "grade_rad", g)

    def take(self, rows) -> "GradeProfile":
        """The profiles of vehicles ``rows`` only."""
        return GradeProfile(self.step_m, self.grade_rad[rows])

    def __call__(self, distance_m: np.ndarray) -> np.ndarray:
        d = np.asarray(distance_m, dtype=float)
        k, s = self.grade_rad.shape
        if d.shape[:1] != (k,):
            raise ValueError(f"distance_m must have leading dimension K={k}, got shape {d.shape}")
        pos = np.clip(d.reshape(k, -1) / self.step_m, 0.0, s - 1)
        lo = np.floor(pos).astype(int)
        hi = np.minimum(lo + 1, s - 1)
        w = pos - lo
        rows = np.arange(k)[:, None]
        out = (1.0 - w) * self.grade_rad[rows, lo] + w * self.grade_rad[rows, hi]
        return out.reshape(d.shape)


def as_grade_fn(grade: GradeLike) -> GradeFn:
    """Normalise a rollout's ``grade`` argument (None = flat, float = constant [rad], or a callable)."""
    if grade is None:
        return lambda s: np.zeros_like(s)
    if callable(grade):
        return grade
    value = float(grade)
    if not np.isfinite(value) or abs(value) >= np.pi / 2:
        raise ValueError(f"grade must be a finite angle in radians with |grade| < pi/2, got {grade!r}")
    return lambda s: np.full_like(s, value)
