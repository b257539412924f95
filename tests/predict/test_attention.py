"""The relative attention with the pair terms folded into the queries, against the formula it evaluates
(Shaw et al. 2018, as in the GroupAttention docstring) written out with r_ij formed; and the decoder's in-place
inference path against its training (autograd) path."""

import math

import torch
import torch.nn.functional as F

from sumo_ai2.predict.model import HGT, HGTConfig


def _plain_attention(att_layer, n, h, incidence, allowed, pair_hidden, pair_out):
    """alpha_ij = softmax_j(q_i . (k_j + r_ij) / sqrt(d_h)), y_i = sum_j alpha_ij (v_j + r_ij), r_ij = W_r
    pair_out(pair_hidden_ij) + b_r; q/k/v with the mean of the incident hyperedges' projections added."""
    s, k, d = n.shape
    nh = att_layer.n_heads
    hs = d // nh
    qkv = att_layer.node_qkv(n)
    if att_layer.edge_qkv is not None:
        w = incidence.float()
        qkv = qkv + (w @ att_layer.edge_qkv(h)) / w.sum(-1, keepdim=True).clamp(min=1.0)
    q, key, v = (t.reshape(s, k, nh, hs) for t in qkv.split(d, -1))
    r = att_layer.pair_proj(pair_out(pair_hidden)).reshape(s, k, k, nh, hs)  # (S, i, j, nh, hs)
    y = torch.zeros(s, k, nh, hs)
    for si in range(s):
        for i in range(k):
            for hd in range(nh):
                logit = torch.stack([q[si, i, hd] @ (key[si, j, hd] + r[si, i, j, hd]) for j in range(k)])
                logit = logit / math.sqrt(hs)
                logit = logit.masked_fill(~allowed[si, i], float("-inf"))
                alpha = torch.softmax(logit, 0)
                y[si, i, hd] = sum(alpha[j] * (v[si, j, hd] + r[si, i, j, hd]) for j in range(k))
    return att_layer.proj(y.reshape(s, k, d))


def test_folded_pair_terms_equal_the_plain_relative_attention():
    torch.manual_seed(3)
    cfg = HGTConfig(d_model=16, d_ffn=32, n_heads=4, n_layers=1, n_modes=3, d_head_hidden=16, relative_attention=True)
    model = HGT(cfg).eval()
    att = model.layers[0].attn
    s, k, e = 3, 5, 5
    n, h = torch.randn(s, k, 16), torch.randn(s, e, 16)
    incidence = torch.rand(s, k, e) > 0.5
    allowed = (torch.rand(s, k, k) > 0.4) | torch.eye(k, dtype=torch.bool)
    pair_hidden = torch.relu(torch.randn(s, k, k, 16))
    with torch.no_grad():
        got = att(n, h, incidence, allowed, (pair_hidden, model.pair[2]))
        want = _plain_attention(att, n, h, incidence, allowed, pair_hidden, model.pair[2])
    assert torch.allclose(got, want, atol=1e-5), (got - want).abs().max()
    # the check can fail: without the pair terms' bias the answer moves
    with torch.no_grad():
        b = model.pair[2].bias.clone()
        model.pair[2].bias.zero_()
        moved = att(n, h, incidence, allowed, (pair_hidden, model.pair[2]))
        model.pair[2].bias.copy_(b)
    assert not torch.allclose(moved, want, atol=1e-3)


def test_inference_decode_equals_the_autograd_path():
    """Inference adds the priors and writes the central mode in place; training builds new tensors. Same
    numbers, and gradients still flow through the training path."""
    torch.manual_seed(4)
    cfg = HGTConfig(d_model=16, d_ffn=32, n_heads=2, n_layers=1, n_modes=4, d_head_hidden=16, central_mode=True,
                    decoder_basis=6, relative_attention=True)
    model = HGT(cfg).eval()
    s, k = 2, 4
    hist = torch.randn(s, k, 30, 2).cumsum(-2)
    valid = torch.ones(s, k, 30, dtype=torch.bool)
    mask = torch.tensor([[True, True, True, False], [True, True, False, False]])
    vel = torch.randn(s, k, 2) * 5
    plans = torch.randn(s, 3, 50, 2).cumsum(-2)
    plan_valid = torch.tensor([True, True])
    traj, logits, _ = model(hist, valid, mask, vel, plans, plan_valid)
    traj.sum().backward()
    assert model.heads.w1.grad is not None and model.heads.w1.grad.abs().sum() > 0
    with torch.inference_mode():
        fast, fast_logits, _ = model(hist, valid, mask, vel, plans, plan_valid)
    assert torch.allclose(fast, traj.detach(), atol=1e-5) and torch.allclose(fast_logits, logits.detach())
    w = F.softmax(fast_logits[..., 1:], -1)[..., None, None]
    assert torch.allclose(fast[..., 0, :, :], (w * fast[..., 1:, :, :]).sum(-3), atol=1e-4)  # the central mode
    with torch.inference_mode():  # no agent asked for: empty outputs, not an error
        enc = model.encode(hist, valid, mask, vel)
        none, none_logits = model.decode(enc, plans, plan_valid, torch.zeros(s, k, dtype=torch.bool))
    assert none.shape == (0, 3, 4, 50, 2) and none_logits.shape == (0, 3, 4)
