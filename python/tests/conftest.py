"""Shared by the Python tests: where the sources and the `sinew` program are, and running it.

ctest (python/CMakeLists.txt) sets PYTHONPATH to the built module, SINEW_CLI to the `sinew`
program of the same build and SINEW_SOURCE_DIR to the checkout; by hand:
    PYTHONPATH=build/dev/python python3 -m pytest python/tests
"""

import json
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("SINEW_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
CLI = os.environ.get("SINEW_CLI", str(SOURCE_DIR / "build" / "dev" / "apps" / "sinew" / "sinew"))


def asset_path(*parts):
    return str(SOURCE_DIR.joinpath("assets", *parts))


def run_cli(*args, check=True):
    """Runs `sinew ARGS...`; returns the CompletedProcess (text)."""
    result = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, timeout=300)
    if check and result.returncode != 0:
        raise AssertionError(f"sinew {' '.join(map(str, args))} failed: {result.stderr}")
    return result


def cli_json(*args):
    return json.loads(run_cli(*args).stdout)


@pytest.fixture(scope="session")
def sinew_module():
    import sinew

    return sinew
