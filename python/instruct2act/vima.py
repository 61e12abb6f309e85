"""VIMA-Bench's interface over instruct2act's MuJoCo tabletop.

A loop written for ``vima_bench`` runs after changing its import line::

    from instruct2act.vima import make, ALL_PARTITIONS, PARTITION_TO_SPECS

    env = make("visual_manipulation", task_kwargs=PARTITION_TO_SPECS["test"][
        "combinatorial_generalization"]["visual_manipulation"], seed=0)
    obs = env.reset()                      # {"rgb": {"top", "front"}, "segm": {...}, "ee"}
    prompt, prompt_assets = env.get_prompt_and_assets()
    oracle = env.task.oracle(env)
    for _ in range(env.task.oracle_max_steps):
        action = oracle.act(obs)
        obs, reward, done, info = env.step(action)
        if done:
            break

Names, shapes and dtypes are VIMA-Bench's; what differs (the simulator, object ids in the
segmentation, depth's scale, the levels behind the partitions) is in docs/python.md.
"""

from __future__ import annotations

import os
import warnings

import numpy as np

from . import _core
from ._core import InputError
from .spaces import Box, Dict, Discrete

__all__ = ["make", "ALL_TASKS", "ALL_PARTITIONS", "PARTITION_TO_SPECS", "VIMAEnv", "InputError",
           "DEPTH_RANGE"]

ALL_TASKS = [t["name"] for t in _core.tasks()]
_TASKS = {t["name"]: t for t in _core.tasks()}

ALL_PARTITIONS = [
    "placement_generalization",
    "combinatorial_generalization",
    "novel_object_generalization",
    "novel_task_generalization",
]
# VIMA's partitions are our levels L1-L4
PARTITION_LEVELS = dict(zip(ALL_PARTITIONS, ["L1", "L2", "L3", "L4"]))

# the kwargs VIMA's partition files give each task: with a base object, without one (the rotating
# tasks draw from the asymmetric shapes), and the sweep's textures only
_WITH_BASE = {"visual_manipulation", "scene_understanding", "novel_adj", "novel_noun",
              "manipulate_old_neighbor", "pick_in_order_then_restore", "same_shape"}
_WITHOUT_BASE = {"rotate", "twist", "follow_order", "rearrange", "rearrange_then_restore"}
_ASYMMETRIC = {"rotate", "twist"}
_TEXTURES_ONLY = {"sweep_without_exceeding"}

# depth images span the cameras' near and far planes: metres = DEPTH_RANGE[0] + depth * span
DEPTH_RANGE = (_core.DEPTH_NEAR, _core.DEPTH_FAR)
_VIEWS = ["front", "top"]  # VIMA's order
_MODALITIES = {"rgb", "depth", "segm"}


def _task_kwargs(task: str, level: str) -> dict | None:
    """The kwargs of ``task`` at ``level`` in VIMA's layout, from our level's sets."""
    sets = _core.level_sets(level)
    if level == "L4":
        return None  # VIMA's novel tasks take their own defaults
    dragged = sets["asymmetric_dragged_objects" if task in _ASYMMETRIC else "dragged_objects"]
    bases = sets["base_objects_by_task"].get(task, sets["base_objects"])
    if task in _WITH_BASE:
        return {"possible_dragged_obj": list(dragged), "possible_base_obj": list(bases),
                "possible_dragged_obj_texture": list(sets["dragged_textures"]),
                "possible_base_obj_texture": list(sets["base_textures"])}
    if task in _WITHOUT_BASE:
        return {"possible_dragged_obj": list(dragged),
                "possible_dragged_obj_texture": list(sets["dragged_textures_without_base"])}
    if task in _TEXTURES_ONLY:
        return {"possible_dragged_obj_texture": list(sets["dragged_textures"]),
                "possible_base_obj_texture": list(sets["base_textures"])}
    return None


def _partition(level: str) -> dict:
    return {name: _task_kwargs(name, level) for name, t in _TASKS.items()
            if level in t["levels"]}


PARTITION_TO_SPECS = {
    # the training distribution is placement generalisation's (L1)
    "train": _partition("L1"),
    "test": {p: _partition(level) for p, level in PARTITION_LEVELS.items()},
}


