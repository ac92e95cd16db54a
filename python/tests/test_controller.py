"""The controller in-process against the firmware image: a recorded run replayed to the
image under QEMU (tandem-replay, whose commands equal the host core's) and ticked here,
one tick at a time and as a batch."""

import csv
import os

import numpy as np
import pytest

import tandem
from conftest import IMAGE, run, tool

READY = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785])  # the FR3's ready posture


@pytest.fixture(scope="module")
def replayed(tmp_path_factory):
    """1.5 s of button_press recorded, and the image's commands for it (tandem-replay --csv)."""
    folder = tmp_path_factory.mktemp("replay")
    recording = folder / "button_press.tlog"
    run(tool("tandem-record"), "--seconds", "1.5", "--out", recording)
    assert os.path.exists(IMAGE), "the firmware image is not built (toolchain/firmware.sh)"
    run(tool("tandem-replay"), "--image", IMAGE, "--recording", recording, "--csv", folder / "replay.csv",
        "--tolerance", "0")
    with open(folder / "replay.csv") as f:
        rows = list(csv.DictReader(f))
    board = {
        "tau": np.array([[float(r["tau%d" % j]) for j in range(7)] for r in rows]),
        "alpha_h": np.array([float(r["alpha_h"]) for r in rows]),
        "tank_energy": np.array([float(r["tank_energy"]) for r in rows]),
        "status": np.array([int(r["status"]) for r in rows]),
    }
    return tandem.read_recording(str(recording)), board


def check_equal(out, board):
    for key in ("tau", "alpha_h", "tank_energy", "status"):
        np.testing.assert_array_equal(np.asarray(out[key]), board[key], err_msg=key)


def test_a_recorded_run_ticked_here_equals_the_image_under_qemu(replayed, button_task):
    recording, board = replayed
    assert len(recording) == 1500
    out = tandem.Controller(tandem.Task(button_task)).tick_recording(recording)
    check_equal(out, board)
    assert np.ptp(out["alpha_h"]) > 0 or np.ptp(out["tank_energy"]) > 0  # the run does something


def test_the_batch_of_arrays_equals_the_image(replayed, button_task):
    recording, board = replayed
    c = tandem.Controller(tandem.Task(button_task))
    out = c.tick_batch(recording.q, recording.qdot, recording.w_est, recording.w_s, recording.counter)
    check_equal(out, board)
    assert out["x_ref"].shape == (1500, 3) and out["w_ref"].shape == (1500, 6)


def test_one_tick_at_a_time_equals_the_image(replayed, button_task):
    recording, board = replayed
    c = tandem.Controller(tandem.Task(button_task))
    q, qdot, w_est, w_s, counter = recording.q, recording.qdot, recording.w_est, recording.w_s, recording.counter
    taus, psi = [], []
    for k in range(len(recording)):
        cmd = c.tick(q[k], qdot[k], w_est[k], w_s[k], counter=int(counter[k]))
        taus.append(cmd.tau)
        psi.append(cmd.tank_energy)
    np.testing.assert_array_equal(np.array(taus), board["tau"])
    np.testing.assert_array_equal(np.array(psi), board["tank_energy"])
    s = c.state
    assert s["psi"] == psi[-1] and s["mode"] in ("normal", "low-impedance", "safe")
    c.reset()
    assert c.state["psi"] == tandem.Task(button_task)["tank.psi_initial"]


def test_a_non_finite_measurement_gives_the_safe_command_never_nan(button_task):
    c = tandem.Controller(tandem.Task(button_task))
    c.tick(READY, np.zeros(7))
    q = READY.copy()
    q[3] = np.nan
    cmd = c.tick(q, np.zeros(7))
    assert {"safe_state", "input_non_finite"} <= set(cmd.flags)
    assert np.all(np.isfinite(cmd.tau)) and np.all(cmd.tau == 0.0)
    assert c.state["mode"] == "safe"
    batch = c.tick_batch(np.full((5, 7), np.inf), np.zeros((5, 7)))
    assert np.all(np.isfinite(batch["tau"]))
    assert all("input_non_finite" in tandem.status_flags(int(s)) for s in batch["status"])


def test_a_stale_counter_is_flagged(button_task):
    c = tandem.Controller(tandem.Task(button_task))
    c.tick(READY, np.zeros(7), counter=7)
    assert "input_stale" in c.tick(READY, np.zeros(7), counter=7).flags


@pytest.mark.parametrize("call, message", [
    (lambda c: c.tick(np.zeros(6), np.zeros(7)), "q: expected 7 numbers, found 6"),
    (lambda c: c.tick_batch(np.zeros((4, 7)), np.zeros((3, 7))), r"qdot: expected shape \(4, 7\), found \(3, 7\)"),
    (lambda c: c.tick_batch(np.zeros((4, 7)), np.zeros((4, 7)), w_s=np.zeros(4)), r"w_s: expected shape \(4, 6\)"),
    (lambda c: c.tick(READY, np.zeros(7), obstacles=np.zeros((9, 4))), "obstacles: found 9, allowed: at most"),
])
def test_bad_arrays_are_value_errors_naming_the_argument(button_task, call, message):
    with pytest.raises(ValueError, match=message):
        call(tandem.Controller(tandem.Task(button_task)))


def test_the_gantry_runs_the_same_task(button_task):
    c = tandem.Controller(tandem.Task(button_task), robot="gantry")
    out = c.tick_batch(np.zeros((50, 7)), np.zeros((50, 7)))
    assert np.all(np.isfinite(out["tau"])) and not any(s & 1 for s in out["status"])
    with pytest.raises(ValueError, match="robot: found 'ur5'"):
        tandem.Controller(tandem.Task(button_task), robot="ur5")


def test_the_controller_takes_the_tasks_parameters_as_changed(button_task):
    task = tandem.Task(button_task)
    task["dt"] = 0.002
    task["tank.psi_initial"] = 12.5
    c = tandem.Controller(task)
    assert c.dt == 0.002 and c.state["psi"] == 12.5


def test_a_controller_ticked_from_two_threads_refuses_the_second(button_task):
    import threading

    c = tandem.Controller(tandem.Task(button_task))
    n = 100000
    q, qdot = np.tile(READY, (n, 1)), np.zeros((n, 7))
    result, refused, ticked = {}, [], []

    def batch():
        result.update(c.tick_batch(q, qdot))

    t = threading.Thread(target=batch)
    t.start()
    while t.is_alive():  # ticks from this thread while the batch runs without the GIL
        try:
            ticked.append(c.tick(READY, np.zeros(7)))
        except RuntimeError as e:
            refused.append(str(e))
    t.join()
    assert all("in use by another thread" in r for r in refused)
    # When this thread ticked nothing (every try refused), the batch is the one a controller
    # that only it ticked computes: nothing disturbed it.
    if not ticked:
        fresh = tandem.Controller(tandem.Task(button_task)).tick_batch(q, qdot)
        for key in ("tau", "tank_energy", "status"):
            np.testing.assert_array_equal(result[key], fresh[key])
    c.tick(READY, np.zeros(7))  # and the controller is free again
