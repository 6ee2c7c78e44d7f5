"""Same seed, same numbers, bit for bit: single env, against the C++ `replay`, and the
vectorised env whatever its thread count."""
import csv

import numpy as np
import pytest

import skillbridge
from conftest import random_actions


def rollout(env, seed, actions):
    obs, _ = env.reset(seed=seed)
    out = [obs]
    for a in actions:
        obs, reward, terminated, truncated, info = env.step(a)
        out.append(np.concatenate([obs, [reward, terminated, truncated]]))
        if terminated or truncated:
            break
    return np.concatenate(out)


@pytest.mark.parametrize("task", ["walker-forward", "jaco-pick"])
def test_same_seed_same_bits(task):
    env = skillbridge.make(task)
    acts = random_actions(env.action_space.low, env.action_space.high, 200, seed=5)
    a, b = rollout(env, 11, acts), rollout(skillbridge.make(task), 11, acts)
    assert a.tobytes() == b.tobytes()
    c = rollout(env, 12, acts)
    assert a.tobytes() != c.tobytes()


def test_unseeded_resets_follow_the_seed_stream():
    env = skillbridge.make("walker-forward")
    env.reset(seed=5)
    first, info1 = env.reset()
    second, _ = env.reset()
    env.reset(seed=5)
    again, info2 = env.reset()
    assert first.tobytes() == again.tobytes() and info1 == info2
    assert first.tobytes() != second.tobytes()


def test_python_episode_equals_cpp_replay(cli, tmp_path):
    env = skillbridge.make("walker-forward")
    acts = random_actions(env.action_space.low, env.action_space.high, 60, seed=9)
    path = tmp_path / "a.csv"
    path.write_text("".join(",".join(repr(float(x)) for x in a) + "\n" for a in acts))
    cli("replay", "--task", "walker-forward", "--seed", 3, "--actions", path, "--out",
        tmp_path / "traj.csv")
    with open(tmp_path / "traj.csv") as f:
        rows = list(csv.DictReader(f))
    env.reset(seed=3)
    nq = len(env.physics.qpos)
    assert len(rows) > 0
    for a, row in zip(acts, rows):
        _, reward, terminated, truncated, info = env.step(a)
        assert float(row["reward"]) == reward
        assert [float(row[f"qpos{i}"]) for i in range(nq)] == list(env.physics.qpos)
        assert [float(row[f"qvel{i}"]) for i in range(nq)] == list(env.physics.qvel)
        for name, value in info["reward_terms"].items():
            assert float(row[name]) == value
        assert (int(row["terminated"]), int(row["truncated"])) == (terminated, truncated)


def vec_rollout(num_threads, steps=250, num_envs=5, task="walker-forward"):
    vec = skillbridge.make_vec(task, num_envs=num_envs, num_threads=num_threads)
    rng = np.random.default_rng(3)
    obs, _ = vec.reset(seed=100)
    out = [obs.tobytes()]
    for _ in range(steps):
        acts = rng.uniform(-1, 1, size=(num_envs, vec.spec.act_dim))
        obs, rew, term, trunc, info = vec.step(acts)
        out += [obs.tobytes(), rew.tobytes(), term.tobytes(), trunc.tobytes(),
                info["success"].tobytes()]
    return b"".join(out)


def test_vector_batches_identical_for_any_thread_count():
    one = vec_rollout(1)
    assert vec_rollout(2) == one
    assert vec_rollout(3) == one


def test_vector_sub_env_equals_single_env_and_autoresets_next_step():
    n = 3
    vec = skillbridge.make_vec("walker-forward", num_envs=n, num_threads=2)
    single = [skillbridge.make("walker-forward") for _ in range(n)]
    obs, _ = vec.reset(seed=40)
    for i, env in enumerate(single):
        o, _ = env.reset(seed=40 + i)
        assert o.tobytes() == obs[i].tobytes()
    ended = np.zeros(n, dtype=bool)
    autoresets = 0
    rng = np.random.default_rng(0)
    for _ in range(300):
        acts = rng.uniform(-1, 1, size=(n, vec.spec.act_dim))
        obs, rew, term, trunc, info = vec.step(acts)
        for i, env in enumerate(single):
            if ended[i]:  # Gymnasium's next-step autoreset: the action is ignored
                o, _ = env.reset()
                assert o.tobytes() == obs[i].tobytes()
                assert rew[i] == 0.0 and not term[i] and not trunc[i]
                assert not info["_success"][i] and not info["reward_terms"]["_" + env.spec.reward_terms[0]][i]
                autoresets += 1
            else:
                o, r, te, tr, inf = env.step(acts[i])
                assert o.tobytes() == obs[i].tobytes() and r == rew[i]
                assert (te, tr) == (term[i], trunc[i]) and inf["success"] == info["success"][i]
                assert info["_success"][i]
                for name, v in inf["reward_terms"].items():
                    assert info["reward_terms"][name][i] == v
        ended = term | trunc
    assert autoresets > 0, "random actions should end some walker episodes in 300 steps"


def test_vector_same_step_autoreset():
    n = 3
    vec = skillbridge.make_vec("walker-forward", num_envs=n, num_threads=2,
                               autoreset_mode="same_step")
    assert vec.metadata["autoreset_mode"] in ("SameStep", getattr(
        vec.metadata["autoreset_mode"], "value", None) and vec.metadata["autoreset_mode"])
    single = [skillbridge.make("walker-forward") for _ in range(n)]
    obs, _ = vec.reset(seed=40)
    for i, env in enumerate(single):
        env.reset(seed=40 + i)
    rng = np.random.default_rng(0)
    ends = 0
    for _ in range(300):
        acts = rng.uniform(-1, 1, size=(n, vec.spec.act_dim))
        obs, rew, term, trunc, info = vec.step(acts)
        for i, env in enumerate(single):
            o, r, te, tr, inf = env.step(acts[i])
            assert r == rew[i] and (te, tr) == (term[i], trunc[i])
            if te or tr:
                ends += 1
                assert info["_final_obs"][i] and info["final_obs"][i].tobytes() == o.tobytes()
                assert info["final_info"]["success"][i] == inf["success"]
                assert not info["_success"][i]
                o, _ = env.reset()
                assert info["episode_seed"][i] == env._core.episode_seed
            else:
                assert info["_success"][i] and info["success"][i] == inf["success"]
            assert obs[i].tobytes() == o.tobytes()
    assert ends > 0
    with pytest.raises(skillbridge.InputError, match="autoreset_mode"):
        skillbridge.make_vec("walker-forward", num_envs=2, autoreset_mode="later")


def test_vector_same_step_identical_for_any_thread_count():
    def run(threads):
        vec = skillbridge.make_vec("walker-forward", num_envs=4, num_threads=threads,
                                   autoreset_mode="same_step")
        rng = np.random.default_rng(1)
        obs, _ = vec.reset(seed=9)
        out = [obs.tobytes()]
        for _ in range(200):
            obs, rew, term, trunc, info = vec.step(rng.uniform(-1, 1, size=(4, 6)))
            out += [obs.tobytes(), rew.tobytes(), term.tobytes()]
            out += [f.tobytes() for f in info.get("final_obs", []) if f is not None]
        return b"".join(out)

    assert run(1) == run(2) == run(3)
