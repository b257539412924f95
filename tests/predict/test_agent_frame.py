"""Agent-frame encoding once per vehicle, and the decoder evaluated per agent / per plan / on chosen rows only:
each checked against the plain formula it replaces (an independent computation in the test)."""

import math

import numpy as np
import pytest
import torch
import torch.nn.functional as F

from sumo_ai2.predict.api import Predictor
from sumo_ai2.predict.encoders import _POS_SCALE_M, agent_frame_features
from sumo_ai2.predict.features import SceneTensors, agent_keys
from sumo_ai2.predict.model import HGT, HGTConfig

TINY = dict(d_model=16, d_ffn=32, n_heads=2, n_layers=1, n_modes=3, d_head_hidden=16, leader_features=True)


def _rotate(xy, angle):
    c, s = math.cos(angle), math.sin(angle)
    return torch.stack([c * xy[..., 0] - s * xy[..., 1], s * xy[..., 0] + c * xy[..., 1]], dim=-1)


def test_agent_frame_features_closed_form_and_invariance():
    """A vehicle driving at 12 m/s along heading 0.7 rad: its own-frame history is (-12 (T-1-k) 0.1, 0) / 10 and
    its velocity (12, 0) / 10 at every step after the first, whatever frame the positions are given in."""
    t = 0.1 * torch.arange(-29, 1, dtype=torch.float32)
    psi = 0.7
    xy = torch.stack([5.0 + 12 * t * math.cos(psi), -3.0 + 12 * t * math.sin(psi)], dim=-1)[None]  # (1, 30, 2)
    valid = torch.ones(1, 30, dtype=torch.bool)
    f = agent_frame_features(xy, valid, torch.tensor([psi]), 0.1)[0]
    assert torch.allclose(f[:, 0], 1.2 * t, atol=1e-5) and torch.allclose(f[:, 1], torch.zeros(30), atol=1e-5)
    assert torch.allclose(f[1:, 2], torch.full((29,), 1.2), atol=1e-4) and f[0, 2] == 0
    assert torch.allclose(f[:, 3], torch.zeros(30), atol=1e-4) and bool((f[:, 4] == 1).all())
    moved = _rotate(xy, -1.9) + torch.tensor([40.0, 7.0])  # another scene frame: rotated and shifted
    g = agent_frame_features(moved, valid, torch.tensor([psi - 1.9]), 0.1)[0]
    assert torch.allclose(f, g, atol=1e-4)


def _two_scenes(seed=0):
    """Five vehicles seen from two hosts: the same world histories in two scene frames (S=2, N=4)."""
    g = torch.Generator().manual_seed(seed)
    t = 0.1 * torch.arange(-29, 1, dtype=torch.float32)
    heading = 0.3 * torch.rand(5, generator=g) - 0.15
    speed = 10 + 10 * torch.rand(5, generator=g)
    start = torch.stack([40 * torch.rand(5, generator=g), 3.5 * torch.arange(5.0) - 7], dim=-1)
    world = start[:, None] + speed[:, None, None] * t[None, :, None] * torch.stack(
        [torch.cos(heading), torch.sin(heading)], -1)[:, None]  # (5, 30, 2)
    slots = [[0, 1, 2, 3], [3, 2, 4, -1]]
    hist, head, vel = torch.zeros(2, 4, 30, 2), torch.zeros(2, 4), torch.zeros(2, 4, 2)
    for s, row in enumerate(slots):
        host = row[0]
        origin, h0 = world[host, -1], float(heading[host])
        for n, v in enumerate(row):
            if v < 0:
                continue
            hist[s, n] = _rotate(world[v] - origin, -h0)
            head[s, n] = heading[v] - h0
            vel[s, n] = speed[v] * torch.stack([torch.cos(head[s, n]), torch.sin(head[s, n])])
    mask = torch.tensor(slots) >= 0
    ids = np.array([[str(v) if v >= 0 else "" for v in row] for row in slots], dtype=object)
    key = torch.as_tensor(agent_keys(ids, np.zeros(2, np.int64), mask.numpy()))
    x = SceneTensors(hist, torch.ones(2, 4, 30, dtype=torch.bool) & mask[..., None], mask, vel, None, head, key)
    return x, world


