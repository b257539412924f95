"""Vehicle dynamics: the gradient-aware bicycle model, RK4 rollouts, control estimation, host behaviours.

Public API (names and shapes are stable):

- :func:`rollout` ``(x0 (..., 4), controls (..., T, 2), dt_s, grade=None) -> states (..., T + 1, 4)``
- :func:`derivative`, :data:`G_MPS2`, :func:`yaw_rate_from_steering`, :func:`steering_from_yaw_rate`
- :func:`estimate_controls` (10 Hz histories -> commanded [a, omega])
- :class:`Behaviour`, :func:`plan_host`, :func:`plan_hosts`, :func:`track_path` (host behaviour hypotheses)
- :class:`LaneReference`, :class:`LaneFollowing` (road-aware host plans: the lane ahead and the lateral plan)
- :func:`extend_modes` (beyond-horizon extension of predicted modes)
- :class:`GradeProfile` (grade ahead of K vehicles, a callable of distance travelled)
"""

from sumo_ai2.dynamics.behaviours import Behaviour, SelfPredictor, plan_host, plan_hosts, track_path
from sumo_ai2.dynamics.bicycle import G_MPS2, derivative, steering_from_yaw_rate, yaw_rate_from_steering
from sumo_ai2.dynamics.controls import ControlLimits, estimate_controls
from sumo_ai2.dynamics.extend import extend_modes
from sumo_ai2.dynamics.grade import GradeProfile, as_grade_fn
from sumo_ai2.dynamics.integrate import rk4_step, rollout
from sumo_ai2.dynamics.lane_follow import LaneFollowing, LaneReference

__all__ = [
    "Behaviour", "ControlLimits", "G_MPS2", "GradeProfile", "LaneFollowing", "LaneReference", "SelfPredictor",
    "as_grade_fn", "derivative",
    "estimate_controls", "extend_modes", "plan_host", "plan_hosts", "rk4_step", "rollout", "steering_from_yaw_rate",
    "track_path", "yaw_rate_from_steering",
]
