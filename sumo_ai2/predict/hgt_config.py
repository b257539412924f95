"""Hyper-parameters of the HGT predictor (:class:`HGTConfig`) and the interaction kinds of its ablations."""

from __future__ import annotations

import enum
from dataclasses import dataclass


class Interaction(str, enum.Enum):
    """How agents exchange information."""

    HYPERGRAPH = "hypergraph"  # the paper's hypergraph transformer
    GRAPH = "graph"  # HGT-GNN ablation: attention along pairwise edges only


@dataclass(frozen=True)
class HGTConfig:
    """Hyper-parameters of :class:`HGT`.

    Attributes:
        hist_steps: T_h, history frames (10 Hz).
        fut_steps: T_p, predicted frames (10 Hz).
        dt_s: frame period [s].
        d_model: node and hyperedge feature size (d_n = d_e).
        d_ffn: hidden size of the feed-forward blocks.
        n_heads: attention heads.
        n_layers: L, hypergraph-transformer layers.
        n_modes: M, decoder heads (1 = HGT-Deterministic).
        d_head_hidden: hidden size of each decoder head.
        tau: cosine-similarity threshold of the topology inference.
        interaction: hypergraph (HGT) or pairwise graph (HGT-GNN).
        anchor_accel_mps2: A [m/s^2]; mode m starts from a constant-acceleration prior with acceleration
            linspace(-A, A, M)[m] along the agent's current heading (stopping, not reversing); M = 1 gives the
            constant-velocity prior.
        dropout: dropout probability on the node features entering the decoder and on its hidden units.
        relative_attention: add a projection of each agent pair's relative position and velocity at t0 to
            the keys and values (an extension of the paper's attention; False gives the paper's equations).
        attention_scope: whom a node attends to in the hypergraph layers: ``"scene"`` (every real agent, the
            paper's softmax over j = 1..N) or ``"hyperedges"`` (only agents sharing a hyperedge with it, i.e. its
            neighbours of neighbours in the similarity graph; an experiment, see the README).
        leader_features: add an embedding of each agent's leader-chain features to n^(0) (step 7 of the module
            docstring). False by default so that checkpoints saved before it existed load unchanged; the
            shipped training configs set it.
        agent_frame: the history encoder sees each agent's history in its own frame (heading at t0 = +x,
            ``encoders.agent_frame_features``) and where the agent stands in the scene enters as pose features
            added to n^(0) (``encoders.pose_features``). The history embedding then does not depend on the
            scene, so inference embeds each vehicle once per step however many scenes it is in (the scene
            frame's features made that 8x the work on the default scenario). False (the encoder of the first
            checkpoints) keeps older checkpoints loading unchanged.
        pose_history: with ``agent_frame``, the pose features also hold the agent's displacement over the last
            1 s and 2 s in the scene frame (how it has been moving relative to the host's axis).
    """

    hist_steps: int = 30  # T_h, history frames
    fut_steps: int = 50  # T_p, predicted frames
    dt_s: float = 0.1  # frame period [s]
    d_model: int = 64  # node / hyperedge feature size
    d_ffn: int = 128  # feed-forward hidden size
    n_heads: int = 4  # attention heads
    n_layers: int = 2  # hypergraph-transformer layers L
    n_modes: int = 6  # decoder heads M
    d_head_hidden: int = 128  # hidden size of each decoder head
    tau: float = 0.5  # topology threshold on cosine similarity
    interaction: Interaction = Interaction.HYPERGRAPH  # HGT or HGT-GNN
    anchor_accel_mps2: float = 1.5  # mode m's prior accelerates at linspace(-A, A, M)[m] along the heading
    dropout: float = 0.0  # dropout on node features and decoder hidden units (training only)
    relative_attention: bool = True  # add pair (relative position / velocity) terms to keys and values
    encoder: str = "gru"  # history encoder: "gru" or "mlp" (the flattened steps of MART)
    pair_history: bool = True  # pair terms also see the relative displacement over the last 1 s and 2 s
    decoder_basis: int = 6  # K smooth basis functions per axis for the residuals; 0: free (T_p, 2) residuals
    central_mode: bool = True  # mode 0 is the probability-weighted mean of modes 1..M-1
    leader_features: bool = False  # add an embedding of each agent's leader chain to n^(0)
    attention_scope: str = "scene"  # hypergraph layers attend over the whole scene or within hyperedges
    agent_frame: bool = False  # histories encoded in each agent's own frame, once per vehicle; scene pose added
    pose_history: bool = False  # with agent_frame: the pose also has the scene-frame displacement over 1 s and 2 s

    def __post_init__(self):
        for name in ("hist_steps", "fut_steps", "d_model", "d_ffn", "n_heads", "n_layers", "n_modes",
                     "d_head_hidden"):
            if getattr(self, name) < 1:
                raise ValueError(f"{name} must be >= 1, got {getattr(self, name)}")
        if self.d_model % self.n_heads:
            raise ValueError(f"d_model ({self.d_model}) must be a multiple of n_heads ({self.n_heads})")
        if self.encoder not in ("mlp", "gru"):
            raise ValueError(f"encoder must be 'mlp' or 'gru', got {self.encoder!r}")
        if self.attention_scope not in ("scene", "hyperedges"):
            raise ValueError(f"attention_scope must be 'scene' or 'hyperedges', got {self.attention_scope!r}")
        if not 0 <= self.decoder_basis <= self.fut_steps:
            raise ValueError(f"decoder_basis must be in [0, fut_steps], got {self.decoder_basis}")
        if not 0.0 <= self.dropout < 1.0:
            raise ValueError(f"dropout must be in [0, 1), got {self.dropout}")