def _level_of(task: str, task_kwargs: dict | None) -> str:
    """The level ``task_kwargs`` (an entry of PARTITION_TO_SPECS, or {"level": "L2"}) means."""
    levels = _TASKS[task]["levels"]
    if not task_kwargs:
        return levels[0]
    kwargs = dict(task_kwargs)
    if "level" in kwargs:
        level = kwargs.pop("level")
        if kwargs and kwargs != _task_kwargs(task, level):
            raise InputError(f"task_kwargs for {task} give level {level} and sets that are not "
                             f"that level's: {sorted(kwargs)}")
        return level
    for level in levels:
        if kwargs == _task_kwargs(task, level):
            return level
    raise InputError(
        f"task_kwargs for {task} are not one of PARTITION_TO_SPECS' entries for it (keys "
        f"{sorted(kwargs)}): this simulator samples by level; pass "
        f"PARTITION_TO_SPECS['test'][partition]['{task}'] or {{'level': 'L1'..'L4'}}")


def _episode_seed(seed: int, reset: int) -> int:
    """The episode the ``reset``-th reset after seed(seed) runs: ``seed`` itself first (the
    command line's episode of that seed), then seeds mixed from both (splitmix64)."""
    if reset == 0:
        return seed
    z = (seed * 0x9E3779B97F4A7C15 + reset) & 0xFFFFFFFFFFFFFFFF
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & 0xFFFFFFFFFFFFFFFF
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & 0xFFFFFFFFFFFFFFFF
    return (z ^ (z >> 31)) & 0x7FFFFFFFFFFFFFFF


class OracleAgent:
    """The task's privileged oracle: ``act(obs)`` is the next action, None when it sees nothing
    left to do. It reads the true state of the environment, not ``obs``."""

    def __init__(self, env: "VIMAEnv"):
        self._env = env

    def act(self, obs=None) -> dict | None:
        return self._env._core.oracle_action()


class VIMATask:
    """``env.task``: the task's name, step budget and oracle."""

    def __init__(self, env: "VIMAEnv", name: str):
        self._env = env
        self.task_name = name
        self.level = env._level

    @property
    def oracle_max_steps(self) -> int:
        """The most actions an episode of the task accepts (VIMA's max steps + 2)."""
        if self._env._core.running:
            return self._env._core.meta()["action_budget"]
        return _TASKS[self.task_name]["max_steps"] + 2

    def oracle(self, env: "VIMAEnv") -> OracleAgent:
        return OracleAgent(env)

    def __repr__(self) -> str:
        return f"VIMATask({self.task_name!r}, level={self.level!r})"


