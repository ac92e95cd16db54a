"""Scenarios from Python against tandem-sim: the same trajectory to the last printed digit,
the same summary."""

import csv

import numpy as np
import pytest

import tandem
from conftest import run, source, tool

SCENARIO = source("sim", "scenarios", "obstacle_avoidance.yaml")
SECONDS = "1.5"


@pytest.fixture(scope="module")
def both(tmp_path_factory):
    folder = tmp_path_factory.mktemp("sim")
    run(tool("tandem-sim"), "--scenario", SCENARIO, "--seconds", SECONDS, "--no-figures", "--out", folder / "cli")
    calls = []
    result = tandem.sim.run(SCENARIO, out=str(folder / "py"), seconds=float(SECONDS),
                            progress=lambda label, t, d: calls.append((label, t, d)))
    return folder / "cli", result, calls


def test_the_trajectory_equals_tandem_sims_csv_to_the_last_digit(both):
    cli, result, _ = both
    with open(cli / "trajectory.csv") as f:
        rows = list(csv.reader(f))
    header, rows = rows[0], rows[1:]
    assert header == list(result.trajectory)
    stride = tandem.sim.TRAJECTORY_STRIDE
    assert len(rows) == len(range(0, len(result.trajectory["t"]), stride))
    for i, row in enumerate(rows):
        for name, cell in zip(header, row):
            value = result.trajectory[name][i * stride]
            # tandem-sim prints 9 significant digits (std::ostream precision 9, as printf's %.9g).
            shown = str(int(value)) if np.issubdtype(type(value), np.integer) else "%.9g" % value
            assert shown == cell, "row %d, %s: %s != %s" % (i, name, shown, cell)


def test_the_summary_equals_tandem_sims(both):
    cli, result, _ = both
    import json

    by_cli = json.load(open(cli / "summary.json"))
    for key in ("core", "unobstructed"):  # wall time
        by_cli.pop(key, None)
        result.summary.pop(key, None)
    assert by_cli == result.summary
    assert result.summary["ticks"] == 1500


def test_progress_is_reported_and_the_dataframe_has_the_columns(both):
    _, result, calls = both
    assert calls[-1][1] == pytest.approx(float(SECONDS)) and all(c[2] == float(SECONDS) for c in calls)
    frame = result.dataframe()
    assert list(frame.columns) == list(result.trajectory) and len(frame) == 1500


def test_a_task_from_python_runs_as_its_file(tmp_path):
    task_file = source("model", "tasks", "obstacle_reach", "task.yaml")
    by_file = tandem.sim.run(SCENARIO, out=str(tmp_path / "a"), seconds=0.3, task=task_file, progress=False)
    by_object = tandem.sim.run(SCENARIO, out=str(tmp_path / "b"), seconds=0.3, task=tandem.Task(task_file),
                               progress=False)
    for name in by_file.trajectory:
        np.testing.assert_array_equal(by_file.trajectory[name], by_object.trajectory[name], err_msg=name)


def test_a_bad_scenario_names_its_file_line_and_key(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(open(SCENARIO).read() + "\nduraton: 3\n")
    with pytest.raises(tandem.ScenarioError, match=r"bad\.yaml:\d+: .*duraton"):
        tandem.sim.run(str(bad), out=str(tmp_path / "out"), progress=False)
