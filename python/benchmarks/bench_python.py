"""What Python adds to instruct2act's costs, measured (a benchmark, not a test).

1. Episodes: 300 episodes (visual_manipulation L1, seeds 0-299, the offline writer) through
   instruct2act.run_episode in one process, against `i2a bench` with the same grid and
   --jobs 1. Both are timed as whole processes (start, the texture catalogue, every episode),
   and the Python loop is also timed warm (after one episode).
2. Steps: the oracle's episodes through instruct2act.vima (reset, oracle.act, actions clipped
   with numpy, env.step with VIMA's checks, observations as numpy arrays) against the same
   episodes in C++ (_core.cpp_oracle_loop: sample, prompt images, the oracle's action, the step,
   both views observed); time per step, episode set-up included.

    PYTHONPATH=build/python /usr/bin/python3 python/benchmarks/bench_python.py [--repeats 3]
        [--part all|episodes|steps]
"""

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
EPISODE_LOOP = """
import time, instruct2act as i2a
start = time.perf_counter()
for seed in range({n}):
    i2a.run_episode("visual_manipulation", seed=seed)
print(time.perf_counter() - start)
"""


def timed(cmd, env=None) -> float:
    start = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.PIPE, env=env)
    return time.perf_counter() - start


def episodes(n: int, binary: str) -> tuple[float, float, float]:
    env = dict(os.environ, PYTHONPATH=str(ROOT / "build" / "python"))
    with tempfile.TemporaryDirectory() as out:
        cli = timed([binary, "bench", "--tasks", "visual_manipulation", "--levels", "L1",
                     "--seeds", f"0-{n - 1}", "--jobs", "1", "--out", out])
    python = timed([sys.executable, "-c", EPISODE_LOOP.format(n=n)], env=env)
    import instruct2act as i2a
    i2a.run_episode("visual_manipulation", seed=0)
    start = time.perf_counter()
    for seed in range(n):
        i2a.run_episode("visual_manipulation", seed=seed)
    warm = time.perf_counter() - start
    return n / cli, n / python, n / warm


def python_oracle_loop(task: str, level: str, seeds) -> tuple[int, float]:
    import numpy as np
    import instruct2act.vima as vima
    env = vima.make(task, task_kwargs={"level": level})
    steps = 0
    start = time.perf_counter()
    for seed in seeds:
        env.seed(seed)
        obs = env.reset()
        oracle = env.task.oracle(env)
        for _ in range(env.task.oracle_max_steps):
            action = oracle.act(obs)
            if action is None:
                break
            action = {k: np.clip(v, env.action_space[k].low, env.action_space[k].high)
                      for k, v in action.items()}
            obs, reward, done, info = env.step(action)
            steps += 1
            if done:
                break
    return steps, time.perf_counter() - start


def steps(task: str, level: str, seeds) -> tuple[float, float]:
    """ms per step in C++ and through instruct2act.vima, for the same episodes."""
    from instruct2act import _core
    cpp = _core.cpp_oracle_loop(task, level, list(seeds))
    n, seconds = python_oracle_loop(task, level, seeds)
    if n != cpp["steps"]:
        raise RuntimeError(f"the loops took {n} and {cpp['steps']} steps")
    return 1e3 * cpp["seconds"] / n, 1e3 * seconds / n


def median(values):
    v = sorted(values)
    return v[len(v) // 2]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--episodes", type=int, default=300)
    parser.add_argument("--binary", default=str(ROOT / "build" / "i2a"))
    parser.add_argument("--part", choices=["all", "episodes", "steps"], default="all")
    args = parser.parse_args()
    if args.part != "steps":
        report_episodes(args)
    if args.part != "episodes":
        report_steps(args)


def report_episodes(args):
    rates = [episodes(args.episodes, args.binary) for _ in range(args.repeats)]
    for name, i in (("i2a bench --jobs 1", 0), ("run_episode loop (process)", 1),
                    ("run_episode loop (warm)", 2)):
        values = sorted(r[i] for r in rates)
        print(f"{name:30s} episodes/s {values[0]:6.1f} - {values[-1]:6.1f}")
    ratios = sorted(r[1] / r[0] for r in rates)
    print(f"{'python / cli (process)':30s} {ratios[0]:.3f} - {ratios[-1]:.3f}")


def report_steps(args):
    # the machine is shared: C++ and Python take turns on chunks of seeds, and each chunk's
    # ratio compares the two under the same load
    for task, level in (("visual_manipulation", "L1"), ("rearrange", "L1"),
                        ("sweep_without_exceeding", "L1")):
        ms = [steps(task, level, range(10 * i, 10 * i + 10)) for i in range(4 * args.repeats)]
        ratios = sorted(m[1] / m[0] for m in ms)
        print(f"step {task:24s} C++ {median(m[0] for m in ms):.2f} ms, env.step "
              f"{median(m[1] for m in ms):.2f} ms (medians); python / C++ median "
              f"{median(ratios):.3f}, range {ratios[0]:.3f}-{ratios[-1]:.3f}")


if __name__ == "__main__":
    main()
