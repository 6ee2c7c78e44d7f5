"""Trained skills from Python act with the C++ code: eval's episodes, replayed from Python,
give eval's mean return bit for bit (every action and step identical); bad run directories and
checkpoints raise InputError."""
import json
import shutil

import numpy as np
import pytest

import skillbridge


def python_eval(policy, episodes, deterministic, seed):
    """rl::Evaluate's protocol (src/cli/cmd_eval.cc): one Rng(MixSeed(seed, 0)) draws every
    reset seed and, when sampling, the action noise."""
    env = policy.make_env()
    rng = skillbridge.Rng(skillbridge.mix_seed(seed, 0))
    returns = []
    for _ in range(episodes):
        ret, _, _ = policy.play(env, rng.next_u64(), deterministic=deterministic, rng=rng)
        returns.append(ret)
    mean = 0.0
    for r in returns:
        mean += r
    return mean / len(returns)


@pytest.mark.parametrize("deterministic", [True, False])
def test_actions_equal_cpp_eval_bit_for_bit(cli, skill_dir, deterministic):
    policy = skillbridge.load_policy(skill_dir)
    assert policy.task == "walker-forward"
    args = ["eval", "--run", skill_dir, "--episodes", 2, "--seed", 4, "--json"]
    if deterministic:
        args.append("--deterministic")
    cpp = json.loads(cli(*args))
    assert python_eval(policy, 2, deterministic, 4) == cpp["mean_return"]


def test_batch_act_equals_row_by_row(skill_dir):
    policy = skillbridge.load_policy(skill_dir)
    env = policy.make_env()
    rows = [env.reset(seed=s)[0] for s in range(4)]
    batch = policy.act(np.stack(rows))
    assert batch.shape == (4, env.spec.act_dim)
    for i, obs in enumerate(rows):
        assert policy.act(obs).tobytes() == batch[i].tobytes()
    assert np.isfinite(policy.value(rows[0]))
    # float32 observations are widened exactly, so they act as their float64 values
    o32 = rows[0].astype(np.float32)
    assert policy.act(o32).tobytes() == policy.act(o32.astype(np.float64)).tobytes()


def test_sampling_is_seeded(skill_dir):
    obs = skillbridge.load_policy(skill_dir).make_env().reset(seed=1)[0]
    a = skillbridge.load_policy(skill_dir, seed=3).act(obs, deterministic=False)
    b = skillbridge.load_policy(skill_dir, seed=3).act(obs, deterministic=False)
    c = skillbridge.load_policy(skill_dir, seed=4).act(obs, deterministic=False)
    assert a.tobytes() == b.tobytes() and a.tobytes() != c.tobytes()


def copy_skill(skill_dir, tmp_path):
    dst = tmp_path / "skill"
    dst.mkdir()
    for name in ("config.toml", "latest.sbck"):
        shutil.copy(skill_dir / name, dst / name)
    return dst


def test_corrupted_checkpoint_raises(skill_dir, tmp_path):
    dst = copy_skill(skill_dir, tmp_path)
    data = bytearray((dst / "latest.sbck").read_bytes())
    data[len(data) // 2] ^= 0x40
    (dst / "latest.sbck").write_bytes(bytes(data))
    with pytest.raises(skillbridge.InputError, match="latest.sbck"):
        skillbridge.load_policy(dst)


def test_truncated_checkpoint_raises(skill_dir, tmp_path):
    dst = copy_skill(skill_dir, tmp_path)
    data = (dst / "latest.sbck").read_bytes()
    (dst / "latest.sbck").write_bytes(data[: len(data) // 3])
    with pytest.raises(skillbridge.InputError, match="latest.sbck"):
        skillbridge.load_policy(dst)


def test_missing_directory_and_bad_obs(skill_dir, tmp_path):
    with pytest.raises(skillbridge.InputError):
        skillbridge.load_policy(tmp_path / "nothing-here")
    policy = skillbridge.load_policy(skill_dir)
    with pytest.raises(skillbridge.InputError, match="shape"):
        policy.act(np.zeros(3))
    with pytest.raises(skillbridge.InputError, match="not finite"):
        policy.act(np.full(policy.spec.obs_dim, np.nan))
    with pytest.raises(TypeError, match="dtype"):
        policy.act(np.zeros(policy.spec.obs_dim, dtype=np.int64))


def test_read_progress(skill_dir):
    p = skillbridge.read_progress(skill_dir)
    lines = (skill_dir / "progress.csv").read_text().splitlines()
    assert list(p) == lines[0].split(",")
    assert len(p["iteration"]) == len(lines) - 1 > 0
    assert np.all(np.diff(p["env_steps"]) > 0)
    assert p["iteration"][-1] == float(lines[-1].split(",")[0])


def test_read_progress_errors(tmp_path):
    with pytest.raises(FileNotFoundError):
        skillbridge.read_progress(tmp_path)
    (tmp_path / "progress.csv").write_text("a,b\n1,2\n3\n")
    with pytest.raises(skillbridge.InputError, match=":3: 1 fields"):
        skillbridge.read_progress(tmp_path)


def test_hrl_run_is_refused_with_a_message(tmp_path):
    (tmp_path / "config.toml").write_text('kind = "hrl"\ntask = "walker-hurdle"\n')
    with pytest.raises(skillbridge.InputError, match="load_policy reads skill runs"):
        skillbridge.load_policy(tmp_path)


def test_explicit_checkpoint(skill_dir):
    a = skillbridge.load_policy(skill_dir)
    b = skillbridge.load_policy(skill_dir, checkpoint=skill_dir / "latest.sbck")
    obs = a.make_env().reset(seed=2)[0]
    assert a.act(obs).tobytes() == b.act(obs).tobytes()


def test_load_run_skill_equals_policy_loop(skill_dir):
    """A skill run played by the C++ driver takes the mean actions load_policy gives."""
    run = skillbridge.load_run(skill_dir)
    assert run.kind == "skill" and run.spec.task == "walker-forward"
    policy = skillbridge.load_policy(skill_dir)
    env = policy.make_env()
    obs, _ = env.reset(seed=6)
    run.reset(6)
    for _ in range(200):
        obs, reward, terminated, truncated, _ = env.step(policy.act(obs))
        r_obs, r_reward, r_term, r_trunc, info = run.step()
        assert r_obs.tobytes() == obs.tobytes() and r_reward == reward
        assert info["controller"] == "walker-forward" and not info["in_transition"]
        if terminated or truncated:
            break
    with pytest.raises(skillbridge.InputError):
        skillbridge.load_run(skill_dir, method="no-tp")


def test_load_run_no_tp_sequences_the_skills():
    run = skillbridge.load_run(method="no-tp", task="walker-patrol")
    assert run.spec.primitives
    seen = set()
    for seed in (1, 1):
        run.reset(seed)
        trace = []
        for _ in range(300):
            obs, reward, terminated, truncated, info = run.step()
            trace.append((obs.tobytes(), reward, info["controller"]))
            assert info["controller"] in run.spec.primitives
            if terminated or truncated:
                break
        seen.add(tuple(trace))
    assert len(seen) == 1, "the same seed plays the same episode"
    frame = run.render(64, 48)
    assert frame.shape == (48, 64, 3) and frame.std() > 5
