"""``peda.load_policy`` / ``peda.rollout`` (src/peda/policy_api.py): a trained policy in a
user's own code gives the return vectors the evaluation measures."""

from __future__ import annotations

import doctest

import numpy as np
import pytest

from tests.test_evaluate import _tiny_dataset

ENV = "MO-Swimmer-v2"


@pytest.fixture(scope="module")
def artifact(tmp_path_factory):
    """A BC(P) artifact trained 2 steps on a tiny Swimmer dataset, with its regressor."""
    from peda.datasets import load
    from peda.rtg import RTGRegressor
    from peda.training.seeds import train_seeds

    tmp = tmp_path_factory.mktemp("policy_api")
    h5 = tmp / f"{ENV}_4_expert_uniform.h5"
    _tiny_dataset(h5)
    ds = load(h5)
    reg = RTGRegressor.fit(ds.preferences, ds.returns, env_id=ENV)
    (out,) = train_seeds("bc_p", ds, reg, [0], str(tmp / "m" / "seed{seed}"),
                         overrides=["steps=2"], device="cpu", threads=1, progress=False)
    return tmp, out


def test_the_docstring_example_runs(artifact, monkeypatch):
    import peda.policy_api

    tmp, out = artifact
    text = peda.policy_api.__doc__
    where = "results/models/bc_p/MO-Swimmer-v2_200_expert_uniform/seed0"
    assert where in text
    test = doctest.DocTestParser().get_doctest(text.replace(where, str(out)), {},
                                               "peda.policy_api", None, 0)
    assert len(test.examples) == 4
    runner = doctest.DocTestRunner()
    runner.run(test)
    assert runner.summarize(verbose=False).failed == 0


def test_rollout_gives_the_evaluations_returns(artifact):
    """The returns of the lattice points as ``peda evaluate`` measures them (targets from the
    policy's regressor, the same reset seeds), one call per preference."""
    import peda
    from peda import results
    from peda.evaluate import evaluate_seeds

    tmp, out = artifact
    (written,) = evaluate_seeds([out], [tmp / "eval" / "seed0.json"], divisions=2, episodes=2,
                                seed=3, progress=False)
    _, arrays = results.load_result(written)
    policy = peda.load_policy(out)
    assert policy.env_id == ENV and policy.path == out
    # all preferences at once (the evaluation's batch: the same bytes), from the path
    together = peda.rollout(str(out), arrays["prefs"], episodes=2, seed=3)
    np.testing.assert_array_equal(together, arrays["returns"])
    # one preference at a time: a smaller batch, so float32 rounding in the network differs
    # in the last bits, and 500 steps of contact dynamics carry it into the returns
    for p, pref in enumerate(arrays["prefs"]):
        got = peda.rollout(policy, pref, episodes=2, seed=3)
        assert got.shape == (2, 2)
        np.testing.assert_allclose(got, arrays["returns"][p], rtol=1e-2)
    # another seed, other episodes
    assert not np.array_equal(peda.rollout(policy, arrays["prefs"][1], 2, seed=4),
                              arrays["returns"][1])


def test_explicit_targets_are_what_the_policy_is_conditioned_on(artifact):
    import peda

    _, out = artifact
    policy = peda.load_policy(out)
    pref = [0.5, 0.5]
    default = policy.rtg.predict(np.array([pref]))[0]
    np.testing.assert_array_equal(peda.rollout(policy, pref, targets=default),
                                  peda.rollout(policy, pref))


@pytest.mark.parametrize("kwargs, message", [
    ({"preference": [1.0, 0.0, 0.0]}, "preference must have 2 weights"),
    ({"preference": [0.7, 0.7]}, "preference weights must be non-negative and sum to 1"),
    ({"preference": [1.0, 0.0], "episodes": 0}, "episodes must be a positive integer, got 0"),
    ({"preference": [1.0, 0.0], "env_id": "MO-Hopper-v2"},
     "the policy was trained on MO-Swimmer-v2, not on the requested MO-Hopper-v2"),
])
def test_bad_input_is_a_one_line_error(artifact, kwargs, message):
    import peda

    _, out = artifact
    with pytest.raises(ValueError) as e:
        peda.rollout(peda.load_policy(out), **kwargs)
    assert message in str(e.value) and "\n" not in str(e.value)


def test_load_policy_of_a_non_artifact_is_a_one_line_error(tmp_path):
    import peda

    (tmp_path / "policy.json").write_text('{"format": "other"}')
    with pytest.raises(ValueError, match="not a peda policy artifact"):
        peda.load_policy(tmp_path)
