"""The passivity campaign (tandem-verify): randomized runs of the core's controller on the
CVODE task-space plant or the Simbody FR3, each checked for passivity (eq 23) and the
tank's bounds."""

import json
import sys

from . import _tandem


class Campaign:
    """A campaign's records (one dict per run, as ``tandem-verify --out`` writes them) and
    its summary (``summary``: tandem-verify's sums over the runs: runs, violating runs,
    violations of every check, tank and storage violations, runs reaching zeta = 0, the
    smallest tank energy, the worst normalized margin, ...)."""

    def __init__(self, records, summary):
        self.records = records
        self.summary = summary

    def passed(self):
        """No run violated a check."""
        return self.summary["violations"] == 0

    def dataframe(self):
        """The records as a pandas DataFrame (pandas must be installed)."""
        import pandas

        return pandas.DataFrame(self.records)


def _print_progress(done, planned, violating):
    sys.stderr.write("\r[%d/%d] %d violating" % (done, planned, violating))
    if done == planned:
        sys.stderr.write("\n")
    sys.stderr.flush()


def campaign(plant="cvode", runs=10, seed=1, sweep="standard", port="physical",
             check_port=None, tank="discrete", booking="held-work", leaf_budget=0,
             torque_limits=True, relative_tolerance=None, first=0, count=None,
             progress=True, integrator="adams"):
    """Runs the campaign's runs ``first`` .. ``first + count`` (default: all ``runs``), as
    ``tandem-verify --plant ... --runs ... --seed ...`` does, and returns a Campaign.

    The choices are tandem-verify's (plant: cvode or simbody; sweep: standard, depleting or
    polishing; port and check_port: physical or error; tank: discrete, sampled-continuous or
    disabled; booking: held-work or sampled-power; integrator, the CVODE plant's: adams or
    bdf). progress: True (a line on stderr),
    False, or a callable (done, planned, violating). The GIL is released while it runs.
    """
    spec = _tandem.CampaignSpec()
    spec.plant = plant
    spec.integrator = integrator
    spec.runs = int(runs)
    spec.seed = int(seed)
    spec.sweep = sweep
    spec.port = port
    spec.check_port = check_port or ""
    spec.tank = tank
    spec.booking = booking
    spec.leaf_budget = int(leaf_budget)
    spec.no_limits = not torque_limits
    spec.relative = -1.0 if relative_tolerance is None else float(relative_tolerance)
    callback = _print_progress if progress is True else (progress or None)
    records, summary = _tandem._campaign(spec, int(first), -1 if count is None else int(count), callback)
    return Campaign([json.loads(r) for r in records], summary)
