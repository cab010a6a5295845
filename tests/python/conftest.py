# The lksim package under test is build/python (PYTHONPATH, set by ctest);
# LKSIM_BINARY is the CLI it is compared with.
import os
import subprocess

import pytest

SOURCE_DIR = os.environ.get("LKSIM_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BINARY = os.environ.get("LKSIM_BINARY", os.path.join(SOURCE_DIR, "build", "bin", "lksim"))


@pytest.fixture
def cli():
    def call(*args, check=True):
        p = subprocess.run([BINARY, *map(str, args)], capture_output=True, text=True)
        if check and p.returncode != 0:
            raise AssertionError("lksim %s failed (%d): %s" % (" ".join(map(str, args)), p.returncode, p.stderr))
        return p
    return call


@pytest.fixture
def source_dir():
    return SOURCE_DIR
