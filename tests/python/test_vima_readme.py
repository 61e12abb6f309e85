"""VIMA-Bench's README snippets and its oracle script's loop, run as written there: the only
change is that `vima_bench` is instruct2act.vima (the import line a user changes)."""

import sys
import textwrap

import numpy as np
import pytest

import instruct2act.vima as vima


@pytest.fixture(autouse=True)
def vima_bench_is_ours(monkeypatch):
    monkeypatch.setitem(sys.modules, "vima_bench", vima)


def run(snippet: str, **names) -> dict:
    scope = dict(names)
    exec(textwrap.dedent(snippet), scope)
    return scope


def test_getting_started():
    s = run("""
        from vima_bench import make

        env = make(task_name="visual_manipulation")

        obs = env.reset()
        prompt, prompt_assets = env.prompt, env.prompt_assets
        """)
    assert s["prompt"] == "Put the {dragged_obj} into the {base_obj}."
    assert set(s["prompt_assets"]) == {"dragged_obj", "base_obj"}
    assert s["obs"]["rgb"]["top"].shape == (3, 128, 256)


def test_all_partitions(capsys):
    run("""
        from vima_bench import ALL_PARTITIONS
        print(ALL_PARTITIONS)
        """)
    assert capsys.readouterr().out.strip() == (
        "['placement_generalization', 'combinatorial_generalization', "
        "'novel_object_generalization', 'novel_task_generalization']")


def test_every_partition_and_task_makes_its_level():
    for partition, level in vima.PARTITION_LEVELS.items():
        for task in vima.PARTITION_TO_SPECS["test"][partition]:
            s = run("""
                from vima_bench import make, PARTITION_TO_SPECS

                env = make(task, task_kwargs=PARTITION_TO_SPECS["test"][partition][task])
                """, task=task, partition=partition)
            assert s["env"].task.level == level, (task, partition)


def test_benchmarking_environment_and_spaces():
    s = run("""
        env = make(
            task_name,
            modalities=["rgb", "segm"],
            task_kwargs=PARTITION_TO_SPECS["test"][partition][task_name] or {},
            seed=seed
        )
        """, make=vima.make, PARTITION_TO_SPECS=vima.PARTITION_TO_SPECS, task_name="rotate",
             partition="novel_object_generalization", seed=7)
    env = s["env"]
    obs_space, act_space = env.observation_space, env.action_space
    for view in ("front", "top"):
        assert obs_space["rgb"][view] == vima.Box(0, 255, shape=(3, 128, 256), dtype=np.uint8)
        assert obs_space["segm"][view] == vima.Box(0, 255, shape=(128, 256), dtype=np.uint8)
    assert obs_space["ee"] == vima.Discrete(2)
    position = vima.Box(low=[0.25, -0.5], high=[0.75, 0.50], shape=(2,), dtype=np.float32)
    rotation = vima.Box(low=-1, high=1, shape=(4,), dtype=np.float32)
    assert act_space["pose0_position"] == position and act_space["pose1_position"] == position
    assert act_space["pose0_rotation"] == rotation and act_space["pose1_rotation"] == rotation
    obs = env.reset()
    assert env.meta_info["seed"] == 7 and env.global_seed == (7, 7)
    assert env.observation_space.contains(obs)


def test_oracle_script_loop():
    """scripts/oracle/run.py's loop body, for three seeds of its default task."""
    s = run("""
        import numpy as np
        import vima_bench

        kwargs = dict(task_name="visual_manipulation", task_kwargs=None,
                      modalities=["rgb", "segm"], seed=42, debug=False,
                      display_debug_window=False, render_prompt=False, hide_arm_rgb=True)
        seed = kwargs["seed"]

        env = vima_bench.make(**kwargs)
        task = env.task
        oracle_fn = task.oracle(env)

        successes = []
        for _ in range(3):
            env.seed(seed)

            obs = env.reset()
            env.render()
            prompt, prompt_assets = env.get_prompt_and_assets()
            print(prompt)
            for _ in range(task.oracle_max_steps):
                oracle_action = oracle_fn.act(obs)
                # clamp action to valid range
                oracle_action = {
                    k: np.clip(v, env.action_space[k].low, env.action_space[k].high)
                    for k, v in oracle_action.items()
                }
                obs, reward, done, info = env.step(action=oracle_action, skip_oracle=False)
                if done:
                    break
            successes.append(info["success"])
            seed += 1
        """)
    assert s["successes"] == [True, True, True]
