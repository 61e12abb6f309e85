"""Shared fixtures of the Python tests: the package from build/python (PYTHONPATH), the i2a
binary beside it, and a scratch folder under the build tree."""

import os
import subprocess
import tempfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

try:
    import instruct2act  # noqa: F401
except ImportError as e:  # the package is built by `make python`
    raise RuntimeError(f"cannot import instruct2act ({e}): run `make python` and set "
                       "PYTHONPATH=build/python") from e


@pytest.fixture(scope="session")
def i2a_binary() -> str:
    path = os.environ.get("I2A_BINARY", str(ROOT / "build" / "i2a"))
    if not os.access(path, os.X_OK):
        raise RuntimeError(f"no i2a binary at {path}: build it or set I2A_BINARY")
    return path


@pytest.fixture
def scratch(tmp_path_factory) -> Path:
    base = os.environ.get("TEST_TMPDIR")
    if base:
        return Path(tempfile.mkdtemp(dir=base))
    return tmp_path_factory.mktemp("i2a")


def run_cli(binary: str, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run([binary, *args], capture_output=True, text=True, cwd=ROOT)
