"""The road context of an analysis step per scene slot: held vehicles with their reason and stop line, oncoming
slots, the slots' lanes in their scene frames; and the "no network" form."""

import numpy as np

from sumo_ai2.dynamics.lane_follow import LaneReference
from sumo_ai2.records.road_context import AHEAD_M, SLOT_LANE_M, STEP_M, HoldReason, RoadContext, StopLines


def _lanes(x_m):
    """Straight lanes along +x from each vehicle's x [m] (V rows, world frame)."""
    v, p = len(x_m), int(AHEAD_M / STEP_M) + 1
    centre = np.zeros((v, p, 2))
    centre[..., 0] = np.asarray(x_m)[:, None] + np.arange(p) * STEP_M
    return LaneReference(STEP_M, centre, np.zeros(v), np.full(v, 3.2), np.zeros(v, bool), np.zeros(v, bool),
                         np.ones(v, bool))


def test_the_flat_form_is_a_flat_road_where_nobody_is_held():
    roads = RoadContext.flat(np.array([2, 0]))
    assert roads.grade.grade_rad.shape == (2, int(AHEAD_M / STEP_M) + 1) and not roads.grade.grade_rad.any()
    assert roads.can_meet is None and roads.stops is None and roads.routes_ahead == ((), ())
    slots = roads.at_slots(np.array([[2, 0], [0, -1]]), np.zeros((2, 2)), np.zeros(2), True, True)
    assert slots.hold is None and slots.held is None and slots.oncoming is None and slots.lanes is None


def test_slots_take_their_vehicles_hold_reason_and_stop_line():
    """Vehicle 1 waits at a red light 12 m ahead, vehicle 2 yields 3 m ahead; empty slots are never held."""
    stops = StopLines(np.array([HoldReason.NONE, HoldReason.RED, HoldReason.YIELD], np.int8),
                      np.array([np.inf, 12.0, 3.0]))
    roads = RoadContext.flat(np.array([0, 1]), stops=stops)
    slots = roads.at_slots(np.array([[0, 1, 2], [1, 2, -1]]), np.zeros((2, 2)), np.zeros(2), False, False)
    np.testing.assert_array_equal(slots.hold, [[HoldReason.NONE, HoldReason.RED, HoldReason.YIELD],
                                               [HoldReason.RED, HoldReason.YIELD, HoldReason.NONE]])
    np.testing.assert_array_equal(slots.held, [[False, True, True], [True, True, False]])
    np.testing.assert_array_equal(slots.stop_m[:, :2], [[np.inf, 12.0], [12.0, 3.0]])


def test_oncoming_slots_drive_the_other_way_in_another_lane():
    """Host 0 heads +x in lane a; 1 heads -x in lane b (oncoming), 2 heads -x in lane a (same lane: not), 3
    heads +x in lane b (same way: not)."""
    roads = RoadContext.flat(np.array([0]), lane_ids=np.array(["a", "b", "a", "b"], object),
                             heading_rad=np.array([0.0, np.pi, -np.pi, 0.1]))
    slots = roads.at_slots(np.array([[0, 1, 2, 3, -1]]), np.zeros((1, 2)), np.zeros(1), False, False)
    np.testing.assert_array_equal(slots.oncoming, [[False, True, False, False, False]])


def test_slot_lanes_are_in_their_scene_frames():
    """A scene at (10, 0) heading +y: vehicle 1's lane starting at x = 30 on the world x axis lies at scene
    (0, -20) and runs along -y there; only ``SLOT_LANE_M`` of it is kept; the empty slot is invalid."""
    roads = RoadContext.flat(np.array([0]), vehicle_lanes=_lanes([10.0, 30.0]))
    slots = roads.at_slots(np.array([[0, 1, -1]]), np.array([[10.0, 0.0]]), np.array([np.pi / 2]), True, True)
    assert slots.lanes.centre_xy.shape == (3, int(SLOT_LANE_M / STEP_M) + 1, 2)
    np.testing.assert_allclose(slots.lanes.centre_xy[1, 0], [0.0, -20.0], atol=1e-9)
    np.testing.assert_allclose(slots.lanes.centre_xy[1, 1] - slots.lanes.centre_xy[1, 0], [0.0, -1.0], atol=1e-9)
    np.testing.assert_array_equal(slots.lanes.valid, [True, True, False])
    assert slots.framed is not None and slots.framed.rows.shape == (1, 3)
