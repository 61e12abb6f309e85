"""Records and messages equal to the command line's: run_episode's record against `i2a
episode --json` for the same arguments (timings aside), bad input raising InputError with the
CLI's error line, and prompt() against `i2a prompt`."""

import json

import pytest

import instruct2act as i2a
from conftest import ROOT, run_cli

PROGRAM = ROOT / "tests" / "programs" / "t01_keywords.py"


def without_timings(record: dict) -> dict:
    r = dict(record)
    r.pop("timings_ms")
    r["tries"] = [{k: v for k, v in t.items() if k != "ms"} for t in r["tries"]]
    return r


CASES = [
    (dict(task="visual_manipulation", seed=0), []),
    (dict(task="rotate", level="L2", seed=3, modality="text"),
     ["--level", "L2", "--modality", "text"]),
    (dict(task="rearrange", seed=1, planner="oracle"), ["--planner", "oracle"]),
    (dict(task="visual_manipulation", seed=4, program_file=str(PROGRAM), segmenter="oracle"),
     ["--program", str(PROGRAM), "--segmenter", "oracle"]),
    (dict(task="visual_manipulation", seed=2, modality="pointing", attempts=1),
     ["--modality", "pointing", "--attempts", "1"]),
]


@pytest.mark.parametrize("kwargs,flags", CASES)
def test_record_equals_the_command_lines(kwargs, flags, i2a_binary, scratch):
    out = scratch / "episode.json"
    p = run_cli(i2a_binary, "episode", "--task", kwargs["task"], "--seed", str(kwargs["seed"]),
                *flags, "--json", str(out))
    assert p.returncode == 0, p.stderr
    cli = json.loads(out.read_text())
    ours = i2a.run_episode(**kwargs)
    assert without_timings(ours) == without_timings(cli)
    assert set(ours["timings_ms"]) == set(cli["timings_ms"])


BAD = [
    (dict(task="no_such_task"), ["--task", "no_such_task"]),
    (dict(task="rotate", level="L4"), ["--task", "rotate", "--level", "L4"]),
    (dict(task="rotate", level="L9"), ["--task", "rotate", "--level", "L9"]),
    (dict(task="rotate", planner="gpt"), ["--task", "rotate", "--planner", "gpt"]),
    (dict(task="rotate", modality="smell"), ["--task", "rotate", "--modality", "smell"]),
    (dict(task="rotate", attempts=0), ["--task", "rotate", "--attempts", "0"]),
    (dict(task="rotate", program_file="/no/such.py"), ["--task", "rotate", "--program",
                                                       "/no/such.py"]),
]


@pytest.mark.parametrize("kwargs,args", BAD)
def test_bad_input_has_the_command_lines_message(kwargs, args, i2a_binary):
    p = run_cli(i2a_binary, "episode", *args)
    assert p.returncode == 2
    message = p.stderr.strip().removeprefix("error: ")
    with pytest.raises(i2a.InputError) as e:
        i2a.run_episode(**kwargs)
    assert str(e.value) == message
    assert isinstance(e.value, ValueError)


def test_prompt_is_the_command_lines(i2a_binary):
    p = run_cli(i2a_binary, "prompt", "--task", "rotate", "--seed", "3")
    assert p.returncode == 0 and i2a.prompt("rotate", seed=3) == p.stdout
