"""`pip install --no-build-isolation ./python` into a virtual environment made with
--system-site-packages, offline (--no-index): the package imports from the environment, outside
the source tree, and runs an episode."""

import os
import subprocess
import sys

from conftest import ROOT


def test_pip_install_into_a_venv(scratch):
    venv = scratch / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)],
                   check=True)
    python = venv / "bin" / "python"
    env = dict(os.environ)
    env.pop("PYTHONPATH", None)  # what is imported must come from the environment
    env.setdefault("I2A_BUILD_DIR", str(ROOT / "build"))
    p = subprocess.run([str(python), "-m", "pip", "install", "--no-build-isolation", "--no-index",
                        "--quiet", str(ROOT / "python")], env=env, capture_output=True, text=True)
    assert p.returncode == 0, p.stdout + p.stderr
    check = ("import instruct2act, instruct2act.vima as vima\n"
             "env = vima.make('rotate', seed=1)\n"
             "obs = env.reset()\n"
             "print(instruct2act.__file__, env.prompt, obs['rgb']['top'].shape)\n")
    p = subprocess.run([str(python), "-c", check], env=env, cwd=scratch, capture_output=True,
                       text=True)
    assert p.returncode == 0, p.stderr
    where, _, rest = p.stdout.partition(" ")
    assert where.startswith(str(venv)) and rest.strip().endswith("(3, 128, 256)")
