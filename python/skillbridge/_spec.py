"""TaskSpec: what an env is (env.spec). With Gymnasium it is a gymnasium EnvSpec (so wrappers
that copy or extend env.spec work) with skillbridge's fields added; without, the same fields on
a plain dataclass."""
import dataclasses
from typing import Any, Dict, Optional, Tuple

import numpy as np

from ._gym import gymnasium

if gymnasium is not None:
    from gymnasium.envs.registration import EnvSpec as _Base
else:

    @dataclasses.dataclass
    class _Base:
        """The fields of gymnasium.envs.registration.EnvSpec that code reads."""

        id: str
        entry_point: Any = None
        reward_threshold: Optional[float] = None
        nondeterministic: bool = False
        max_episode_steps: Optional[int] = None
        order_enforce: bool = True
        disable_env_checker: bool = False
        kwargs: Dict[str, Any] = dataclasses.field(default_factory=dict)
        additional_wrappers: Tuple[Any, ...] = dataclasses.field(default_factory=tuple)
        vector_entry_point: Any = None
        version: Optional[int] = dataclasses.field(default=None, init=False)

        def __post_init__(self):
            tail = self.id.rsplit("-v", 1)
            self.version = int(tail[1]) if len(tail) == 2 and tail[1].isdigit() else None


@dataclasses.dataclass
class TaskSpec(_Base):
    """id is "skillbridge/<task>-v<version>"; groups maps each observation group's name to its
    slice of the flat observation, in layout order."""

    task: str = ""
    robot: str = ""
    obs_dim: int = 0
    act_dim: int = 0
    dt: float = 0.0
    groups: Dict[str, slice] = dataclasses.field(default_factory=dict)
    primitives: Tuple[str, ...] = ()
    reward_terms: Tuple[str, ...] = ()
    reward: str = "sparse"
    complex: bool = False

    def split(self, obs):
        """The observation (or a batch, groups along the last axis) as a dict of named views."""
        obs = np.asarray(obs)
        return {name: obs[..., s] for name, s in self.groups.items()}


def spec_from_core(d, reward, kwargs):
    groups = {name: slice(start, start + size) for name, start, size in d["groups"]}
    return TaskSpec(
        id=f"skillbridge/{d['task']}-v{d['version']}",
        entry_point="skillbridge:SkillbridgeEnv",
        max_episode_steps=d["max_episode_steps"],
        kwargs=dict(kwargs),
        task=d["task"],
        robot=d["robot"],
        obs_dim=d["obs_dim"],
        act_dim=d["act_dim"],
        dt=d["dt"],
        groups=groups,
        primitives=tuple(d["primitives"]),
        reward_terms=tuple(d["reward_terms"]),
        reward=reward,
        complex=bool(d["primitives"]),
    )
