"""pip's build of the Python package (pyproject.toml): CMake builds footing._footing for the
interpreter running pip, in build/pip/; FOOTING_CMAKE_ARGS adds configure options (for example
-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)."""

import glob
import os
import shlex
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = os.path.join(ROOT, "build", "pip")
        configure = ["cmake", "-S", ROOT, "-B", build, "-DCMAKE_BUILD_TYPE=Release",
                     f"-DFOOTING_PYTHON={sys.executable}", "-DFOOTING_BUILD_PYTHON=ON",
                     "-DFOOTING_BUILD_TESTS=OFF", "-DFOOTING_INSTALL=OFF"]
        if shutil.which("ninja"):
            configure += ["-G", "Ninja"]
        configure += shlex.split(os.environ.get("FOOTING_CMAKE_ARGS", ""))
        subprocess.check_call(configure)
        subprocess.check_call(["cmake", "--build", build, "--target", "footing_python",
                               "--parallel", str(os.cpu_count() or 1)])
        built = glob.glob(os.path.join(build, "python", "footing", "_footing*.so"))
        if len(built) != 1:
            raise RuntimeError(f"footing: expected one built module in {build}, found {built}")
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(built[0], target)


setup(ext_modules=[Extension("footing._footing", sources=[])], cmdclass={"build_ext": CMakeBuild})
