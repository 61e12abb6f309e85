"""The oracle over every task and level at five seeds, through VIMA's interface and as VIMA's
oracle script drives it: env.task.oracle(env).act(obs), actions clipped to env.action_space."""

import numpy as np

import instruct2act
import instruct2act.vima as vima

SEEDS = range(5)


def oracle_episode(env, seed: int) -> dict:
    env.seed(seed)
    obs = env.reset()
    oracle = env.task.oracle(env)
    info = {"success": False, "failure": False, "failure_reason": "the oracle took no action"}
    for _ in range(env.task.oracle_max_steps):
        action = oracle.act(obs)
        if action is None:
            break
        action = {k: np.clip(v, env.action_space[k].low, env.action_space[k].high)
                  for k, v in action.items()}
        obs, reward, done, info = env.step(action=action, skip_oracle=False)
        assert env.observation_space.contains(obs)
        if done:
            break
    return info


def test_oracle_succeeds_on_every_task_and_level():
    results = {}
    for task in instruct2act.tasks():
        for level in task["levels"]:
            env = vima.make(task["name"], task_kwargs={"level": level},
                            modalities=["rgb", "segm"])
            for seed in SEEDS:
                results[(task["name"], level, seed)] = oracle_episode(env, seed)
            env.close()
    failed = {k: v["failure_reason"] for k, v in results.items() if not v["success"]}
    rate = 100.0 * (len(results) - len(failed)) / len(results)
    print(f"oracle: {len(results) - len(failed)} / {len(results)} episodes ({rate:.1f}%)")
    assert len(results) >= 5 * 17
    assert rate >= 99.0, failed
