"""What Python adds to instruct2act's costs, measured (a benchmark, not a test).

1. Episodes: 300 episodes (visual_manipulation L1, seeds 0-299, the offline writer) through
   instruct2act.run_episode in one process, against `i2a bench` with the same grid and
   --jobs 1. Both are timed as whole processes (start, the texture catalogue, every episode),
   in wall and in CPU time (user + system), and the Python loop is also timed warm (after one
   episode) in this process.
2. Steps: the oracle's episodes through instruct2act.vima (reset, oracle.act, actions clipped
   with numpy, env.step with VIMA's checks, observations as numpy arrays) against the same
   episodes in C++ (_core.cpp_oracle_loop: sample, prompt images, the oracle's action, the step,
   both views observed); time per step, episode set-up included, in wall and in the thread's
   CPU time (the renderer draws on the calling thread). On a shared machine the CPU times
   are the steadier measure.

    PYTHONPATH=build/python /usr/bin/python3 python/benchmarks/bench_python.py [--repeats 3]
        [--part all|episodes|steps]
"""

import argparse
import os
import resource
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


def timed(cmd, env=None) -> tuple[float, float]:
    """The wall and CPU (user + system) seconds of a child process."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, env=env)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def episodes(n: int, binary: str) -> dict:
    """Episodes per second of wall and of CPU time: the CLI's bench, the Python loop as a
    process, the Python loop warm in this process."""
    env = dict(os.environ, PYTHONPATH=str(ROOT / "build" / "python"))
    with tempfile.TemporaryDirectory() as out:
        cli = timed([binary, "bench", "--tasks", "visual_manipulation", "--levels", "L1",
                     "--seeds", f"0-{n - 1}", "--jobs", "1", "--out", out])
    python = timed([sys.executable, "-c", EPISODE_LOOP.format(n=n)], env=env)
    import instruct2act as i2a
    i2a.run_episode("visual_manipulation", seed=0)
    start, cpu = time.perf_counter(), time.process_time()
    for seed in range(n):
        i2a.run_episode("visual_manipulation", seed=seed)
    warm = (time.perf_counter() - start, time.process_time() - cpu)
    return {name: (n / t[0], n / t[1]) for name, t in
            (("cli", cli), ("python", python), ("warm", warm))}


def python_oracle_loop(task: str, level: str, seeds) -> tuple[int, float, float]:
    import numpy as np
    import instruct2act.vima as vima
    env = vima.make(task, task_kwargs={"level": level})
    steps = 0
    start, cpu = time.perf_counter(), time.thread_time()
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
    return steps, time.perf_counter() - start, time.thread_time() - cpu


def steps(task: str, level: str, seeds, python_first: bool) -> dict:
    """ms per step (wall, and the thread's CPU time) in C++ and through instruct2act.vima, for
    the same episodes."""
    from instruct2act import _core
    if python_first:
        n, wall, cpu = python_oracle_loop(task, level, seeds)
    c = _core.cpp_oracle_loop(task, level, list(seeds))
    if not python_first:
        n, wall, cpu = python_oracle_loop(task, level, seeds)
    if n != c["steps"]:
        raise RuntimeError(f"the loops took {n} and {c['steps']} steps")
    return {"wall": (1e3 * c["seconds"] / n, 1e3 * wall / n),
            "cpu": (1e3 * c["cpu_seconds"] / n, 1e3 * cpu / n)}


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
    runs = [episodes(args.episodes, args.binary) for _ in range(args.repeats)]
    for clock, i in (("wall", 0), ("CPU", 1)):
        for name, label in (("cli", "i2a bench --jobs 1"), ("python", "run_episode (process)"),
                            ("warm", "run_episode (warm)")):
            v = sorted(r[name][i] for r in runs)
            print(f"{label:24s} episodes per {clock} second {v[0]:6.1f} - {v[-1]:6.1f}")
        ratios = sorted(r["python"][i] / r["cli"][i] for r in runs)
        print(f"{'python / cli':24s} ({clock}, process) {ratios[0]:.3f} - {ratios[-1]:.3f}")


def report_steps(args):
    # the machine is shared: C++ and Python take turns on chunks of seeds, and each chunk's
    # ratio compares the two under the same load
    for task, level in (("visual_manipulation", "L1"), ("rearrange", "L1"),
                        ("sweep_without_exceeding", "L1")):
        steps(task, level, range(1000, 1002), True)  # the process's one-time costs
        ms = [steps(task, level, range(10 * i, 10 * i + 10), i % 2 == 1)
              for i in range(4 * args.repeats)]
        for clock in ("wall", "cpu"):
            ratios = sorted(m[clock][1] / m[clock][0] for m in ms)
            print(f"step {task:24s} {clock:4s} C++ {median(m[clock][0] for m in ms):7.2f} ms, "
                  f"env.step {median(m[clock][1] for m in ms):7.2f} ms (medians); python / C++ "
                  f"median {median(ratios):.3f}, range {ratios[0]:.3f}-{ratios[-1]:.3f}")


if __name__ == "__main__":
    main()
