"""Tandem from Python: teach a task from a demonstration, generate its C++, run the
controller in-process, simulate the paper's scenarios and run the passivity campaign.

The names here wrap the project's C++ libraries (the native module ``tandem._tandem``);
nothing is computed twice. Errors raise Python exceptions with the C++ message (file,
line, key): ``TaskFileError``, ``ScenarioError`` and ``ParameterError`` are ValueErrors.
"""

from ._tandem import (  # noqa: F401
    Command,
    Controller,
    ParameterError,
    Recording,
    ScenarioError,
    Task,
    TaskFileError,
    lasa_folder,
    lasa_shapes,
    read_demonstration,
    read_lasa,
    read_recording,
    source_dir,
    status_flags,
)
from . import lasa, sim, verification  # noqa: F401

__all__ = [
    "Command",
    "Controller",
    "ParameterError",
    "Recording",
    "ScenarioError",
    "Task",
    "TaskFileError",
    "lasa",
    "lasa_folder",
    "lasa_shapes",
    "read_demonstration",
    "read_lasa",
    "read_recording",
    "sim",
    "source_dir",
    "status_flags",
    "verification",
]
