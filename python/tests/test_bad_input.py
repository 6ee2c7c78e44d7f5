"""Bad input raises a Python exception with a clear message and leaves the env usable: the
interpreter never crashes, and a rejected step does not move the simulation."""
import numpy as np
import pytest

import skillbridge


@pytest.fixture
def env():
    e = skillbridge.make("walker-forward")
    e.reset(seed=2)
    return e


def twin_after(actions):
    e = skillbridge.make("walker-forward")
    e.reset(seed=2)
    for a in actions:
        out = e.step(a)
    return out


@pytest.mark.parametrize(
    "action, error, message",
    [
        (np.zeros(7), skillbridge.InputError, r"shape \(7,\): expected \(6,\)"),
        (np.zeros((1, 6)), skillbridge.InputError, r"shape \(1, 6\): expected \(6,\)"),
        (np.float64(0.0), skillbridge.InputError, r"shape \(\)"),
        (np.zeros(6, dtype=np.int64), TypeError, "dtype int64"),
        (np.zeros(6, dtype=bool), TypeError, "dtype bool"),
        (["a"] * 6, TypeError, "dtype"),
        ([0, 0, 0, 0, 0, 0], TypeError, "dtype int64"),
        (np.zeros(6, dtype=np.complex128), TypeError, "dtype complex128"),
        (np.array([0.0, np.nan, 0, 0, 0, 0]), skillbridge.InputError, "finite|NaN|nan"),
        (np.array([0.0, 0, 0, np.inf, 0, 0]), skillbridge.InputError, "finite|inf"),
    ],
)
def test_bad_action_raises_and_leaves_state(env, action, error, message):
    assert env.spec.act_dim == 6
    good = np.full(6, 0.3)
    env.step(good)
    with pytest.raises(error, match=message):
        env.step(action)
    # the rejected step changed nothing: the next step equals a twin's that never saw it
    obs, reward, *_ = env.step(good)
    twin_obs, twin_reward, *_ = twin_after([good, good])
    assert obs.tobytes() == twin_obs.tobytes() and reward == twin_reward


def test_float32_and_strided_actions_are_accepted(env):
    a64 = np.linspace(-0.5, 0.5, 6)
    obs32 = env.step(a64.astype(np.float32))[0]
    twin = skillbridge.make("walker-forward")
    twin.reset(seed=2)
    obs = twin.step(a64.astype(np.float32).astype(np.float64))[0]
    assert obs32.tobytes() == obs.tobytes()
    wide = np.zeros(12)
    env.step(wide[::2])  # a non-contiguous view


def test_unknown_task_names_closest():
    with pytest.raises(skillbridge.InputError, match="unknown task 'walker-forwad'.*walker-forward"):
        skillbridge.make("walker-forwad")


def test_unknown_config_key_and_bad_values():
    with pytest.raises(skillbridge.InputError, match="no_such_key"):
        skillbridge.make("walker-forward", config={"no_such_key": 1.0})
    with pytest.raises(TypeError, match="expected bool, int, float or str"):
        skillbridge.make("walker-forward", config={"x_vel_reward": [1.0]})
    with pytest.raises(TypeError, match="expected a dict"):
        skillbridge.make("walker-forward", config=[("a", 1)])
    with pytest.raises(skillbridge.InputError, match="reward: value 'medium'"):
        skillbridge.make("walker-hurdle", reward="medium")
    with pytest.raises(skillbridge.InputError, match="render_mode"):
        skillbridge.make("walker-forward", render_mode="human")


def test_step_before_reset():
    e = skillbridge.make("walker-forward")
    with pytest.raises(skillbridge.InputError, match="reset"):
        e.step(np.zeros(6))


def test_closed_env():
    e = skillbridge.make("walker-forward", render_mode="rgb_array")
    e.reset(seed=1)
    e.close()
    e.close()  # closing twice is fine
    assert e.closed
    for call in (lambda: e.step(np.zeros(6)), lambda: e.reset(seed=1), e.render,
                 lambda: e.physics.qpos):
        with pytest.raises(skillbridge.InputError, match="closed"):
            call()
    assert e.observation_space.shape == (e.spec.obs_dim,)  # the spaces outlive the env


def test_bad_seeds_and_options(env):
    with pytest.raises(skillbridge.InputError, match="2\\*\\*64"):
        env.reset(seed=-1)
    with pytest.raises(TypeError, match="float"):
        env.reset(seed=1.5)
    with pytest.raises(skillbridge.InputError, match="options"):
        env.reset(seed=1, options={"foo": 1})
    env.reset(seed=1, options={})


def test_bad_state(env):
    nq = len(env.physics.qpos)
    with pytest.raises(skillbridge.InputError, match="qpos: shape"):
        env.physics.set_state(np.zeros(nq + 1), np.zeros(nq))
    with pytest.raises(skillbridge.InputError, match="finite"):
        env.physics.set_state(np.full(nq, np.nan), np.zeros(nq))


def test_vector_bad_input():
    with pytest.raises(skillbridge.InputError, match="num_envs"):
        skillbridge.make_vec("walker-forward", num_envs=0)
    with pytest.raises(skillbridge.InputError, match="num_threads"):
        skillbridge.make_vec("walker-forward", num_envs=2, num_threads=0)
    with pytest.raises(TypeError, match="num_envs"):
        skillbridge.make_vec("walker-forward", num_envs=2.0)
    vec = skillbridge.make_vec("walker-forward", num_envs=3, num_threads=2)
    with pytest.raises(skillbridge.InputError, match="reset"):
        vec.step(np.zeros((3, 6)))
    vec.reset(seed=5)
    with pytest.raises(skillbridge.InputError, match=r"shape \(2, 6\): expected \(3, 6\)"):
        vec.step(np.zeros((2, 6)))
    with pytest.raises(TypeError, match="dtype"):
        vec.step(np.zeros((3, 6), dtype=np.int32))
    bad = np.zeros((3, 6))
    bad[1, 2] = np.nan
    with pytest.raises(skillbridge.InputError, match=r"actions\[1, 2\].*no sub-env was stepped"):
        vec.step(bad)
    # no sub-env moved: the next batch equals a fresh vector env's first
    obs = vec.step(np.zeros((3, 6)))[0]
    fresh = skillbridge.make_vec("walker-forward", num_envs=3)
    fresh.reset(seed=5)
    assert obs.tobytes() == fresh.step(np.zeros((3, 6)))[0].tobytes()
    with pytest.raises(skillbridge.InputError, match="seeds for"):
        vec.reset(seed=[1, 2])
    vec.close()
    with pytest.raises(skillbridge.InputError, match="closed"):
        vec.step(np.zeros((3, 6)))


def test_two_threads_on_one_env_raise_instead_of_racing():
    import threading

    env = skillbridge.make("walker-forward")
    env.reset(seed=1)
    errors, done = [], []

    def worker():
        for _ in range(300):
            try:
                _, _, terminated, truncated, _ = env.step(np.zeros(6))
                if terminated or truncated:
                    env.reset()
                env.physics.contacts()
            except ValueError as e:  # InputError (a ValueError) only for "episode has ended"
                errors.append(str(e))
        done.append(True)

    threads = [threading.Thread(target=worker) for _ in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(done) == 2
    assert all("in use by another thread" in e or "reset" in e for e in errors), errors[:3]
    env.reset(seed=1)
    env.step(np.zeros(6))
