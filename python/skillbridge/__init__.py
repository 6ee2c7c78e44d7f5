"""skillbridge from Python: every task in Gymnasium's API, vectorised envs stepped in C++
threads, trained skills and runs (docs/python.md).

    import skillbridge
    env = skillbridge.make("walker-forward")
    obs, info = env.reset(seed=1)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
    print(info["reward_terms"], info["success"])
"""
from ._core import InputError, Rng, __version__, build_flavor, mix_seed
from ._env import Physics, SkillbridgeEnv, make, task_spec, tasks
from ._gym import HAVE_GYMNASIUM
from ._policy import Policy, load_policy
from ._progress import read_progress
from ._run import TrainedRun, load_run
from ._spec import TaskSpec
from ._vector import SkillbridgeVecEnv, make_vec

__all__ = [
    "HAVE_GYMNASIUM",
    "InputError",
    "Physics",
    "Policy",
    "Rng",
    "SkillbridgeEnv",
    "SkillbridgeVecEnv",
    "TaskSpec",
    "TrainedRun",
    "build_flavor",
    "load_policy",
    "load_run",
    "make",
    "make_vec",
    "mix_seed",
    "read_progress",
    "task_spec",
    "tasks",
]
