"""The 1-dim RTG ablation (paper appendix "Training with 1-dim RTG"): MODT and MORvS fed the
preference-weighted sum ``w . g`` instead of the vector ``w * g`` (docs/methods.md)."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from peda.methods import get_method, load_policy
from peda.methods.data import weighted_rtg
from tests.test_methods import _train, synthetic_dataset

torch.set_num_threads(1)

#: The 1-dim twin of each return-conditioned method.
TWINS = {"modt_p": "modt_p_1d", "modt": "modt_1d", "morvs_p": "morvs_p_1d", "morvs": "morvs_1d"}


@pytest.fixture(scope="module")
def ds():
    return synthetic_dataset(n_traj=8, T=20)


@pytest.fixture(scope="module")
def rtg(ds):
    from peda.rtg import RTGRegressor

    return RTGRegressor.fit(ds.preferences, ds.returns, env_id=ds.env_id)


def test_twins_differ_from_their_base_only_in_scalar_rtg():
    for base, twin in TWINS.items():
        b, t = get_method(base), get_method(twin)
        assert (t.config_cls, t.learner_cls, t.policy_cls) == (b.config_cls, b.learner_cls,
                                                               b.policy_cls)
        assert t.fixed == {**b.fixed, "scalar_rtg": True}
        assert t.display == f"{b.display} 1-dim"
        assert t.make_config().scalar_rtg is True
        assert b.make_config().scalar_rtg is False
    with pytest.raises(ValueError, match="scalar_rtg"):
        get_method("morvs_1d").make_config(["scalar_rtg=false"])


def test_scalar_rtg_is_the_weighted_sum():
    g = torch.tensor([[2.0, 3.0], [1.0, -4.0]])
    w = torch.tensor([[0.25, 0.75], [0.5, 0.5]])
    np.testing.assert_allclose(weighted_rtg(g, w, True).numpy(), [[2.75], [-1.5]])
    np.testing.assert_allclose(weighted_rtg(g, w, False).numpy(), [[0.5, 2.25], [0.5, -2.0]])


def test_rvs_input_carries_the_average_weighted_sum():
    from peda.methods.rvs import rvs_input

    s, w = torch.zeros(2, 3), torch.tensor([[0.25, 0.75], [0.5, 0.5]])
    g, t = torch.tensor([[20.0, 30.0], [10.0, -40.0]]), torch.tensor([0, 490])
    x = rvs_input(s, w, g, t, use_pref=True, horizon=500, scalar_rtg=True)
    assert x.shape == (2, 3 + 2 + 1)
    np.testing.assert_allclose(x[:, -1].numpy(), [27.5 / 500, -15.0 / 10], rtol=1e-6)


#: Input width of the network part that reads the RTG, Hopper shapes (11 obs, 3 act, 2 obj):
#: MODT's RTG-token embedding (g (+ w)); MORvS's first layer (s (+ w) + g).
INPUT_WIDTH = {"modt_p": 4, "modt_p_1d": 3, "modt": 2, "modt_1d": 1,
               "morvs_p": 15, "morvs_p_1d": 14, "morvs": 13, "morvs_1d": 12}


@pytest.mark.parametrize("name", list(INPUT_WIDTH))
def test_network_input_width(name):
    from peda.methods.dt import DecisionTransformer
    from peda.methods.rvs import rvs_net

    cfg = get_method(name).make_config()
    if name.startswith("modt"):
        width = DecisionTransformer(cfg, 11, 3, 2).embed_g.in_features
    else:
        width = next(m for m in rvs_net(cfg, 11, 3, 2).modules()
                     if isinstance(m, torch.nn.Linear)).in_features
    assert width == INPUT_WIDTH[name]


def _same_weighted_sum(pol, w, G):
    """Raw targets, different from ``G`` in every objective, whose normalised ``w . g``
    equals that of ``G``: a 1-dim policy cannot tell them apart, a vector one can."""
    n = pol.norm
    g = n.target(torch.as_tensor(G, dtype=torch.float32)).numpy()
    shift = np.stack([w[:, 1], -w[:, 0]], axis=1) * 50.0  # orthogonal to w: same w . g
    g2 = g + shift
    return g2 * n.reward_range.numpy() + n.horizon * n.reward_min.numpy()


@pytest.mark.parametrize("base", ["modt_p", "morvs"])
def test_trained_1dim_policy_sees_the_target_only_through_w_dot_g(base, ds, rtg, tmp_path):
    """Train both variants for a few steps; act for two steps (the second after a reward,
    so the condition is the target decreased by the weighted reward) from two targets with
    the same ``w . g``: the 1-dim policy acts the same, the vector policy does not."""
    B = 4
    w = np.tile([[0.3, 0.7]], (B, 1))
    obs = ds.observations[:2 * B]
    r = ds.raw_rewards[:B]
    diffs = {}
    for name in (base, TWINS[base]):
        out = tmp_path / name
        _train(name, ds, rtg, out, steps=20)
        pol = load_policy(out)
        G1 = rtg.predict(w)
        G2 = _same_weighted_sum(pol, w, G1)
        runs = []
        for G in (G1, G2):
            pol.reset(w, G)
            a0 = pol.act(obs[:B], np.zeros((B, 2)))
            a1 = pol.act(obs[B:], r)
            assert a1.shape == (B, ds.act_dim) and np.isfinite(a1).all()
            runs.append(np.stack([a0, a1]))
        diffs[name] = np.abs(runs[0] - runs[1]).max()
    assert diffs[TWINS[base]] < 1e-5, diffs
    assert diffs[base] > 1e-4, diffs
