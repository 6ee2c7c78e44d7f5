"""load_run(): a trained run played out by the C++ drivers of `skillbridge render --run`: a
skill run's policy on its task, or an HRL run's composite controller (the task's meta-policy,
the primitives, the transition policies), choosing every action itself."""
import os

from . import _core
from ._config import check_seed
from ._forward import core_call, core_value
from ._spec import spec_from_core


class TrainedRun:
    """reset(seed) starts an episode (the seed determines every draw in it); step() takes no
    action and returns (obs, reward, terminated, truncated, info), info naming the controller
    that acts next, whether it is a transition, and the target's proximity."""

    def __init__(self, run_dir=None, method=None, task=None, skills=None, checkpoint=None,
                 sampled=False, randomize=True):
        text = lambda p: os.fspath(p) if p else ""  # noqa: E731
        self._core = _core.Run(text(run_dir), method or "", task or "", text(skills),
                               text(checkpoint), bool(sampled), bool(randomize))
        d = self._core.spec
        self.spec = spec_from_core(d, "sparse", {})
        self.kind = self._core.kind
        self.method = self._core.method
        self.description = self._core.description

    def reset(self, seed):
        self._core.reset(check_seed(seed, "seed"))

    def step(self):
        return self._core.step()

    controller = core_value("controller")
    elapsed_steps = core_value("elapsed_steps")
    qpos = core_call("qpos")

    def render(self, width=640, height=480, camera="auto"):
        return self._core.render(width, height, camera)

    def __repr__(self):
        return f"<TrainedRun {self.description}>"


def load_run(run_dir=None, method=None, task=None, skills=None, checkpoint=None, sampled=False,
             randomize=True):
    """A run directory (kind "skill" or "hrl"); or, with method="no-tp" and task, the task's
    primitives from a skills directory (default robots/<robot>/skills) back to back."""
    return TrainedRun(run_dir, method, task, skills, checkpoint, sampled, randomize)
