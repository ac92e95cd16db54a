"""Tasks from Python against the task files and tandem-codegen: every documented key
reachable, the same validation, and the same generated C++ as the same task file."""

import os
import re

import numpy as np
import pytest
import yaml

import tandem
from conftest import run, source, tool

SECTIONS = ("motion", "arbitrator", "impedance", "tank", "reference")


def documented_keys():
    """The parameter keys model/README.md's task-key table names (its own reading)."""
    text = open(source("model", "README.md")).read()
    keys = set(re.findall(r"`((?:%s)\.[a-z_0-9]+)`" % "|".join(SECTIONS), text))
    return keys | {"dt"}


def test_every_documented_key_is_reachable_and_no_other(button_task):
    task = tandem.Task(button_task)
    assert set(task.keys()) == documented_keys()
    for key in task.keys():
        task[key] = task[key]  # each value its table accepts back
    assert key in task and "tank.nothing" not in task


def test_values_are_those_of_the_file(button_task):
    task = tandem.Task(button_task)
    text = yaml.safe_load(open(button_task))
    for section in SECTIONS:
        for key, value in (text.get(section) or {}).items():
            got = task[section + "." + key]
            if isinstance(got, np.ndarray):  # a vector's key; one number in the file sets every entry
                np.testing.assert_array_equal(got, np.broadcast_to(value, got.shape))
            else:
                assert got == value, section + "." + key


@pytest.mark.parametrize("key, value, message", [
    ("tank.psi_low", -1.0, r"tank\.psi_low: found '-1\.0', allowed: must be finite and > 0"),
    ("tank.psi_initial", 1e6, r"tank\.psi_initial: found '1000000\.0', allowed: must be in \[psi_low, psi_high\]"),
    ("motion.lambda_linear", [1.0, 2.0], r"motion\.lambda_linear: found .*allowed: a list of 3 finite numbers"),
    ("motion.v_th", float("nan"), r"motion\.v_th: found 'nan', allowed: a finite number"),
    ("tank.port", "nowhere", r"tank\.port: found 'nowhere', allowed: 'physical' or 'error'"),
    ("dt", 1.0, r"dt: found '1\.0'"),
])
def test_a_refused_value_names_the_key_and_changes_nothing(button_task, key, value, message):
    task = tandem.Task(button_task)
    before = task.parameters()
    with pytest.raises(tandem.ParameterError, match=message):
        task[key] = value
    after = task.parameters()
    assert before.keys() == after.keys()
    for k in before:
        np.testing.assert_array_equal(before[k], after[k])
    assert task.changed == []


def test_an_unknown_key_is_a_key_error(button_task):
    with pytest.raises(KeyError, match="tank.psi_lo: no such parameter"):
        tandem.Task(button_task)["tank.psi_lo"] = 1.0


def body(text):
    """A generated file without its banner (the file names and the inputs' SHA-256)."""
    lines = text.splitlines(keepends=True)
    while lines and lines[0].startswith("//"):
        lines.pop(0)
    return "".join(lines)


def test_parameters_set_in_python_generate_what_the_same_task_file_generates(button_task, tmp_path):
    changes = {"tank.psi_initial": 15.0, "motion.lambda_linear": [3.0, 3.0, 2.5], "arbitrator.g_plus": 0.03,
               "tank.port": "error"}
    task = tandem.Task(button_task)
    for key, value in changes.items():
        task[key] = value
    task.place(start=[0.45, 0.05, 0.30], goal=[0.45, 0.05, 0.12])
    generated = task.generate("button_press")
    assert "Changed in Python (tandem.Task) after reading: tank.psi_initial" in generated["header"]

    text = yaml.safe_load(open(button_task))
    text["demonstration"] = task.demonstration_path
    for key, value in changes.items():
        section, name = key.split(".")
        text.setdefault(section, {})[name] = value
    text["placement"] = {"start": [0.45, 0.05, 0.30], "goal": [0.45, 0.05, 0.12]}
    edited = tmp_path / "task.yaml"
    edited.write_text(yaml.safe_dump(text))
    out = tmp_path / "generated"
    out.mkdir()
    run(tool("tandem-codegen"), "--task", edited, "--name", "button_press", "--out", out)
    for suffix, key in (("hpp", "header"), ("cpp", "source")):
        by_file = (out / ("button_press_task." + suffix)).read_text()
        assert body(generated[key]) == body(by_file)
    # And the files written from Python are the ones returned.
    written = task.write_generated("button_press", str(tmp_path))
    assert open(written[0]).read() == generated["header"]


def test_an_unchanged_task_generates_tandem_codegens_files_byte_for_byte(button_task, tmp_path):
    run(tool("tandem-codegen"), "--task", button_task, "--name", "button_press", "--out", tmp_path)
    generated = tandem.Task(button_task).generate("button_press")
    assert generated["header"] == (tmp_path / "button_press_task.hpp").read_text()
    assert generated["source"] == (tmp_path / "button_press_task.cpp").read_text()


def test_an_absurd_demonstration_raises_the_codegens_message(tmp_path):
    absurd = source("tests", "codegen", "absurd_task.yaml")
    p = __import__("subprocess").run([tool("tandem-codegen"), "--task", absurd, "--name", "absurd", "--out",
                                      str(tmp_path)], capture_output=True, text=True)
    assert p.returncode != 0
    with pytest.raises(RuntimeError) as e:  # the CSV reader's error, as the C++ throws it
        tandem.Task(absurd)
    assert "absurd_demonstration.csv:4: column 'x': outside the workspace" in str(e.value)
    assert str(e.value) in p.stderr


def test_a_bad_task_file_names_file_line_and_key(tmp_path):
    bad = tmp_path / "task.yaml"
    bad.write_text("demonstration: %s\ntank:\n  psi_low: -3\n" % source("model", "tasks", "button_press",
                                                                        "demonstration.csv"))
    with pytest.raises(tandem.TaskFileError, match=r"task\.yaml:3: tank\.psi_low: found '-3'"):
        tandem.Task(str(bad))


def test_placing_checks_what_the_task_files_placement_checks(button_task):
    task = tandem.Task(button_task)
    with pytest.raises(tandem.ParameterError, match="start and goal come together"):
        task.place(start=[0.4, 0.0, 0.3])
    with pytest.raises(tandem.ParameterError, match="an open task is placed by start and goal"):
        task.place(scale=2.0)
    task.place(start=[0.4, 0.0, 0.3], goal=[0.4, 0.1, 0.1])
    p = task.placement
    np.testing.assert_allclose(p["world_origin"], [0.4, 0.0, 0.3])
    # eqs 2-3: the demonstration's start-goal segment onto the new one.
    d = task.recording["position"]
    mapped = p["world_origin"] + p["scale"] * p["rotation"] @ (d[-1] - p["demo_origin"])
    np.testing.assert_allclose(mapped, [0.4, 0.1, 0.1], atol=1e-12)
