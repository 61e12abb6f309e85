"""instruct2act from Python: the Instruct2Act loop (``run_episode``, a Python callable as the
program writer, ``prompt``, ``read``, ``perceive``, ``bench``) and, in ``instruct2act.vima``,
VIMA-Bench's interface over the same MuJoCo tabletop.

    import instruct2act as i2a

    record = i2a.run_episode("rotate", seed=3)           # the same record as `i2a episode --json`
    record["success"], record["program"]

    def writer(messages, last_error):                     # any model that lives in Python
        return my_model.chat(messages)                    # its answer; the code is taken from it
    record = i2a.run_episode("visual_manipulation", writer=writer)

The C++ work runs without the GIL: Python threads run episodes in parallel.
"""

from __future__ import annotations

import json
import os

import numpy as np

from . import _core
from ._core import InputError

__all__ = ["run_episode", "prompt", "read", "perceive", "bench", "tasks", "InputError"]


def _options(task, level, seed, modality, **options) -> dict:
    options = {k: v for k, v in options.items() if v is not None}
    if options.get("planner") == "openai":
        # as the command line: the server and key from the environment when not given
        if "llm_url" not in options and os.environ.get("OPENAI_BASE_URL"):
            options["llm_url"] = os.environ["OPENAI_BASE_URL"]
        if "api_key" not in options and os.environ.get("OPENAI_API_KEY"):
            options["api_key"] = os.environ["OPENAI_API_KEY"]
    return dict(task=task, level=level, seed=seed, modality=modality, **options)


def run_episode(task: str, level: str = "L1", seed: int = 0, modality: str = "multi",
                planner: str = "offline", program: str | None = None, writer=None,
                **options) -> dict:
    """Runs one episode and returns its record, the fields of ``i2a episode --json``.

    ``planner``: offline (the built-in writer), openai, replay or oracle; ``program``: a
    program's text to run instead; ``writer``: a callable ``writer(messages, last_error) -> str``
    that writes the programs (the record's planner is then "python"). ``options`` are the
    command line's episode options with ``_`` for ``-`` (``attempts``, ``segmenter``,
    ``retriever``, ``retriever_vocabulary``, ``prompt_style``, ``instruction``, ``llm_url``,
    ``model``, ``replay``, ``llm_cache``, ``trace``, ``scale``, ``preprocess=False`` for
    --no-preprocess, ...).
    Raises InputError (a ValueError) with the command line's message for bad input.
    """
    o = _options(task, level, seed, modality, planner=planner, program=program, **options)
    return json.loads(_core.run_episode_json(o, writer))


def prompt(task: str, level: str = "L1", seed: int = 0, modality: str = "multi",
           prompt_style: str = "full", instruction: str | None = None) -> str:
    """The prompt a program writer is first sent for that episode (``i2a prompt``)."""
    return _core.prompt(_options(task, level, seed, modality, prompt_style=prompt_style,
                                 instruction=instruction))


def read(instruction: str, clicks: int = 0) -> dict:
    """The offline writer's reading of an instruction, as ``i2a read --json`` prints it: its frame
    and slots, its task family, the objects it names (by placeholder, words or click), angle,
    restore, frames, direction, count, ..."""
    return json.loads(_core.read_json(instruction, clicks))


def perceive(image, queries=(), segmenter: str = "classic", retriever: str = "features",
             preprocess: bool = True, postprocess: bool = True) -> dict:
    """Segments an RGB image ((H, W, 3) or VIMA's (3, H, W), uint8) into object masks, cuts a
    crop per mask and scores every crop against each query (a text, or an image whose largest
    object is the query). Returns ``{"masks": [(H, W) uint8], "crops": [(h, w, 3) uint8],
    "boxes": [(row, col, height, width)], "scores": [[score per crop] per query]}``."""
    image = np.asarray(image)
    if image.ndim == 3 and image.shape[0] == 3 and image.shape[2] != 3:
        image = np.ascontiguousarray(image.transpose(1, 2, 0))  # a copy, in the layout needed
    queries = [q if isinstance(q, str) else _channels_last(np.asarray(q)) for q in queries]
    return _core.perceive(image, queries, segmenter, retriever, preprocess, postprocess)


def _channels_last(image: np.ndarray) -> np.ndarray:
    if image.ndim == 3 and image.shape[0] == 3 and image.shape[2] != 3:
        return np.ascontiguousarray(image.transpose(1, 2, 0))
    return image


def bench(tasks="six", levels="L1", episodes: int | None = None, seeds=None, jobs: int = 1,
          out: str = "out/bench", **options) -> dict:
    """Runs ``i2a bench``'s grid: every (task, level) pair that exists over the seeds (0 ..
    episodes - 1, or ``seeds`` as a list or "0,4,10-19"), records appended to
    ``out/results.jsonl`` (a rerun skips what is there), and returns ``out/summary.json``'s
    content. ``options`` are run_episode's."""
    if isinstance(tasks, str):
        task_list, named = _core.parse_task_list(tasks)
    else:
        task_list, named = [str(t) for t in tasks], True
    level_list = levels.split(",") if isinstance(levels, str) else list(levels)
    if (episodes is None) == (seeds is None):
        raise InputError("give episodes=N or seeds=LIST, one of them")
    if episodes is not None:
        if int(episodes) < 1:
            raise InputError(f"episodes must be at least 1, got {episodes}")
        seed_list = list(range(int(episodes)))
    elif isinstance(seeds, str):
        seed_list = _core.parse_seeds(seeds)
    else:
        seed_list = [int(s) for s in seeds]
    o = {k: v for k, v in _options(None, None, None, options.pop("modality", None),
                                    **options).items() if v is not None}
    return json.loads(_core.bench_json(o, task_list, named, level_list, seed_list, jobs, out))


def tasks() -> list:
    """Every task with its number, template, step budget and levels (``i2a tasks --json``)."""
    return _core.tasks()
