"""HGT model: masks, probabilities, topology, overfitting, with tiny models on synthetic scenes."""

import numpy as np
import pytest
import torch

from sumo_ai2.data.leaders import LEAD_WIDTH
from sumo_ai2.predict.loss import hgt_loss
from sumo_ai2.predict.model import HGT, HGTConfig, Interaction, infer_incidence

TINY = dict(d_model=16, d_ffn=32, n_heads=2, n_layers=2, n_modes=3, d_head_hidden=32)


def _scenes(s=4, n=5, seed=0, accel=None):
    """Vehicles in lanes moving along +x with constant speed and acceleration (closed-form positions)."""
    g = torch.Generator().manual_seed(seed)
    t = 0.1 * torch.arange(-29, 51, dtype=torch.float32)  # history t <= 0, future t > 0
    x0 = 20.0 * torch.rand(s, n, 1, generator=g) - 10.0
    y0 = 3.7 * torch.randint(-1, 2, (s, n, 1), generator=g).float()
    v0 = 20.0 + 5.0 * torch.rand(s, n, 1, generator=g)
    a = accel if accel is not None else 2.0 * torch.rand(s, n, 1, generator=g) - 1.0
    x = x0 + v0 * t + 0.5 * a * t**2
    xy = torch.stack([x, y0.expand_as(x)], dim=-1)  # (S, N, 80, 2)
    vel = torch.stack([v0[..., 0], torch.zeros(s, n)], dim=-1)
    return xy[:, :, :30], xy[:, :, 30:], vel


def _run(model, hist, mask, vel, plan, lead=None):
    return model(hist, torch.ones(hist.shape[:3], dtype=torch.bool), mask, vel, plan,
                 torch.ones(hist.shape[0], dtype=torch.bool), lead=lead)


MART_LIKE = dict(encoder="mlp", pair_history=False, decoder_basis=0, central_mode=False)
LEADERS = dict(leader_features=True)


@pytest.mark.parametrize("variant", [{}, MART_LIKE, LEADERS])
@pytest.mark.parametrize("interaction", list(Interaction))
def test_padded_agent_does_not_change_real_outputs(interaction, variant):
    torch.manual_seed(0)
    model = HGT(HGTConfig(**TINY, **variant, interaction=interaction)).eval()
    hist, fut, vel = _scenes()
    mask = torch.ones(4, 5, dtype=torch.bool)
    mask[:, 3:] = False
    plan = fut[:, :1, None, :, :].squeeze(2)  # (S, 1, T, 2): agent 0 is the host
    lead = torch.rand(4, 5, LEAD_WIDTH)
    traj1, logit1, inc1 = _run(model, hist, mask, vel, plan, lead)
    hist2, vel2, lead2 = hist.clone(), vel.clone(), lead.clone()
    hist2[:, 3:] = 1e4 * torch.randn_like(hist2[:, 3:])
    hist2[:, 4, 5] = float("nan")
    vel2[:, 3:] = -50.0
    lead2[:, 3:] = 1e3
    traj2, logit2, inc2 = _run(model, hist2, mask, vel2, plan, lead2)
    assert torch.allclose(traj1[:, :, :3], traj2[:, :, :3], atol=1e-5)
    assert torch.allclose(logit1[:, :, :3], logit2[:, :, :3], atol=1e-5)
    assert torch.equal(inc1, inc2)
    assert not inc1[:, 3:].any() and not inc1[:, :, 3:].any()


def _leader_change(n):
    """Two scenes of n agents (host = agent 0, its true future as the plan) and two sets of leader features
    that differ for agent 2 only: (hist, mask, vel, plan, lead, lead2)."""
    torch.manual_seed(0)
    hist, fut, vel = _scenes(s=2, n=n)
    lead = torch.rand(2, n, LEAD_WIDTH)
    lead2 = lead.clone()
    lead2[:, 2] += 1.0
    return hist, torch.ones(2, n, dtype=torch.bool), vel, fut[:, :1], lead, lead2


def test_leader_features_reach_the_agent_they_belong_to_only_with_the_option():
    hist, mask, vel, plan, lead, lead2 = _leader_change(3)
    with_leaders = HGT(HGTConfig(**TINY, leader_features=True)).eval()
    a, _, _ = _run(with_leaders, hist, mask, vel, plan, lead)
    b, _, _ = _run(with_leaders, hist, mask, vel, plan, lead2)
    assert not torch.allclose(a[:, :, 2], b[:, :, 2])  # agent 2's own prediction moves
    without = HGT(HGTConfig(**TINY)).eval()
    a, _, _ = _run(without, hist, mask, vel, plan, lead)
    b, _, _ = _run(without, hist, mask, vel, plan, lead2)
    assert torch.equal(a, b)


