"""With Gymnasium importable: the envs are gymnasium.Env / VectorEnv subclasses with
gymnasium.spaces.Box and pass Gymnasium's environment checker. Skipped where Gymnasium is not
installed (it is not a Debian package); the fallback classes are tested everywhere else."""
import numpy as np
import pytest

import skillbridge

gymnasium = pytest.importorskip("gymnasium")
pytestmark = pytest.mark.skipif(not skillbridge.HAVE_GYMNASIUM,
                                reason="SKILLBRIDGE_NO_GYMNASIUM is set")


@pytest.mark.parametrize("task", ["walker-forward", "jaco-pick", "walker-hurdle"])
def test_env_checker(task):
    from gymnasium.utils.env_checker import check_env

    env = skillbridge.make(task)
    assert isinstance(env, gymnasium.Env)
    assert isinstance(env.action_space, gymnasium.spaces.Box)
    assert isinstance(env.spec, gymnasium.envs.registration.EnvSpec)
    check_env(env)


def test_env_checker_dict_observations():
    from gymnasium.utils.env_checker import check_env

    env = skillbridge.make("walker-forward", dict_obs=True)
    assert isinstance(env.observation_space, gymnasium.spaces.Dict)
    check_env(env)


def test_spec_make_and_wrappers():
    env = skillbridge.make("walker-forward", config={"x_vel_limit": 3.0})
    again = env.spec.make()
    assert again.unwrapped.spec.task == "walker-forward"
    wrapped = gymnasium.wrappers.RecordEpisodeStatistics(env)
    wrapped.reset(seed=1)
    for _ in range(2000):
        *_, terminated, truncated, info = wrapped.step(wrapped.action_space.sample())
        if terminated or truncated:
            break
    assert "episode" in info
    assert wrapped.spec.additional_wrappers


def test_vector_env_is_a_gymnasium_vector_env():
    vec = skillbridge.make_vec("walker-forward", num_envs=2, num_threads=2)
    assert isinstance(vec, gymnasium.vector.VectorEnv)
    assert vec.action_space.shape == (2, vec.spec.act_dim)
    vec.reset(seed=1)
    obs, *_ = vec.step(vec.action_space.sample())
    assert obs in vec.observation_space
    vec.close()


def test_render_mode_check():
    from gymnasium.utils.passive_env_checker import env_render_passive_checker

    env = skillbridge.make("walker-forward", render_mode="rgb_array", width=64, height=48)
    env.reset(seed=1)
    env_render_passive_checker(env)
    assert env.render().shape == (48, 64, 3)


def test_vector_env_equals_gymnasium_sync_vector_env():
    """make_vec steps, autoresets and merges infos as SyncVectorEnv over make() envs does."""
    n = 3
    sync = gymnasium.vector.SyncVectorEnv([lambda: skillbridge.make("walker-forward")] * n)
    vec = skillbridge.make_vec("walker-forward", num_envs=n, num_threads=2)
    a_obs, a_info = sync.reset(seed=5)
    b_obs, b_info = vec.reset(seed=5)
    assert a_obs.tobytes() == b_obs.tobytes()
    assert np.array_equal(a_info["episode_seed"], b_info["episode_seed"])
    rng = np.random.default_rng(0)
    resets = 0
    for _ in range(300):
        acts = rng.uniform(-1, 1, (n, vec.spec.act_dim))
        a, b = sync.step(acts), vec.step(acts)
        for x, y in zip(a[:4], b[:4]):
            assert x.tobytes() == y.tobytes()
        assert a[4].keys() == b[4].keys()
        for key in ("success", "_success", "physics_diverged", "_physics_diverged"):
            assert np.array_equal(a[4][key], b[4][key]), key
        for name in vec.spec.reward_terms:
            assert np.array_equal(a[4]["reward_terms"][name], b[4]["reward_terms"][name])
        if "episode_seed" in a[4]:
            resets += 1
            assert np.array_equal(a[4]["_episode_seed"], b[4]["_episode_seed"])
            # SyncVectorEnv reseeds a sub-env's stream only through reset(seed=...); both draw
            # the unseeded episode's seed from the same per-env stream
            assert np.array_equal(a[4]["episode_seed"], b[4]["episode_seed"])
    assert resets > 0


def test_same_step_vector_env_equals_gymnasium_sync_vector_env():
    mode = gymnasium.vector.AutoresetMode.SAME_STEP
    n = 3
    sync = gymnasium.vector.SyncVectorEnv([lambda: skillbridge.make("walker-forward")] * n,
                                          autoreset_mode=mode)
    vec = skillbridge.make_vec("walker-forward", num_envs=n, num_threads=2, autoreset_mode=mode)
    assert vec.metadata["autoreset_mode"] == mode
    sync.reset(seed=5)
    vec.reset(seed=5)
    rng = np.random.default_rng(0)
    ends = 0
    for _ in range(300):
        acts = rng.uniform(-1, 1, (n, vec.spec.act_dim))
        a, b = sync.step(acts), vec.step(acts)
        for x, y in zip(a[:4], b[:4]):
            assert x.tobytes() == y.tobytes()
        ai, bi = a[4], b[4]
        assert ai.keys() == bi.keys()
        if "final_obs" in ai:
            ends += 1
            for key in ("_final_obs", "_final_info", "_episode_seed", "episode_seed"):
                assert np.array_equal(ai[key], bi[key]), key
            for i in np.flatnonzero(ai["_final_obs"]):
                assert ai["final_obs"][i].tobytes() == bi["final_obs"][i].tobytes()
            for key in ("success", "_success", "physics_diverged"):
                assert np.array_equal(ai["final_info"][key], bi["final_info"][key]), key
        for key in ("success", "_success", "physics_diverged", "_physics_diverged"):
            assert np.array_equal(ai[key], bi[key]), key
        for name in vec.spec.reward_terms:
            assert ai["reward_terms"][name].tobytes() == bi["reward_terms"][name].tobytes()
    assert ends > 0
