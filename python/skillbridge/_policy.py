"""load_policy(): a trained skill acting on numpy observations, with the C++ code (rl::ActorCritic)
that `skillbridge eval` uses, so the actions are the same bits."""
import os

from . import _core
from ._config import check_seed
from ._env import make
from ._spec import spec_from_core


class Policy:
    """A skill run directory (train-skill's, or robots/<robot>/skills/<task>)."""

    def __init__(self, run_or_skill_dir, checkpoint=None, seed=0):
        path = os.fspath(run_or_skill_dir)
        self._core = _core.Policy(path, os.fspath(checkpoint) if checkpoint else "",
                                  check_seed(seed))
        info = self._core.info
        self.dir = path
        self.task = info["task"]
        self.reward = info["reward"]
        self.task_config = dict(info["task_config"])  # the run's task overrides, as text
        self.checkpoint = info["checkpoint"]
        self.input_groups = tuple(info["input_groups"])
        self.spec = spec_from_core(info["spec"], self.reward, {"reward": self.reward})

    def act(self, obs, deterministic=True, rng=None):
        """The action for one observation (obs_dim,) or a batch (n, obs_dim). deterministic:
        the Gaussian mean; else a sample drawn from rng (a skillbridge.Rng, e.g. to follow
        eval's stream) or from this policy's own generator (seeded by load_policy's seed)."""
        return self._core.act(obs, bool(deterministic), rng)

    def play(self, env, seed, deterministic=True, rng=None):
        """One episode of env from reset(seed=seed), this policy acting (act's deterministic and
        rng); returns (episode return, steps, the last step's info). env stays at the episode's
        end, for a look at its physics."""
        obs, _ = env.reset(seed=seed)
        ret, steps = 0.0, 0
        while True:
            obs, reward, terminated, truncated, info = env.step(
                self.act(obs, deterministic=deterministic, rng=rng))
            ret += reward
            steps += 1
            if terminated or truncated:
                return ret, steps, info

    def value(self, obs):
        return self._core.value(obs)

    def seed(self, seed):
        self._core.seed(check_seed(seed))

    def make_env(self, **kwargs):
        """An env of the run's task with the run's reward and task config."""
        return make(self.task, reward=self.reward, config=self.task_config, **kwargs)

    def __repr__(self):
        return f"<Policy {self.task} from {self.checkpoint}>"


def load_policy(run_or_skill_dir, checkpoint=None, seed=0):
    return Policy(run_or_skill_dir, checkpoint=checkpoint, seed=seed)