def test_hyperedge_attention_scope_follows_the_incidence():
    """attention_scope = "hyperedges": tau > 1 (singletons) cuts every agent off from the others, so another
    agent's leader features cannot reach it (with the scene-wide scope they do); tau = -1 (one group) makes the
    scope the whole scene, so the same weights give the same outputs under either scope."""
    hist, mask, vel, plan, lead, lead2 = _leader_change(4)
    moved = {}
    for scope in ("scene", "hyperedges"):
        torch.manual_seed(1)
        model = HGT(HGTConfig(**TINY, leader_features=True, tau=2.0, attention_scope=scope)).eval()
        a, _, inc = _run(model, hist, mask, vel, plan, lead)
        b, _, _ = _run(model, hist, mask, vel, plan, lead2)
        assert torch.equal(inc, torch.eye(4, dtype=torch.bool).expand(2, 4, 4))
        moved[scope] = (a[:, :, [0, 1, 3]] - b[:, :, [0, 1, 3]]).abs().max().item()
        assert not torch.allclose(a[:, :, 2], b[:, :, 2])  # agent 2's own prediction moves either way
    assert moved["hyperedges"] == 0.0 and moved["scene"] > 1e-4
    torch.manual_seed(2)
    scene = HGT(HGTConfig(**TINY, tau=-1.0)).eval()
    grouped = HGT(HGTConfig(**TINY, tau=-1.0, attention_scope="hyperedges")).eval()
    grouped.load_state_dict(scene.state_dict())
    assert torch.allclose(_run(scene, hist, mask, vel, plan)[0], _run(grouped, hist, mask, vel, plan)[0], atol=1e-6)
    with pytest.raises(ValueError, match="attention_scope"):
        HGTConfig(attention_scope="all")


def test_shapes_and_probabilities_sum_to_one():
    model = HGT(HGTConfig(**TINY)).eval()
    hist, fut, vel = _scenes(s=3, n=4)
    plans = torch.stack([fut[:, 0], fut[:, 0] + 1.0], dim=1)  # (S, B=2, T, 2)
    traj, logits, inc = _run(model, hist, torch.ones(3, 4, dtype=torch.bool), vel, plans)
    assert traj.shape == (3, 2, 4, 3, 50, 2) and logits.shape == (3, 2, 4, 3) and inc.shape == (3, 4, 4)
    prob = torch.softmax(logits, dim=-1)
    assert torch.allclose(prob.sum(-1), torch.ones(3, 2, 4), atol=1e-6)
    # different host plans give different predictions (the plan reaches the decoder)
    assert not torch.allclose(traj[:, 0], traj[:, 1])


def test_incidence_follows_tau():
    n0 = torch.randn(2, 6, 8)
    mask = torch.tensor([[1, 1, 1, 1, 0, 0], [1, 1, 1, 1, 1, 1]], dtype=torch.bool)
    one_group = infer_incidence(n0, mask, tau=-1.0)
    expected = mask[:, :, None] & mask[:, None, :]
    assert torch.equal(one_group, expected)  # every real hyperedge holds every real agent
    singletons = infer_incidence(n0, mask, tau=1.01)
    assert torch.equal(singletons, torch.diag_embed(mask))
    # an intermediate tau: H[v, e] = cos(n_e, n_v) >= tau, checked against numpy
    z = n0.numpy() / np.linalg.norm(n0.numpy(), axis=-1, keepdims=True)
    cos = np.einsum("sid,sjd->sij", z, z)
    ref = ((cos >= 0.2) | np.eye(6, dtype=bool)) & expected.numpy()
    assert np.array_equal(infer_incidence(n0, mask, tau=0.2).numpy(), ref.transpose(0, 2, 1))


def test_tiny_model_overfits_a_handful_of_scenes():
    torch.manual_seed(0)
    model = HGT(HGTConfig(**TINY))
    hist, fut, vel = _scenes(s=4, n=4, seed=1, accel=torch.tensor([-2.5, 2.5]).repeat(8).view(4, 4, 1))
    mask = torch.ones(4, 4, dtype=torch.bool)
    valid = torch.ones(4, 4, 50, dtype=torch.bool)
    scored = mask.clone()
    scored[:, 0] = False
    opt = torch.optim.Adam(model.parameters(), lr=3e-3)
    losses = []
    for _ in range(150):
        traj, logits, _ = _run(model, hist, mask, vel, fut[:, :1])
        loss, _parts = hgt_loss(traj[:, 0], logits[:, 0], fut, valid, scored, beta=0.0)
        opt.zero_grad()
        loss.backward()
        opt.step()
        losses.append(float(loss.detach()))
    assert losses[-1] < losses[0] / 10.0