class VIMAEnv:
    """One VIMA task at one level; an episode per ``reset()``."""

    def __init__(self, task_name: str, task_kwargs: dict | None, modalities, seed: int | None):
        if task_name not in _TASKS:
            _core.EnvCore(task_name, "L1")  # raises the command line's unknown-task error
        self._level = _level_of(task_name, task_kwargs)
        self._core = _core.EnvCore(task_name, self._level)
        modalities = modalities or ["rgb", "segm"]
        if isinstance(modalities, str):
            modalities = [modalities]
        if not set(modalities) <= _MODALITIES:
            raise InputError(f"Unsupported modalities provided {modalities}; accepted: "
                             "rgb, depth, segm")
        self.modalities = list(modalities)
        self._task = VIMATask(self, task_name)
        self.prompt, self.prompt_assets = None, None
        self.meta_info = {}
        self.position_bounds = Box(low=np.array([0.25, -0.5], dtype=np.float32),
                                   high=np.array([0.75, 0.5], dtype=np.float32), shape=(2,),
                                   dtype=np.float32)
        rotation = Box(-1.0, 1.0, shape=(4,), dtype=np.float32)
        self.action_space = Dict(pose0_position=self.position_bounds, pose0_rotation=rotation,
                                 pose1_position=self.position_bounds, pose1_rotation=rotation)
        self.observation_space = self._observation_space(128, 256)
        self.seed(seed)

    def _observation_space(self, h: int, w: int) -> Dict:
        shapes = {"rgb": (Box, 0, 255, (3, h, w), np.uint8),
                  "depth": (Box, 0.0, 1.0, (1, h, w), np.float32),
                  "segm": (Box, 0, 255, (h, w), np.uint8)}
        space = Dict()
        for m in self.modalities:
            cls, low, high, shape, dtype = shapes[m]
            space[m] = Dict({v: cls(low, high, shape=shape, dtype=dtype) for v in _VIEWS})
        space["ee"] = Discrete(2)
        return space

    # gym's functions

    @property
    def task(self) -> VIMATask:
        return self._task

    @property
    def task_name(self) -> str:
        return self._task.task_name

    def seed(self, seed: int | None = None):
        """Seeds the episodes that follow: the first reset runs episode ``seed``."""
        if seed is None:
            seed = int.from_bytes(os.urandom(8), "little") & 0x7FFFFFFFFFFFFFFF
        if not isinstance(seed, (int, np.integer)) or seed < 0:
            raise InputError(f"seed must be a non-negative int, got {seed!r}")
        self._env_seed = int(seed)
        self._resets = 0
        return seed

    @property
    def global_seed(self):
        task_seed = self.meta_info.get("seed", _episode_seed(self._env_seed, self._resets))
        return self._env_seed, task_seed

    @global_seed.setter
    def global_seed(self, seed):
        self.seed(seed)

    def reset(self):
        seed = _episode_seed(self._env_seed, self._resets)
        self._resets += 1
        self._core.reset(seed)
        meta = self._core.meta()
        self.prompt = meta["prompt"]
        self.prompt_assets = self._core.prompt_assets()
        self.meta_info = {
            "end_effector_type": "spatula" if meta["spatula"] else "suction",
            "n_objects": len(meta["objects"]),
            # VIMA sets every task to "easy"; the level is ours
            "difficulty": "easy",
            "level": meta["level"],
            "views": list(_VIEWS),
            "modalities": list(self.modalities),
            "seed": seed,
            "action_bounds": {"low": self.position_bounds.low.copy(),
                              "high": self.position_bounds.high.copy()},
            "obj_id_to_info": {o["obj_id"]: {"obj_name": o["obj_name"],
                                             "texture_name": o["obj_color"],
                                             "obj_color": o["obj_color"]}
                               for o in meta["objects"]},
        }
        self._ee = 1 if meta["spatula"] else 0
        return self._observe()

    def get_prompt_and_assets(self):
        return self.prompt, self.prompt_assets

    def step(self, action=None, skip_oracle=True):
        """Executes ``action`` (VIMA's dict of pose0/pose1 positions and xyzw quaternions) with
        the task's end effector, then judges; ``(obs, reward, done, info)``."""
        if action is not None:
            self._core.step(*self._checked(action))
        status = self._core.status()
        info = {"prompt": self.prompt, "success": status["success"],
                "failure": status["done"] and not status["success"],
                "failure_reason": status["failure"]}
        return self._observe(), 0.0, status["done"], info

    def render(self, mode="human"):
        """The top view as an (H, W, 3) uint8 image (a view of the renderer's, not a copy)."""
        return np.transpose(self._core.observe(True, False, False)["rgb"]["top"], (1, 2, 0))

    def close(self):
        self._core.close()

    # what VIMA's assertions check, as errors that say what is wrong

    def _checked(self, action):
        if not isinstance(action, dict):
            raise InputError(f"an action is a dict of {sorted(self.action_space)}, got "
                             f"{type(action).__name__}")
        if set(action) != set(self.action_space):
            raise InputError(f"an action has the keys {sorted(self.action_space)}, got "
                             f"{sorted(action)}")
        out = []
        for key in ("pose0_position", "pose0_rotation", "pose1_position", "pose1_rotation"):
            why = self.action_space[key].why_not(action[key])
            if why:
                raise InputError(f"action[{key!r}] {why}")
            out.append([float(v) for v in np.asarray(action[key]).reshape(-1)])
        return out

    def _observe(self):
        obs = self._core.observe("rgb" in self.modalities, "segm" in self.modalities,
                                 "depth" in self.modalities)
        if "depth" in obs:
            near, far = DEPTH_RANGE
            obs["depth"] = {v: (d - np.float32(near)) / np.float32(far - near)
                            for v, d in obs["depth"].items()}
        obs["ee"] = self._ee
        return obs


def make(task_name: str, *, task_kwargs: dict | None = None, modalities=None,
         seed: int | None = None, debug: bool = False, display_debug_window: bool = False,
         render_prompt: bool = False, record_gui: bool = False, record_kwargs: dict | None = None,
         hide_arm_rgb: bool = True) -> VIMAEnv:
    """VIMA-Bench's ``make``: the environment of ``task_name`` at the level ``task_kwargs``
    names (an entry of PARTITION_TO_SPECS; None for the task's first level)."""
    if task_name is None:
        task_name = "visual_manipulation"  # VIMA's default task
    for flag, given in (("display_debug_window", display_debug_window),
                        ("render_prompt", render_prompt), ("record_gui", record_gui)):
        if given:
            warnings.warn(f"{flag}: this simulator opens no window; env.render() returns the "
                          "top view", stacklevel=2)
    if not hide_arm_rgb:
        warnings.warn("hide_arm_rgb=False: this simulator draws no robot arm", stacklevel=2)
    return VIMAEnv(task_name, task_kwargs, modalities, seed)
