"""make(): one skillbridge task in Gymnasium's API (docs/python.md)."""
import dataclasses

import numpy as np

from . import _core
from ._closing import Closing
from ._config import check_seed, config_items
from ._forward import core_call, core_value
from ._core import InputError
from ._gym import gymnasium
from ._spaces import Dict, make_box
from ._spec import TaskSpec, spec_from_core

_EnvBase = gymnasium.Env if gymnasium is not None else object


class Physics:
    """The simulation under an env, in the C++ layer's order (src/physics/simulation.h): qpos
    and qvel in RobotModel::dof_joints order, link poses as x y z qw qx qy qz in link order."""

    def __init__(self, core):
        self._core = core

    qpos = core_call("qpos")
    qvel = core_call("qvel")
    time = core_call("time")

    def set_state(self, qpos, qvel):
        """Puts the robot in this joint state mid-episode (Gymnasium's set_state)."""
        self._core.set_state(qpos, qvel)

    def link_poses(self):
        return self._core.link_poses()

    def contacts(self):
        """The active contacts after the last substep, as dicts naming both bodies."""
        return self._core.contacts()

    robot = core_call("robot",
                      "The robot model: links with masses, moving joints in qpos order, actuators.")

    @property
    def link_names(self):
        return [link["name"] for link in self._core.robot()["links"]]


class SkillbridgeEnv(Closing, _EnvBase):
    """A skillbridge task. reset(seed=s) starts exactly the episode the C++ commands start with
    seed s; later reset() calls draw their seeds from a stream seeded by s."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 30}

    def __init__(
        self,
        task,
        reward="sparse",
        config=None,
        render_mode=None,
        randomize=True,
        width=640,
        height=480,
        camera="auto",
        dict_obs=False,
    ):
        if render_mode not in (None, "rgb_array"):
            raise InputError(f"render_mode: value {render_mode!r}: expected None or 'rgb_array'")
        items = config_items(config)
        self._core = _core.Env(task, reward, items, bool(randomize))
        kwargs = {"task": task, "reward": reward, "config": dict(config or {}),
                  "randomize": randomize, "dict_obs": dict_obs}
        self.spec = spec_from_core(self._core.spec, reward, kwargs)
        self._dict_obs = bool(dict_obs)
        if self._dict_obs:  # observations as {group: array}, in layout order
            self.observation_space = Dict(
                {name: make_box(-np.inf, np.inf, (s.stop - s.start,))
                 for name, s in self.spec.groups.items()})
        else:
            self.observation_space = make_box(-np.inf, np.inf, (self.spec.obs_dim,))
        d = self._core.spec
        self.action_space = make_box(d["act_low"], d["act_high"], (self.spec.act_dim,))
        self.render_mode = render_mode
        self.metadata = dict(self.metadata, render_fps=max(1, round(1.0 / self.spec.dt)))
        self._render_args = (int(width), int(height), str(camera))
        self.physics = Physics(self._core)

    @property
    def spec(self):
        return self._spec

    @spec.setter
    def spec(self, value):
        # why: gymnasium.make() assigns a plain EnvSpec of its own; skillbridge's fields (groups,
        # reward terms, ...) are kept and Gymnasium's taken from it
        old = getattr(self, "_spec", None)
        if old is None or value is None or isinstance(value, TaskSpec):
            self._spec = value
            return
        base = {f.name: getattr(value, f.name) for f in dataclasses.fields(value) if f.init}
        self._spec = dataclasses.replace(old, **base)

    def reset(self, *, seed=None, options=None):
        seed = check_seed(seed)
        if options:
            raise InputError(f"reset: options {sorted(options)}: skillbridge envs take none")
        if gymnasium is not None:
            super().reset(seed=seed)  # Gymnasium's np_random bookkeeping; the env uses its own
        obs = self._core.reset(seed)
        if self._dict_obs:
            obs = self.spec.split(obs)
        # np.uint64: seeds drawn from the stream use all 64 bits (vector infos batch by type)
        return obs, {"episode_seed": np.uint64(self._core.episode_seed)}

    def step(self, action):
        """(obs, reward, terminated, truncated, info); info holds reward_terms (which sum to
        reward), success and physics_diverged."""
        if self._dict_obs:
            obs, reward, terminated, truncated, info = self._core.step(action)
            return self.spec.split(obs), reward, terminated, truncated, info
        return self._core.step(action)

    def render(self):
        if self.render_mode != "rgb_array":
            raise InputError("render: make the env with render_mode='rgb_array'")
        return self._core.render(*self._render_args)

    elapsed_steps = core_value("elapsed_steps")

    # --- complex tasks: the rule-based meta-policy and the primitives' completion tests ---
    @property
    def primitives(self):
        return self.spec.primitives

    def next_primitive(self, obs, prev=-1):
        """Index into spec.primitives of the primitive to run next (prev = -1 at the start)."""
        return self._core.next_primitive(obs, prev)

    def primitive_done(self, primitive, obs, init=False):
        return self._core.primitive_done(primitive, obs, init)

    def __repr__(self):
        return f"<SkillbridgeEnv {self.spec.task}>"


def tasks():
    """Every registered task name, in `skillbridge tasks` order."""
    return list(_core.task_names())


def task_spec(name, reward="sparse", config=None):
    """The spec of a task without building its physics."""
    d = _core.task_spec(name, reward, config_items(config))
    return spec_from_core(dict(d, reward_terms=[]), reward, {"reward": reward})


def make(name, reward="sparse", config=None, render_mode=None, **kwargs):
    """The env of task `name` (see tasks()); reward is 'sparse' or 'dense' (complex tasks),
    config overrides the task's Config fields (`skillbridge tasks --describe`)."""
    return SkillbridgeEnv(name, reward=reward, config=config, render_mode=render_mode, **kwargs)
