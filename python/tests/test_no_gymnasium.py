"""The fallback spaces and spec (Gymnasium absent, or SKILLBRIDGE_NO_GYMNASIUM=1): the module
works the same, run in a subprocess so the switch cannot leak into other tests."""
import os
import subprocess
import sys

CODE = r"""
import numpy as np, skillbridge
assert not skillbridge.HAVE_GYMNASIUM
env = skillbridge.make("walker-forward")
box = env.action_space
assert box.shape == (6,) and box.dtype == np.float64 and (box.low == -1).all() and (box.high == 1).all()
box.seed(3)
a = box.sample()
assert a in box and a.shape == (6,) and a.dtype == np.float64
assert np.full(6, 2.0) not in box
assert env.observation_space.sample().shape == (env.spec.obs_dim,)
assert env.spec.version >= 1 and env.spec.max_episode_steps > 0 and env.spec.additional_wrappers == ()
obs, info = env.reset(seed=1)
assert obs in env.observation_space
env.step(a)
vec = skillbridge.make_vec("walker-forward", num_envs=2, num_threads=2)
assert vec.metadata["autoreset_mode"] == "NextStep"
vec.reset(seed=1)
vec.step(vec.action_space.sample())
print("fallback ok")
"""


def test_fallback_classes_work_without_gymnasium():
    env = dict(os.environ, SKILLBRIDGE_NO_GYMNASIUM="1")
    out = subprocess.run([sys.executable, "-c", CODE], env=env, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert "fallback ok" in out.stdout