def test_anchor_priors_closed_form():
    model = HGT(HGTConfig(**{**TINY, "n_modes": 3}, anchor_accel_mps2=1.0))
    prior = model.anchors(torch.zeros(1, 1, 2), torch.tensor([[[0.0, 2.0]]]))  # 2 m/s along +y
    # a = -1: stops after 2 s at 2 m; a = 0: 2 t; a = +1: 2 t + t^2 / 2 (t = 1, 2, 5 s)
    expected = torch.tensor([[1.5, 2.0, 2.0], [2.0, 4.0, 10.0], [2.5, 6.0, 22.5]])
    assert torch.allclose(prior[0, 0, :, [9, 19, 49], 1], expected, atol=1e-5)
    assert torch.allclose(prior[..., 0], torch.zeros(()))


def test_smooth_basis_is_orthonormal_and_starts_at_zero():
    from sumo_ai2.predict.model import smooth_basis

    b = smooth_basis(50, 6).double()
    assert torch.allclose(b.T @ b / 50.0, torch.eye(6, dtype=torch.float64), atol=1e-5)
    # the span is the polynomials tau .. tau^6 (no constant): t^2 on the grid is reproduced exactly
    tau = torch.arange(1, 51, dtype=torch.float64) / 50.0
    coef = torch.linalg.lstsq(b, tau**2).solution
    assert torch.allclose(b @ coef, tau**2, atol=1e-6)
    assert not torch.allclose(b @ torch.linalg.lstsq(b, torch.ones(50, dtype=torch.float64)).solution,
                              torch.ones(50, dtype=torch.float64), atol=1e-2)  # a constant is not in the span


def test_central_mode_is_the_weighted_mean_of_the_others():
    torch.manual_seed(0)
    model = HGT(HGTConfig(**{**TINY, "n_modes": 4}, central_mode=True)).eval()
    hist, fut, vel = _scenes(s=2, n=3)
    traj, logits, _ = _run(model, hist, torch.ones(2, 3, dtype=torch.bool), vel, fut[:, :1])
    w = torch.softmax(logits[..., 1:], dim=-1)  # (S, B, N, 3)
    ref = (w[..., None, None] * traj[..., 1:, :, :]).sum(-3)
    assert torch.allclose(traj[..., 0, :, :], ref, atol=1e-5)


def test_mixture_average_is_the_error_of_the_mean_path():
    from sumo_ai2.predict.loss import Average

    traj = torch.zeros(1, 2, 2, 50, 2)
    traj[0, 1, 0, :, 0] = 2.0  # agent 1: modes at x = 2 and x = -2 for every step
    traj[0, 1, 1, :, 0] = -2.0
    logits = torch.zeros(1, 2, 2)
    logits[0, 1] = torch.tensor([np.log(3.0), 0.0])  # p = (0.75, 0.25): mean path at x = 1
    fut = torch.zeros(1, 2, 50, 2)
    valid = torch.ones(1, 2, 50, dtype=torch.bool)
    scored = torch.tensor([[False, True]])
    _, parts = hgt_loss(traj, logits, fut, valid, scored, beta=0.0, average=Average.MIXTURE)
    assert parts["average"] == pytest.approx(1.0)  # (0.75 * 2 - 0.25 * 2)^2
    assert parts["best"] == pytest.approx(4.0)
    _, parts = hgt_loss(traj, logits, fut, valid, scored, beta=0.0, average=Average.UNIFORM)
    assert parts["average"] == pytest.approx(4.0)



def test_centre_margin_makes_mode_zero_the_target_unless_clearly_beaten():
    traj = torch.zeros(1, 2, 2, 50, 2)
    traj[0, 1, 0, :, 0] = 1.2 ** 0.5  # mode 0: squared error 1.2; mode 1: 1.0 (the truth is x = 0)
    traj[0, 1, 1, :, 0] = 1.0
    logits = torch.zeros(1, 2, 2)
    logits[0, 1] = torch.tensor([2.0, 0.0])
    args = (traj, logits, torch.zeros(1, 2, 50, 2), torch.ones(1, 2, 50, dtype=torch.bool),
            torch.tensor([[False, True]]))
    _, plain = hgt_loss(*args, centre_margin=0.0)
    _, margin = hgt_loss(*args, centre_margin=0.5)  # 1.0 * 1.5 > 1.2: mode 0 becomes the target
    soft = np.log1p(np.exp(-2.0))
    assert plain["ce"] == pytest.approx(2.0 + soft, rel=1e-5)  # target mode 1
    assert margin["ce"] == pytest.approx(soft, rel=1e-5)  # target mode 0
    assert plain["best"] == margin["best"] == pytest.approx(1.0)  # winner-takes-all keeps the plain argmin
    _, beaten = hgt_loss(*args, centre_margin=0.1)  # 1.0 * 1.1 < 1.2: mode 1 still clearly better
    assert beaten["ce"] == pytest.approx(2.0 + soft, rel=1e-5)
