"""make_vec(): N envs of one task stepped in C++ threads, in Gymnasium's vector API with its
default autoreset (AutoresetMode.NEXT_STEP): the step after a sub-env's episode ended ignores
that sub-env's action and returns its next episode's first observation, reward 0, terminated and
truncated False; or, with autoreset_mode="same_step", within the ending step, the ended
episode's last obs and info going to info["final_obs"] and info["final_info"]. Infos follow the
vector convention: info[k] is an array over the sub-envs and
info["_k"] marks the sub-envs that have k: the step's keys are absent on autoreset steps, which
carry the reset's episode_seed instead (as gymnasium.vector.SyncVectorEnv merges them)."""
import numpy as np

from . import _core
from ._closing import Closing
from ._config import check_seed, config_items
from ._core import InputError
from ._gym import gymnasium
from ._spaces import make_box
from ._spec import spec_from_core

if gymnasium is not None:
    import gymnasium.vector

    _VecBase = gymnasium.vector.VectorEnv
    _MODES = getattr(gymnasium.vector, "AutoresetMode", None)
    _MODES = ({"next_step": _MODES.NEXT_STEP, "same_step": _MODES.SAME_STEP} if _MODES
              else {"next_step": "NextStep", "same_step": "SameStep"})
else:
    _VecBase = object
    _MODES = {"next_step": "NextStep", "same_step": "SameStep"}


def _mode_word(mode):
    """"next_step" | "same_step" from that word, Gymnasium's enum or its value."""
    for word, value in _MODES.items():
        if mode == word or mode == value or getattr(mode, "value", None) == getattr(
                value, "value", value):
            return word
    raise InputError(f"autoreset_mode: value {mode!r}: expected 'next_step' or 'same_step'")


class SkillbridgeVecEnv(Closing, _VecBase):
    """The batches are the same bits for every num_threads (each sub-env owns its env and seed
    stream). reset(seed=s) seeds sub-env i with s + i (Gymnasium's rule)."""

    def __init__(self, task, num_envs, num_threads=1, reward="sparse", config=None,
                 randomize=True, autoreset_mode="next_step"):
        for name, value in (("num_envs", num_envs), ("num_threads", num_threads)):
            if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
                raise TypeError(f"{name}: {type(value).__name__}: expected an int")
        mode = _mode_word(autoreset_mode)
        self._core = _core.VecEnv(task, int(num_envs), int(num_threads), reward,
                                  config_items(config), bool(randomize), mode)
        d = self._core.spec
        kwargs = {"task": task, "reward": reward, "config": dict(config or {}),
                  "randomize": randomize}
        self.spec = spec_from_core(d, reward, kwargs)
        self.num_envs = int(num_envs)
        self.num_threads = self._core.num_threads
        self.single_observation_space = make_box(-np.inf, np.inf, (d["obs_dim"],))
        self.single_action_space = make_box(d["act_low"], d["act_high"], (d["act_dim"],))
        self.observation_space = make_box(-np.inf, np.inf, (self.num_envs, d["obs_dim"]))
        self.action_space = make_box(d["act_low"], d["act_high"], (self.num_envs, d["act_dim"]))
        self.metadata = {"autoreset_mode": _MODES[mode]}
        self._same_step = mode == "same_step"
        self.render_mode = None
        self._terms = tuple(d["reward_terms"])

    def reset(self, *, seed=None, options=None):
        """seed: None (each sub-env's own stream), an int s (sub-env i gets s + i) or a list of
        num_envs ints or Nones."""
        if options:
            raise InputError(f"reset: options {sorted(options)}: skillbridge envs take none")
        if seed is None:
            seeds = [None] * self.num_envs
        elif isinstance(seed, (list, tuple)):
            if len(seed) != self.num_envs:
                raise InputError(f"reset: {len(seed)} seeds for {self.num_envs} sub-envs")
            seeds = [check_seed(s, f"seed[{i}]") for i, s in enumerate(seed)]
        else:
            s = check_seed(seed)
            if s + self.num_envs > 2**64:
                raise InputError(f"seed: value {s}: seed + num_envs must be below 2**64")
            seeds = [s + i for i in range(self.num_envs)]
        obs = self._core.reset(seeds)
        every = np.ones(self.num_envs, dtype=bool)
        return obs, {"episode_seed": self._core.episode_seeds(), "_episode_seed": every}

    def step(self, actions):
        (obs, reward, terminated, truncated, success, diverged, reset, terms,
         final_obs) = self._core.step(actions)
        # the step's info exists for the sub-envs that were not reset (SyncVectorEnv's merge)
        has = ~reset
        any_reset = reset.any()
        # next-step autoreset rows hold zeros already (C++); same-step rows hold the ended step's
        mask = self._same_step and any_reset
        info = self._step_info(has, success, diverged, terms, mask)
        if any_reset:
            if self._same_step:  # the ended episodes' last obs and info, as Gymnasium's
                final = np.full(self.num_envs, None, dtype=object)
                for i in np.flatnonzero(reset):
                    final[i] = final_obs[i]
                info["final_obs"], info["_final_obs"] = final, reset
                info["final_info"] = self._step_info(reset, success, diverged, terms, True)
                info["_final_info"] = reset
            # the reset sub-envs' reset info
            info["episode_seed"] = np.where(reset, self._core.episode_seeds(), np.uint64(0))
            info["_episode_seed"] = reset
        return obs, reward, terminated, truncated, info

    def _step_info(self, has, success, diverged, terms, mask):
        """The vector info of the sub-envs marked in has; mask: zero the others (Gymnasium
        leaves zeros where a sub-env has no entry)."""
        if mask:
            terms = np.where(has[:, None], terms, 0.0)
            success, diverged = success & has, diverged & has
        terms_info = {name: terms[:, k] for k, name in enumerate(self._terms)}
        terms_info.update({"_" + name: has for name in self._terms})
        return {
            "reward_terms": terms_info,
            "_reward_terms": has,
            "success": success,
            "_success": has,
            "physics_diverged": diverged,
            "_physics_diverged": has,
        }

    def __repr__(self):
        return f"<SkillbridgeVecEnv {self.spec.task} x{self.num_envs}, {self.num_threads} threads>"


def make_vec(name, num_envs, num_threads=1, reward="sparse", config=None, **kwargs):
    """num_envs envs of task `name` stepped on num_threads C++ threads (see SkillbridgeVecEnv);
    autoreset_mode="next_step" (Gymnasium's default) or "same_step" (or Gymnasium's enum)."""
    return SkillbridgeVecEnv(name, num_envs, num_threads, reward=reward, config=config, **kwargs)
