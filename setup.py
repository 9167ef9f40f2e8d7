"""The extension module of `pip install .`, built by CMake (metadata: pyproject.toml).

Configures the project into build-pip/ with only the Python module (no tests, programs or
benchmarks) for the interpreter running pip, and copies the module where setuptools packs it."""
import os
import pathlib
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).parent.resolve()


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = ROOT / "build-pip"
        subprocess.run(["cmake", "-S", str(ROOT), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                        f"-DPython_EXECUTABLE={sys.executable}", "-DLIBMATCH_BUILD_TESTS=OFF",
                        "-DLIBMATCH_BUILD_APPS=OFF", "-DLIBMATCH_BUILD_BENCHMARKS=OFF"], check=True)
        subprocess.run(["cmake", "--build", str(build), "--target", "_libmatch",
                        "-j", os.environ.get("JOBS", str(os.cpu_count() or 1))], check=True)
        destination = pathlib.Path(self.get_ext_fullpath(ext.name))
        destination.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(build / "python" / "libmatch" / destination.name, destination)


setup(ext_modules=[Extension("libmatch._libmatch", sources=[])], cmdclass={"build_ext": CMakeBuild})
