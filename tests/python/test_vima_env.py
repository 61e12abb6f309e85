"""instruct2act.vima's environment: VIMA's shapes and keys, arrays without copies, prompt
assets whose ids match their segmentation, depth, the spatula's tasks, seeding, and bad input
as clear exceptions."""

import numpy as np
import pytest

import instruct2act.vima as vima
from instruct2act import InputError


def make(task="visual_manipulation", **kwargs):
    return vima.make(task, **kwargs)


def test_observation_layout_and_no_copies():
    env = make(seed=3)
    obs = env.reset()
    assert set(obs) == {"rgb", "segm", "ee"} and obs["ee"] == 0
    for view in ("top", "front"):
        rgb, segm = obs["rgb"][view], obs["segm"][view]
        assert rgb.shape == (3, 128, 256) and rgb.dtype == np.uint8
        assert segm.shape == (128, 256) and segm.dtype == np.uint8
        # views over the renderer's buffers: no pixel was copied, and none may be written
        assert rgb.base is not None and not rgb.flags.writeable
        assert rgb.strides == (1, 256 * 3, 3)
    # the same state answers with the same buffers
    again = env.step()[0]
    assert np.shares_memory(again["rgb"]["top"], obs["rgb"]["top"])
    # the segmentation's ids are the objects of meta_info
    ids = set(np.unique(obs["segm"]["top"])) - {0}
    assert ids == set(env.meta_info["obj_id_to_info"])


def test_prompt_assets_as_vima_gives_them():
    env = make("scene_understanding", seed=1)
    env.reset()
    prompt, assets = env.get_prompt_and_assets()
    assert prompt == env.prompt and assets is env.prompt_assets
    for name in ("scene", "dragged_obj", "base_obj"):
        if "{" + name + "}" not in prompt:
            continue
        asset = assets[name]
        assert set(asset) == {"rgb", "segm", "placeholder_type"}
        assert set(asset["rgb"]) == {"top", "front"}
        assert set(asset["segm"]) == {"top", "front", "obj_info"}
        infos = asset["segm"]["obj_info"]
        if asset["placeholder_type"] == "object":
            infos = [infos]
        else:
            assert asset["placeholder_type"] == "scene" and isinstance(infos, list)
        for info in infos:
            assert set(info) == {"obj_id", "obj_name", "obj_color"}
            assert (asset["segm"]["top"] == info["obj_id"]).any(), (name, info)
    assert assets["scene"]["placeholder_type"] == "scene"


def test_meta_info_keys():
    env = make(seed=0)
    env.reset()
    m = env.meta_info
    for key in ("end_effector_type", "n_objects", "difficulty", "views", "modalities", "seed",
                "action_bounds", "obj_id_to_info"):
        assert key in m
    assert m["end_effector_type"] == "suction" and m["views"] == ["front", "top"]
    np.testing.assert_array_equal(m["action_bounds"]["low"], [0.25, -0.5])
    assert m["n_objects"] == len(m["obj_id_to_info"])
    info = next(iter(m["obj_id_to_info"].values()))
    assert {"obj_name", "texture_name"} <= set(info)


def test_depth_modality():
    env = make(modalities=["rgb", "depth", "segm"], seed=2)
    obs = env.reset()
    assert env.observation_space.contains(obs)
    top = obs["depth"]["top"]
    assert top.shape == (1, 128, 256) and top.dtype == np.float32
    near, far = vima.DEPTH_RANGE
    metres = near + top[0] * (far - near)
    table = metres[obs["segm"]["top"] == 0]
    objects = metres[obs["segm"]["top"] > 0]
    # the top camera is 1 km above the table; objects stand up from it
    assert abs(np.median(table) - 1000.0) < 1e-3
    assert objects.min() < 1000.0 - 0.01 and objects.max() <= 1000.0 + 1e-3


def test_spatula_tasks():
    for task in ("sweep_without_exceeding", "sweep_without_touching"):
        env = make(task, seed=0)
        obs = env.reset()
        assert obs["ee"] == 1 and env.meta_info["end_effector_type"] == "spatula"


def test_seeds_are_deterministic():
    a, b = make(seed=11), make(seed=11)
    oa, ob = a.reset(), b.reset()
    np.testing.assert_array_equal(oa["rgb"]["top"], ob["rgb"]["top"])
    # the next reset is another episode; seeding again replays the first
    second = a.reset()
    assert a.meta_info["seed"] != 11
    a.seed(11)
    np.testing.assert_array_equal(a.reset()["rgb"]["top"], oa["rgb"]["top"])
    assert not np.array_equal(second["segm"]["top"], oa["segm"]["top"]) or \
        not np.array_equal(second["rgb"]["top"], oa["rgb"]["top"])


def test_flags_without_a_window_warn():
    with pytest.warns(UserWarning, match="no window"):
        env = make(display_debug_window=True)
    with pytest.warns(UserWarning, match="no robot arm"):
        make(hide_arm_rgb=False)
    env.reset()
    assert env.render().shape == (128, 256, 3)


def good_action(env, obs):
    return env.task.oracle(env).act(obs)


def test_bad_input_raises_clear_errors():
    with pytest.raises(InputError, match="unknown task 'no_such_task'"):
        make("no_such_task")
    with pytest.raises(InputError, match="rotate"):
        make("rotate", task_kwargs={"level": "L4"})
    with pytest.raises(InputError, match="not one of PARTITION_TO_SPECS"):
        make("rotate", task_kwargs={"possible_dragged_obj": ["heart"]})
    with pytest.raises(InputError, match="Unsupported modalities"):
        make(modalities=["rgb", "sound"])
    env = make(seed=0)
    with pytest.raises(InputError, match="reset"):
        env.step(None)
    obs = env.reset()
    action = good_action(env, obs)
    wrong_shape = dict(action, pose0_position=np.zeros(3, np.float32))
    with pytest.raises(InputError, match=r"pose0_position.*shape \(3,\)"):
        env.step(wrong_shape)
    wrong_dtype = dict(action, pose1_rotation=action["pose1_rotation"].astype(np.float64))
    with pytest.raises(InputError, match="pose1_rotation.*float64"):
        env.step(wrong_dtype)
    outside = dict(action, pose1_position=np.array([0.9, 0.0], np.float32))
    with pytest.raises(InputError, match="pose1_position.*outside the bounds"):
        env.step(outside)
    with pytest.raises(InputError, match="keys"):
        env.step({"pose0_position": action["pose0_position"]})
    # nothing ran: the episode still takes the good action
    obs, reward, done, info = env.step(action)
    assert done and info["success"] and info["failure"] is False
    assert info["failure_reason"] is None and info["prompt"] == env.prompt
    with pytest.raises(InputError, match="episode is over"):
        env.step(action)
