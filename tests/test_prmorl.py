"""PRMORL (src/peda/methods/prmorl.py; docs/methods.md "PRMORL"): the regularised actor
loss and one full update on hand-set networks, the behaviour-preference filtering, the
deployment-time weight adaptation, training and the artifact, config errors."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
import torch

from peda.methods import get_method, load_policy
from peda.methods import prmorl as P
# The synthetic dataset and its regressor are tests/test_methods.py's fixtures.
from tests.test_methods import _log, _train, ds, rtg  # noqa: F401

torch.set_num_threads(1)


def _learner(ds, method="prmorl", **overrides):
    from peda.methods.data import Normaliser, TrainData, env_action_bounds

    low, high = env_action_bounds(ds.env_id)
    cfg = get_method(method).make_config(overrides)
    return P.PRMORLLearner(cfg, TrainData(ds, Normaliser.from_dataset(ds, low, high)), "cpu")


# --- the update ------------------------------------------------------------------------
def test_actor_loss_is_the_beta_weighted_td3bc_loss_hand_computed():
    q = torch.tensor([[1.0, 2.0], [3.0, 0.0]], requires_grad=True)
    w = torch.tensor([[0.5, 0.5], [1.0, 0.0]])
    beta = torch.tensor([[0.2], [0.5]])
    pi = torch.tensor([[0.1, 0.2], [0.0, 0.0]])
    a = torch.tensor([[0.0, 0.0], [0.5, -0.5]])
    loss = P.actor_loss(q, w, beta, pi, a, bc_weight=2.0)
    # w.Q = (1.5, 3), mean |w.Q| = 2.25; mean_j (pi - a)^2 = (0.025, 0.25)
    row1 = 0.8 * (-1.5 / 2.25) + 0.2 * 2.0 * 0.025
    row2 = 0.5 * (-3.0 / 2.25) + 0.5 * 2.0 * 0.25
    assert loss.item() == pytest.approx((row1 + row2) / 2, abs=1e-6)
    loss.backward()
    # The normaliser 1/mean|w.Q| is a constant: d loss / d Q[0, 0] = -(1 - 0.2) * 0.5 / 2.25 / 2
    assert q.grad[0, 0].item() == pytest.approx(-0.8 * 0.5 / 2.25 / 2, abs=1e-6)
    assert q.grad[1, 1].item() == pytest.approx(0.0, abs=1e-9)


def _set_constant(net, out_bias):
    """Every weight and hidden bias zero, the output layer's bias ``out_bias``: the net
    outputs ``out_bias`` (through the tanh, for the actor) whatever its input."""
    with torch.no_grad():
        for p in net.parameters():
            p.zero_()
        net.body[-2 if isinstance(net.body[-1], torch.nn.Tanh) else -1].bias.copy_(
            torch.tensor(out_bias))


def test_one_update_on_hand_set_networks(ds):
    lr = _learner(ds, grad_clip="0", tau="0.5", gamma="0.9")
    n = lr.nets
    _set_constant(n["q1"], [0.0, 0.0])
    _set_constant(n["q2"], [0.0, 0.0])
    _set_constant(n["q1_t"], [1.0, 2.0])
    _set_constant(n["q2_t"], [2.0, 0.0])
    _set_constant(n["actor"], [0.0] * ds.act_dim)
    _set_constant(n["actor_t"], [0.0] * ds.act_dim)
    b = lr.sample(torch.Generator().manual_seed(3))
    # The target takes, per sample, the target critic with the smaller w . Q.
    smaller_first = (b["w"] * torch.tensor([1.0, 2.0])).sum(-1) <= (b["w"] * torch.tensor([2.0, 0.0])).sum(-1)
    q_next = torch.where(smaller_first[:, None], torch.tensor([1.0, 2.0]), torch.tensor([2.0, 0.0]))
    y = b["r"] + 0.9 * (1 - b["done"])[:, None] * q_next
    want_critic = 2 * (y ** 2).mean()
    # The actor sees Q1 after the critic step; its loss is the formula at pi = tanh(0) = 0.
    out = lr.update(b)
    assert out["loss"].item() == pytest.approx(want_critic.item(), rel=1e-5)
    q1_after = n["q1"].body[-1].bias.detach().clone()
    want_actor = P.actor_loss(q1_after.expand(len(b["w"]), 2), b["w"], b["beta"],
                              torch.zeros_like(b["a"]), b["a"], lr.cfg.bc_weight)
    assert out["actor_loss"].item() == pytest.approx(want_actor.item(), rel=1e-4)
    # Polyak with tau = 0.5: the target bias moved half-way to the critic's new bias.
    np.testing.assert_allclose(n["q1_t"].body[-1].bias.detach().numpy(),
                               0.5 * np.array([1.0, 2.0]) + 0.5 * q1_after.numpy(), rtol=1e-6)
    # The critic step moved Q1 towards the targets (mean y > 0 in both objectives).
    assert (q1_after > 0).all()


def test_actor_steps_every_policy_freq_critic_steps(ds):
    lr = _learner(ds, policy_freq="3")
    gen = torch.Generator().manual_seed(0)
    before = [p.detach().clone() for p in lr.nets["actor"].parameters()]
    changed = []
    for _ in range(4):
        lr.update(lr.sample(gen))
        now = [p.detach().clone() for p in lr.nets["actor"].parameters()]
        changed.append(any(not torch.equal(x, y) for x, y in zip(before, now)))
        before = now
    assert changed == [True, False, False, True]


# --- filtering ---------------------------------------------------------------------------
def test_behaviour_preference_is_the_l1_normalised_return():
    got = P.behaviour_preferences(torch.tensor([[3.0, 1.0], [0.0, 0.0], [0.0, 2.0]]))
    np.testing.assert_allclose(got.numpy(), [[0.75, 0.25], [0.5, 0.5], [0.0, 1.0]])


def _angle(u, v):
    u, v = u / u.norm(dim=-1, keepdim=True), v / v.norm(dim=-1, keepdim=True)
    return torch.arccos((u * v).sum(-1).clamp(-1, 1))


def test_rotation_turns_the_given_fraction_of_the_angle_on_the_great_circle():
    u = torch.tensor([[0.75, 0.25, 0.0], [0.2, 0.3, 0.5]])
    v = torch.tensor([[0.0, 0.0, 1.0], [0.6, 0.3, 0.1]])
    r = P.rotate_towards(u, v, 0.25)
    np.testing.assert_allclose(r.sum(-1).numpy(), 1.0, rtol=1e-6)
    np.testing.assert_allclose(_angle(u, r).numpy(), 0.25 * _angle(u, v).numpy(), rtol=1e-4)
    np.testing.assert_allclose((_angle(u, r) + _angle(r, v)).numpy(), _angle(u, v).numpy(),
                               rtol=1e-4)
    np.testing.assert_allclose(P.rotate_towards(u, v, 0.0).numpy(), u.numpy(), rtol=1e-6)
    np.testing.assert_allclose(P.rotate_towards(u, v, 1.0).numpy(),
                               (v / v.sum(-1, keepdim=True)).numpy(), rtol=1e-6)


def test_a_mislabelled_trajectory_is_trained_with_its_behaviour_preference_only(ds):
    # Trajectory 0's label is flipped (0.9, 0.1) <-> its behaviour: it is a preference-
    # inconsistent demonstration. Filtering pairs its steps with the preference its return
    # shows, never with the label; without filtering any preference goes.
    prefs = ds.preferences.copy()
    prefs[0] = prefs[0][::-1]
    bad = dataclasses.replace(ds, preferences=prefs)
    filt = _learner(bad)
    d = filt.data
    traj0 = (d.start == 0)
    ret0 = d.rtg[0]
    np.testing.assert_allclose(filt.behaviour[traj0][0].numpy(), (ret0 / ret0.sum()).numpy(),
                               rtol=1e-5)
    assert not torch.allclose(filt.behaviour[traj0][0], d.pref[0].float(), atol=0.05)
    gen = torch.Generator().manual_seed(1)
    for _ in range(5):
        i = d.random_steps(64, gen)
        w = P.training_preferences(filt.behaviour[i], filt.cfg, gen)
        np.testing.assert_allclose(w.numpy(), filt.behaviour[i].numpy(), atol=1e-6)
    # pref_rotation 0.25: never more than a quarter of the widest angle (90 deg) away
    part = _learner(bad, pref_rotation="0.25")
    i = d.random_steps(2000, gen)
    w = P.training_preferences(part.behaviour[i], part.cfg, gen)
    assert _angle(w, part.behaviour[i]).max().item() <= 0.25 * math.pi / 2 + 1e-4
    assert _angle(w, part.behaviour[i]).max().item() > 0.1
    nofilter = _learner(bad, method="prmorl_nofilter")
    w = P.training_preferences(nofilter.behaviour[i], nofilter.cfg, gen)
    assert _angle(w, nofilter.behaviour[i]).max().item() > 0.6 * math.pi / 2


# --- deployment-time adaptation ----------------------------------------------------------
@pytest.mark.parametrize("scores, want", [([0.0, 1.0], (0.01, 0.0)),   # log-std clipped at 0
                                          ([1.0, 0.0], (-0.01, -0.01))])
def test_adaptation_step_hand_computed(scores, want):
    # Adam's first step moves each parameter by lr against the sign of its gradient. At
    # N(0, 1) with x = (0, 2): d/d mean sum ratio*adv = sum adv x = 2 adv_2, and
    # d/d log_std = sum adv (x^2 - 1) = -adv_1 + 3 adv_2.
    mean, log_std = P.adapt_step(0.0, 0.0, np.array([0.0, 2.0]), np.array(scores), 1, 0.01)
    assert (mean, log_std) == pytest.approx(want, abs=1e-6)


def test_adaptation_moves_towards_the_better_weight_and_then_acts_with_the_mean(ds, rtg,
                                                                                tmp_path):
    _train("prmorl", ds, rtg, tmp_path / "m", steps=5, adapt_rounds=1)
    pol = load_policy(tmp_path / "m")
    assert pol.adaptation_rounds == 1 and not pol.conditions_on_return
    w = np.repeat([[0.2, 0.8], [0.7, 0.3]], 6, axis=0)
    pol.reset(w, rtg.predict(w))
    x = pol._x_now.copy()
    assert len(set(np.round(x[:6], 6))) == 6          # one draw per episode while searching
    # returns that grow with x for the first point and shrink for the second
    G = np.where(np.arange(12)[:, None] < 6, 1.0, -1.0) * x[:, None] * 100.0 + np.full((12, 2), 500.0)
    pol.observe_returns(G)
    (m1, _), (m2, _) = pol.weight_search[(0.2, 0.8)], pol.weight_search[(0.7, 0.3)]
    assert m1 > 0 > m2
    pol.reset(w, rtg.predict(w))
    beta = pol.beta.squeeze(-1).numpy()
    cfg = pol.cfg
    np.testing.assert_allclose(beta[:6], P.squash_weight(torch.tensor(m1), cfg.reg_weight_min).item(),
                               rtol=1e-5)
    np.testing.assert_allclose(beta[6:], P.squash_weight(torch.tensor(m2), cfg.reg_weight_min).item(),
                               rtol=1e-5)
    with pytest.raises(ValueError, match="returns must have shape"):
        pol.observe_returns(G[:3])


def test_without_adaptation_the_weight_is_the_centre_and_no_rounds_are_asked(ds, rtg, tmp_path):
    _train("prmorl_noadapt", ds, rtg, tmp_path / "m", steps=5)
    pol = load_policy(tmp_path / "m")
    assert pol.adaptation_rounds == 0
    w = ds.preferences[:4]
    pol.reset(w, rtg.predict(w))
    np.testing.assert_allclose(pol.beta.numpy(), (1 + pol.cfg.reg_weight_min) / 2, rtol=1e-6)


def test_evaluation_adapts_before_it_measures(ds, rtg, tmp_path):
    from peda.evaluate import evaluate_policy

    _train("prmorl", ds, rtg, tmp_path / "m", steps=5, adapt_rounds=2)
    pol = load_policy(tmp_path / "m")
    seen = []
    observe = pol.observe_returns
    pol.observe_returns = lambda G: (seen.append(np.asarray(G).copy()), observe(G))
    res = evaluate_policy(pol, ds.env_id, np.array([[0.3, 0.7], [0.8, 0.2]]), episodes=2,
                          progress=False, max_episode_steps=5)
    assert len(seen) == 2 and seen[0].shape == (4, 2)
    assert pol.rounds_seen == 2 and res.returns.shape == (2, 2, 2)
    # measured with the searched means: one weight per point
    beta = pol.beta.squeeze(-1).numpy()
    assert beta[0] == beta[1] and beta[2] == beta[3]


# --- training, artifact, config ---------------------------------------------------------
def test_training_reduces_the_critic_loss_and_the_artifact_keeps_the_config(ds, rtg, tmp_path):
    _train("prmorl_nofilter", ds, rtg, tmp_path / "m", steps=120, bc_weight=7.5)
    log = _log(tmp_path / "m")
    assert float(log[-1]["loss"]) < 0.5 * float(log[0]["loss"])
    assert float(log[-1]["actor_loss"]) < float(log[0]["actor_loss"])
    pol = load_policy(tmp_path / "m")
    assert (pol.cfg.bc_weight, pol.cfg.filter_prefs, pol.cfg.adapt_weight) == (7.5, False, True)
    assert get_method("prmorl").display == "PRMORL"


@pytest.mark.parametrize("key, value, message", [
    ("pref_rotation", "1.5", "config pref_rotation must be in [0, 1], got 1.5"),
    ("reg_weight_min", "1", "config reg_weight_min must be in [0, 1), got 1.0"),
    ("adapt_rounds", "-1", "config adapt_rounds must be >= 0, got -1"),
    ("policy_freq", "0", "config policy_freq must be >= 1, got 0"),
    ("bc_weight", "0", "config bc_weight must be > 0, got 0.0"),
    ("gamma", "1", "config gamma must be in [0, 1), got 1.0"),
    ("adapt_weight", "false", "config key 'adapt_weight' is fixed to True by method 'prmorl'"),
    ("filter_prefs", "maybe", "config key 'filter_prefs': cannot read 'maybe' as bool"),
])
def test_bad_config_values_are_one_line_errors_naming_the_key(key, value, message):
    with pytest.raises(ValueError) as e:
        get_method("prmorl").make_config({key: value})
    assert str(e.value) == message


def test_config_dataclass_defaults_are_the_authors_td3bc_setting():
    c = get_method("prmorl").make_config()
    assert (c.steps, c.batch_size, c.hidden, c.lr, c.critic_lr, c.gamma, c.tau) == \
        (1_000_000, 256, 400, 3e-4, 3e-4, 0.995, 0.005)
    assert (c.policy_noise, c.noise_clip, c.policy_freq, c.bc_weight, c.reg_weight_min) == \
        (0.2, 0.5, 2, 50.0, 0.2)
    assert (c.adapt_rounds, c.adapt_updates, c.adapt_lr, c.grad_clip) == (3, 20, 0.01, 100.0)
    assert get_method("prmorl_nofilter").fixed == {"use_pref": True, "filter_prefs": False,
                                                   "adapt_weight": True}
    assert get_method("prmorl_noadapt").fixed == {"use_pref": True, "filter_prefs": True,
                                                  "adapt_weight": False}


def test_seeds_evaluated_together_adapt_as_each_alone(ds, rtg, tmp_path):
    from peda.evaluate import StackedPolicies, evaluate_policy

    for s in (0, 1):
        _train("prmorl", ds, rtg, tmp_path / f"s{s}", steps=5, seed=s, adapt_rounds=1)
    prefs, E, kw = np.array([[0.3, 0.7], [0.9, 0.1]]), 2, dict(progress=False, max_episode_steps=4)
    alone = [evaluate_policy(load_policy(tmp_path / f"s{s}"), ds.env_id, prefs, episodes=E, **kw)
             for s in (0, 1)]
    pols = [load_policy(tmp_path / f"s{s}") for s in (0, 1)]
    stacked = StackedPolicies(pols, len(prefs) * E)
    assert stacked.adaptation_rounds == 1
    both = evaluate_policy(stacked, ds.env_id, np.tile(prefs, (2, 1)), episodes=E, **kw)
    np.testing.assert_allclose(both.returns[:2], alone[0].returns, rtol=1e-6)
    np.testing.assert_allclose(both.returns[2:], alone[1].returns, rtol=1e-6)
    assert all(p.rounds_seen == 1 for p in pols)
