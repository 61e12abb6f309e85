#!/usr/bin/python3
"""Compares how two builds of i2a read instructions, byte for byte.

Runs `i2a read --json TEXT` (and `--clicks N` for the instructions that point) with each binary
over the project's instructions: the string literals of the offline writer's end-to-end tests
(their <<slots>> filled in), the held-out paraphrases, the in-context examples' instructions and
VIMA's own sentences of every task (from `i2a prompt`), and prints every instruction whose
output, error or exit status differs.

  tests/reader/compare_readings.py OLD_I2A NEW_I2A   # exit 1 when any reading differs
"""
import concurrent.futures
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SLOTS = {"angle": "45", "dragged_obj": "red heart", "base_obj": "blue bowl"}
POINTING = re.compile(r"\b(this|that|these|those|here|there|it)\b", re.IGNORECASE)


def fill(text):
  return re.sub(r"<<(\w+)>>", lambda m: SLOTS.get(m.group(1), "red"), text)


def test_literals():
  source = (ROOT / "src/i2a/agent/offline_writer_test.cc").read_text()
  for literal in re.findall(r'"((?:[^"\\]|\\.)*)"', source):
    if " " in literal.strip() and not literal.startswith("planner"):
      yield fill(literal.replace('\\"', '"'))


def heldout():
  for line in (ROOT / "tests/reader/heldout.tsv").read_text().splitlines():
    if line and not line.startswith("#"):
      yield fill(line.split("\t")[5])


def prompt_instructions(i2a):
  tasks = [l.split()[1] for l in subprocess.run([i2a, "tasks"], capture_output=True,
                                                text=True).stdout.splitlines() if l.strip()]
  for task in tasks:
    for modality in ("multi", "text", "pointing"):
      for seed in range(3):
        out = subprocess.run([i2a, "prompt", "--task", task, "--modality", modality, "--level",
                              "L4" if task in ("novel_adj_and_noun", "follow_motion",
                                               "sweep_without_touching", "same_texture")
                              else "L1", "--seed", str(seed), "--prompt-examples", "all"],
                             capture_output=True, text=True).stdout
        for line in out.splitlines():
          for marker in ("# Instruction: ", "Instruction: "):
            if line.startswith(marker):
              yield line[len(marker):]


def cases(i2a):
  seen, out = set(), []
  for text in [*test_literals(), *heldout(), *prompt_instructions(i2a)]:
    for clicks in ([0, 1, 2, 3] if POINTING.search(text) else [0]):
      if (text, clicks) not in seen:
        seen.add((text, clicks))
        out.append((text, clicks))
  return out


def read(i2a, case):
  text, clicks = case
  r = subprocess.run([i2a, "read", "--json", "--clicks", str(clicks), "--", text],
                     capture_output=True)
  return r.stdout + b"\n--stderr--\n" + r.stderr + b"\n--rc " + str(r.returncode).encode()


def main():
  old, new = sys.argv[1], sys.argv[2]
  all_cases = cases(old)
  with concurrent.futures.ThreadPoolExecutor(2) as pool:
    before = list(pool.map(lambda c: read(old, c), all_cases))
    after = list(pool.map(lambda c: read(new, c), all_cases))
  differ = [c for c, a, b in zip(all_cases, before, after) if a != b]
  for text, clicks in differ:
    print(f"differs: --clicks {clicks} {text!r}")
  read_ok = sum(b.endswith(b"--rc 0") for b in before)
  print(f"{len(all_cases)} readings ({len(set(t for t, _ in all_cases))} instructions, "
        f"{read_ok} read, {len(all_cases) - read_ok} refused): {len(differ)} differ")
  return 1 if differ else 0


if __name__ == "__main__":
  sys.exit(main())
