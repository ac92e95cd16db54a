"""Simulation scenarios (sim/scenarios/*.yaml) on the Simbody Franka Research 3, as
``tandem-sim`` runs them."""

import json
import os
import sys
import tempfile

from . import _tandem

#: Ticks per row of tandem-sim's trajectory.csv.
TRAJECTORY_STRIDE = _tandem.trajectory_stride


class Result:
    """A scenario's run: ``summary`` (summary.json as a dict), ``trajectory`` (every tick,
    trajectory.csv's columns as numpy arrays) and ``out`` (the folder of its files)."""

    def __init__(self, summary, trajectory, out):
        self.summary = summary
        self.trajectory = trajectory
        self.out = out

    def dataframe(self):
        """The trajectory as a pandas DataFrame (pandas must be installed)."""
        import pandas

        return pandas.DataFrame(self.trajectory)

    def __repr__(self):
        return "<tandem.sim.Result %s, %d ticks, in %s>" % (
            self.summary.get("scenario"), len(self.trajectory["t"]), self.out)


def _print_progress(label, simulated, duration):
    sys.stderr.write("\r%s: %6.1f/%.1f s simulated" % (label, simulated, duration))
    if simulated >= duration - 1e-9:
        sys.stderr.write("\n")
    sys.stderr.flush()


def run(scenario, out=None, seconds=None, controller="core", image=None, task=None,
        demonstration=None, figures=False, progress=True):
    """Runs a scenario as ``tandem-sim --scenario ... --out ...`` does and returns its Result.

    scenario: the scenario file; out: the output folder (default: a new temporary one);
    seconds: simulated time instead of the scenario's; controller: "core" (in-process),
    "firmware" (the image under QEMU) or "both"; image: the firmware image; task: a task file
    or a tandem.Task (as changed in Python) instead of the scenario's; demonstration: what the scenario's teaching recorded, instead
    of teaching again; figures: also the gnuplot figures; progress: True (a line on stderr),
    False, or a callable (label, simulated_s, duration_s). The GIL is released while the run
    goes on. Raises ScenarioError / TaskFileError naming the file, line and key.
    """
    if out is None:
        out = tempfile.mkdtemp(prefix="tandem-sim-")
    callback = _print_progress if progress is True else (progress or None)
    summary, trajectory = _tandem._run_scenario(
        os.fspath(scenario), os.fspath(out), -1.0 if seconds is None else float(seconds), controller,
        os.fspath(image) if image else "",
        task if task is None or isinstance(task, _tandem.Task) else os.fspath(task),
        os.fspath(demonstration) if demonstration else "", bool(figures), callback)
    return Result(json.loads(summary), trajectory, os.fspath(out))


def scenarios():
    """The scenario files of the repository (sim/scenarios)."""
    folder = os.path.join(_tandem.source_dir, "sim", "scenarios")
    return sorted(os.path.join(folder, f) for f in os.listdir(folder) if f.endswith(".yaml"))
