"""A critical-pair snapshot owns its arrays: it must not keep a whole analysis step's results alive."""

from types import SimpleNamespace

import numpy as np

from sumo_ai2.analysis.observe import snapshot


def test_snapshot_copies_instead_of_viewing_the_step_results():
    s_, b_, n_, m_ = 3, 2, 4, 6
    rng = np.random.default_rng(0)
    res = SimpleNamespace(
        behaviours=("self_prediction", "traditional"),
        host_plans=rng.normal(size=(s_, b_, 71, 4)), modes_xy=rng.normal(size=(s_, b_, n_, m_, 51, 2)),
        prob=np.full((s_, b_, n_, m_), 1.0 / m_), hfttc_s=rng.uniform(0, 7, (s_, b_, n_, m_)),
        incidence=np.zeros((s_, n_, n_), bool))
    batch = SimpleNamespace(agent_mask=np.ones((s_, n_), bool), hist_valid=np.ones((s_, n_, 30), bool),
                            hist_xy=rng.normal(size=(s_, n_, 30, 2)))
    scenes = SimpleNamespace(batch=batch, agents=np.arange(s_ * n_).reshape(s_, n_))
    frame = SimpleNamespace(time_s=10.0, ids=[f"v{i}" for i in range(s_ * n_)])
    snap = snapshot(res, scenes, frame, 1, 2)
    np.testing.assert_array_equal(snap.ambient_modes_xy_m, res.modes_xy[1, :, 2])
    np.testing.assert_array_equal(snap.host_plans_xy_m, res.host_plans[1, :, :, :2])
    for name, source in [("ambient_modes_xy_m", res.modes_xy), ("host_plans_xy_m", res.host_plans),
                         ("probability", res.prob), ("hfttc_s", res.hfttc_s), ("host_history_xy_m", batch.hist_xy),
                         ("ambient_history_xy_m", batch.hist_xy), ("others_xy_m", batch.hist_xy)]:
        assert not np.shares_memory(getattr(snap, name), source), name
    assert snap.host_id == "v4" and snap.ambient_id == "v6"
