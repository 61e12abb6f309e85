"""instruct2act's loop from Python: a Python writer that is told the exact error and succeeds
on its second answer, its faults as Python exceptions, and the thin layers (read, perceive,
bench)."""

import numpy as np
import pytest

import instruct2act as i2a
import instruct2act.vima as vima


def test_python_writer_gets_the_exact_error_and_succeeds_on_attempt_2():
    good = i2a.run_episode("visual_manipulation", seed=0)["program"]
    broken = "def main() -> dict:\n    obs = GetObsImage()\n    return Undefined(obs)\n"
    calls = []

    def writer(messages, last_error):
        calls.append((list(messages), last_error))
        return broken if len(calls) == 1 else "```python\n" + good + "```"

    r = i2a.run_episode("visual_manipulation", seed=0, writer=writer)
    assert r["success"] and r["attempts"] == 2 and r["planner"] == "python"
    error = r["tries"][0]["error"]
    assert "NameError" in error and "Undefined" in error
    first, second = calls
    assert first[1] is None and first[0][0]["role"] == "user"
    assert second[1] == error
    assert [m["role"] for m in second[0]] == ["user", "assistant", "user"]
    assert error in second[0][2]["content"]
    assert r["tries"][1]["error"] is None and r["program"] == good


def test_writer_faults_are_python_exceptions():
    def raises(messages, last_error):
        raise KeyError("the model is not loaded")

    with pytest.raises(KeyError, match="not loaded"):
        i2a.run_episode("rotate", writer=raises)
    with pytest.raises(TypeError, match="return its answer as a str"):
        i2a.run_episode("rotate", writer=lambda m, e: 42)
    with pytest.raises(i2a.InputError, match="not both"):
        i2a.run_episode("rotate", writer=raises, program="def main():\n    pass\n")
    with pytest.raises(i2a.InputError, match="not both"):
        i2a.run_episode("rotate", writer=raises, planner="oracle")
    with pytest.raises(TypeError, match="callable"):
        i2a.run_episode("rotate", writer="not a function")
    # an answer without code is the model's fault: the episode records it, as for a chat model
    r = i2a.run_episode("rotate", writer=lambda m, e: "I would rather not.")
    assert not r["success"] and "holds no code" in r["failure"]


def test_unknown_option_names_the_accepted_ones():
    with pytest.raises(i2a.InputError, match="unknown option 'atempts'.*attempts"):
        i2a.run_episode("rotate", atempts=2)
    with pytest.raises(i2a.InputError, match="scale"):
        i2a.run_episode("rotate", scale=9)


def test_retriever_vocabulary_is_the_command_lines():
    with pytest.raises(i2a.InputError,
                       match="unknown retriever vocabulary 'L3'; accepted: all, l1l2"):
        i2a.run_episode("rotate", retriever_vocabulary="L3")
    all_words = i2a.run_episode("rotate", seed=1)
    trained = i2a.run_episode("rotate", seed=1, retriever_vocabulary="l1l2")
    assert trained["success"] == all_words["success"]
    assert trained["actions"] == all_words["actions"]


def test_read():
    r = i2a.read("Spin the red letter A 0.5 radians.")
    assert r["family"] == "rotate" and r["angle"]["radians"]
    assert r["objects"]["dragged_obj"] == {"kind": "text", "text": "the red letter a",
                                           "click": 0}
    with pytest.raises(i2a.InputError, match="cannot read"):
        i2a.read("")


def test_perceive_an_observation():
    env = vima.make("visual_manipulation", seed=0)
    obs = env.reset()
    assets = env.prompt_assets
    top = obs["rgb"]["top"]
    dragged = env.prompt_assets["dragged_obj"]["rgb"]["top"]
    out = i2a.perceive(top, queries=[dragged, "bowl"])
    n = len(env.meta_info["obj_id_to_info"])
    assert len(out["masks"]) == len(out["crops"]) == len(out["boxes"]) == n
    assert all(m.shape == (128, 256) for m in out["masks"])
    # the image query's best crop is the dragged object
    best = int(np.argmax(out["scores"][0]))
    ids, counts = np.unique(obs["segm"]["top"][out["masks"][best] > 0], return_counts=True)
    picked = int(ids[np.argmax(counts)])
    info = assets["dragged_obj"]["segm"]["obj_info"]
    truth = env.meta_info["obj_id_to_info"][picked]
    assert (truth["obj_name"], truth["texture_name"]) == (info["obj_name"], info["obj_color"])
    with pytest.raises(i2a.InputError, match=r"\(H, W, 3\) uint8"):
        i2a.perceive(np.zeros((4, 4), np.uint8))


def test_bench(scratch):
    summary = i2a.bench(tasks="rotate", levels="L1", seeds="0-2", planner="oracle",
                        out=str(scratch / "bench"))
    assert summary["episodes"] == 3 and summary["by_task"]["rotate"]["L1"]["n"] == 3
    lines = (scratch / "bench" / "results.jsonl").read_text().splitlines()
    assert len(lines) == 3
    with pytest.raises(i2a.InputError, match="episodes=N or seeds"):
        i2a.bench(tasks="rotate", out=str(scratch / "b2"))
