"""Gymnasium's step contract on real tasks; reward is the sum of the named terms, bit for bit."""
import numpy as np
import pytest

import skillbridge
from conftest import random_actions

TASKS = ["walker-forward", "walker-hurdle", "jaco-pick"]


def test_tasks_lists_both_robots():
    names = skillbridge.tasks()
    assert "walker-forward" in names and "jaco-pick" in names and "walker-hurdle" in names
    assert len(names) == len(set(names)) >= 15


@pytest.mark.parametrize("task", TASKS)
def test_spaces_match_spec(task):
    env = skillbridge.make(task)
    spec = env.spec
    assert spec.task == task and spec.id == f"skillbridge/{task}-v{spec.version}"
    assert env.observation_space.shape == (spec.obs_dim,)
    assert env.action_space.shape == (spec.act_dim,)
    assert env.observation_space.dtype == np.float64 and env.action_space.dtype == np.float64
    assert np.all(env.action_space.low < env.action_space.high)
    # the groups tile the flat observation in order
    end = 0
    for name, s in spec.groups.items():
        assert s.start == end and s.stop > s.start, name
        end = s.stop
    assert end == spec.obs_dim
    assert spec.reward_terms, "every task names its reward terms"


@pytest.mark.parametrize("task", TASKS)
def test_episode_contract_and_reward_is_sum_of_terms(task):
    env = skillbridge.make(task)
    obs, info = env.reset(seed=7)
    assert isinstance(info, dict) and info["episode_seed"] == 7
    assert obs.shape == env.observation_space.shape and obs.dtype == np.float64
    steps = 0
    for a in random_actions(env.action_space.low, env.action_space.high, 400, seed=1):
        obs, reward, terminated, truncated, info = env.step(a)
        steps += 1
        assert obs.shape == (env.spec.obs_dim,) and obs.dtype == np.float64
        assert np.all(np.isfinite(obs))
        assert type(reward) is float and type(terminated) is bool and type(truncated) is bool
        assert set(info) >= {"reward_terms", "success", "physics_diverged"}
        assert tuple(info["reward_terms"]) == env.spec.reward_terms
        total = 0.0
        for v in info["reward_terms"].values():
            total += v
        assert total == reward
        assert env.elapsed_steps == steps
        if terminated or truncated:
            break
    assert steps > 0
    split = env.spec.split(obs)
    assert np.array_equal(np.concatenate(list(split.values())), obs)


def test_step_after_episode_end_needs_reset():
    env = skillbridge.make("walker-forward")
    env.reset(seed=1)
    a = np.ones(env.spec.act_dim)
    for _ in range(env.spec.max_episode_steps):
        _, _, terminated, truncated, _ = env.step(a)
        if terminated or truncated:
            break
    assert terminated or truncated
    with pytest.raises(skillbridge.InputError, match="reset"):
        env.step(a)
    env.reset()
    env.step(a)


def test_complex_task_exposes_meta_policy():
    env = skillbridge.make("walker-hurdle")
    obs, _ = env.reset(seed=3)
    assert env.primitives and env.spec.complex
    p = env.next_primitive(obs, -1)
    assert 0 <= p < len(env.primitives)
    assert env.primitive_done(p, obs, True) in (True, False)
    fwd = skillbridge.make("walker-forward")
    fwd_obs, _ = fwd.reset(seed=3)
    with pytest.raises(skillbridge.InputError, match="is a primitive"):
        fwd.next_primitive(fwd_obs, -1)


def test_task_spec_without_physics_matches_env():
    s = skillbridge.task_spec("jaco-pick")
    e = skillbridge.make("jaco-pick").spec
    assert (s.obs_dim, s.act_dim, s.groups, s.max_episode_steps) == (
        e.obs_dim, e.act_dim, e.groups, e.max_episode_steps)


def test_dense_reward_changes_complex_task_terms():
    sparse = skillbridge.make("walker-hurdle", reward="sparse").spec.reward_terms
    dense = skillbridge.make("walker-hurdle", reward="dense").spec.reward_terms
    assert sparse != dense


def test_truncation_at_the_step_limit():
    env = skillbridge.make("walker-forward", config={"max_episode_steps": 5})
    assert env.spec.max_episode_steps == 5
    env.reset(seed=1)
    flags = [env.step(np.zeros(6))[2:4] for _ in range(5)]
    assert flags[:4] == [(False, False)] * 4 and flags[4] == (False, True)


def test_dict_observations_on_request():
    flat = skillbridge.make("jaco-pick")
    named = skillbridge.make("jaco-pick", dict_obs=True)
    obs, _ = flat.reset(seed=4)
    d, _ = named.reset(seed=4)
    assert list(d) == list(named.spec.groups)
    assert np.array_equal(np.concatenate(list(d.values())), obs)
    assert d in named.observation_space
    a = np.full(flat.spec.act_dim, 0.2)
    obs, reward, *_ = flat.step(a)
    d, reward_d, *_ = named.step(a)
    assert reward == reward_d
    for name, s in named.spec.groups.items():
        assert d[name].tobytes() == obs[s].tobytes()
