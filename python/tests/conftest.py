"""What the tests share: the repository, the build whose tools are the oracles, and the
firmware image. The tools are the project's command-line programs, run as a user runs them."""

import os
import subprocess

import pytest

import tandem

SOURCE = tandem.source_dir
BUILD = os.environ.get("TANDEM_BUILD_DIR", os.path.join(SOURCE, "build", "host-release"))
IMAGE = os.environ.get("TANDEM_FIRMWARE_IMAGE",
                       os.path.join(SOURCE, "build", "firmware", "firmware", "tandem-firmware.elf"))

TOOLS = {
    "tandem-codegen": "codegen/tandem-codegen",
    "tandem-sim": "sim/tandem-sim",
    "tandem-verify": "verification/tandem-verify",
    "tandem-record": "sim/tandem-record",
    "tandem-replay": "firmware/host/tandem-replay",
}


def tool(name):
    path = os.path.join(BUILD, TOOLS[name])
    assert os.path.exists(path), "%s is not built (%s)" % (name, path)
    return path


def run(*args, **kwargs):
    """Runs a command; fails the test with its output unless it exits 0."""
    p = subprocess.run([str(a) for a in args], capture_output=True, text=True, **kwargs)
    assert p.returncode == 0, "%s exited %d:\n%s\n%s" % (args[0], p.returncode, p.stdout, p.stderr)
    return p


def source(*parts):
    return os.path.join(SOURCE, *parts)


@pytest.fixture(scope="session")
def button_task():
    return source("model", "tasks", "button_press", "task.yaml")
