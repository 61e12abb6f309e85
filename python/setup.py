"""Builds instruct2act's extension module through the project's CMake build (the module
libraries it links are the command line's), then packages it with the pure-Python files.

The CMake build folder is $I2A_BUILD_DIR, else build/ at the repository's top (the one `make`
uses, so a built tree is reused); CMAKE_BUILD_PARALLEL_LEVEL sets its jobs.
"""

import os
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent.parent


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = Path(os.environ.get("I2A_BUILD_DIR", ROOT / "build")).resolve()
        if not (build / "CMakeCache.txt").exists():
            subprocess.check_call(["cmake", "-S", str(ROOT), "-B", str(build),
                                   "-DCMAKE_BUILD_TYPE=Release",
                                   f"-DPython3_EXECUTABLE={sys.executable}"])
        subprocess.check_call(["cmake", "--build", str(build), "--target", "i2a_python_core"])
        built = sorted((build / "python" / "instruct2act").glob("_core*.so"))
        if not built:
            raise RuntimeError(f"the CMake build made no _core*.so in {build}/python/instruct2act")
        target = Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(built[-1], target)


setup(ext_modules=[Extension("instruct2act._core", sources=[])],
      cmdclass={"build_ext": CMakeBuild})