def test_each_vehicle_is_encoded_once_with_the_same_result():
    torch.manual_seed(0)
    model = HGT(HGTConfig(**TINY, agent_frame=True)).eval()
    x, _ = _two_scenes()
    rows = []
    hook = model.encoder.register_forward_hook(lambda _m, inp, _o: rows.append(inp[0].shape[:-2].numel()))
    valid = x.hist_valid & x.agent_mask[..., None]
    with torch.no_grad():
        once = model.embed_history(x.hist_xy, valid, x.agent_mask, x.cur_vel, x.heading, x.key)
        each = model.embed_history(x.hist_xy, valid, x.agent_mask, x.cur_vel, x.heading, None)
    hook.remove()
    assert rows[0] == 5  # five distinct vehicles in seven real slots
    assert rows[1] == 8  # per slot: every slot of the two scenes
    m = x.agent_mask
    assert torch.allclose(once[m], each[m], atol=1e-5)
    # the history part is scene-free: vehicle 3 (host of scene 1) in slot (0, 3) and (1, 0) differs only by pose
    pose = model.pose_in(torch.cat([x.hist_xy[:, :, -1] / 50, torch.cos(x.heading)[..., None],
                                    torch.sin(x.heading)[..., None], x.cur_vel / 10], -1))
    assert torch.allclose(once[0, 3] - pose[0, 3], once[1, 0] - pose[1, 0], atol=1e-5)


def test_split_decoder_equals_the_concatenated_formula():
    """Plan embedding on (plan - position) flattened, heads on [n_L; n_0; Z]: the formulas of the paper's F_emb
    and heads written out here, against the per-plan / per-agent evaluation and against rows-only decoding."""
    torch.manual_seed(1)
    model = HGT(HGTConfig(**TINY, agent_frame=True)).eval()
    x, _ = _two_scenes(3)
    plans = torch.randn(2, 3, 50, 2).cumsum(-2)
    plan_valid = torch.tensor([True, False])
    with torch.no_grad():
        enc = model.encode(x.hist_xy, x.hist_valid, x.agent_mask, x.cur_vel, **x.model_inputs())
        traj, logits = model.decode(enc, plans, plan_valid)
        rel = plans[:, :, None] - enc.cur_xy[:, None, :, None, :]  # (S, B, N, T, 2)
        z = model.plan.mlp(rel.flatten(-2) / _POS_SCALE_M)
        z = torch.where(plan_valid[:, None, None, None], z, model.plan.no_host)
        feats = torch.cat([torch.cat([enc.n_final, enc.n0], -1)[:, None].expand(-1, 3, -1, -1), z], -1)
        h = model.heads
        hidden = F.relu(torch.einsum("...i,mih->...mh", feats, h.w1) + h.b1)
        out = torch.einsum("...mh,mho->...mo", hidden, h.w2) + h.b2
        assert torch.allclose(logits, out[..., -1], atol=1e-4)
        coef = torch.einsum("tk,...kc->...tc", h.basis, out[..., :-1].unflatten(-1, (-1, 2)))
        prior = model.anchors(enc.cur_xy, enc.cur_vel)[:, None]
        plain = prior + coef
        w = torch.softmax(out[..., -1][..., 1:], -1)[..., None, None]
        plain = torch.cat([(w * plain[..., 1:, :, :]).sum(-3, keepdim=True), plain[..., 1:, :, :]], -3)
        assert torch.allclose(traj, plain, atol=1e-3)
        rows = x.agent_mask.clone()
        rows[:, 0] = False
        part, part_logits = model.decode(enc, plans, plan_valid, rows)
    si, ni = torch.nonzero(rows, as_tuple=True)
    assert part.shape == (len(si), 3, 3, 50, 2)
    assert torch.allclose(part, traj[si, :, ni], atol=1e-4)
    assert torch.allclose(part_logits, logits[si, :, ni], atol=1e-5)


@pytest.mark.parametrize("agent_frame", [False, True])
def test_predictor_rows_only_and_whole_batch_encoding(agent_frame):
    """Predictor.predict_tensors: the rows asked for equal a full prediction (also across chunks, where the
    vehicles are encoded once over the whole batch); the others are zero paths with equal mode probabilities."""
    torch.manual_seed(2)
    model = HGT(HGTConfig(**TINY, agent_frame=agent_frame))
    p = Predictor(model, {}, device="cpu")
    x, _ = _two_scenes(4)
    plans = np.cumsum(np.random.default_rng(0).normal(size=(2, 2, 50, 2)), axis=-2)
    full, full_p, inc = p.predict_tensors(x, plans)
    rows = np.asarray(x.agent_mask).copy()
    rows[:, 0] = False
    part, part_p, inc2 = p.predict_tensors(x, plans, chunk=1, rows=rows)
    sel = rows[:, None].repeat(2, 1)  # (S, B, N)
    assert np.allclose(part[sel], full[sel], atol=1e-4) and np.allclose(part_p[sel], full_p[sel], atol=1e-6)
    assert (part[~sel] == 0).all() and np.allclose(part_p[~sel], 1 / 3)
    assert (inc == inc2).all()
