"""Passivity campaigns from Python against tandem-verify: the same records, run for run."""

import json

import pytest

import tandem
from conftest import run, tool


def without_wall_time(record):
    return {k: v for k, v in record.items() if k != "wall_seconds"}


def test_cvode_records_equal_tandem_verifys(tmp_path):
    out = tmp_path / "runs.jsonl"
    run(tool("tandem-verify"), "--plant", "cvode", "--runs", "3", "--seed", "5", "--sweep", "depleting",
        "--out", out)
    by_cli = [json.loads(line) for line in open(out)]
    progress = []
    campaign = tandem.verification.campaign(plant="cvode", runs=3, seed=5, sweep="depleting",
                                            progress=lambda *p: progress.append(p))
    assert [without_wall_time(r) for r in campaign.records] == [without_wall_time(r) for r in by_cli]
    assert [p[:2] for p in progress] == [(1, 3), (2, 3), (3, 3)]
    assert campaign.passed()
    # The summary against its definitions over the command's records, field by field.
    expected = {
        "runs": len(by_cli),
        "violating_runs": sum(r["violations"] > 0 for r in by_cli),
        "violations": sum(r["violations"] for r in by_cli),
        "tank_violations": sum(r["tank_violations"] for r in by_cli),
        "storage_violations": sum(r["interval_violations"] + r["cumulative_violations"] for r in by_cli),
        "depleted_runs": sum(r["depleted_ticks"] > 0 for r in by_cli),
        "worst_margin": min(min(r["worst_interval_margin"], r["worst_cumulative_margin"]) for r in by_cli),
        "psi_min": min(r["psi_min"] for r in by_cli),
        "unpaid": sum(r["unpaid"] for r in by_cli),
        "friction_dissipated": sum(r["friction_dissipated"] for r in by_cli),
        "unpaid_intervals": sum(r["unpaid_intervals"] for r in by_cli),
        "ticks": sum(r["ticks"] for r in by_cli),
        "inexact_ticks": sum(r["inexact_ticks"] for r in by_cli),
    }
    assert campaign.summary == pytest.approx(expected, rel=1e-12)
    assert expected["depleted_runs"] > 0 and expected["ticks"] > 0  # the sums are not all zero


def test_one_simbody_run_equals_tandem_verifys(tmp_path):
    p = run(tool("tandem-verify"), "--plant", "simbody", "--runs", "12", "--seed", "1", "--run", "3")
    by_cli = json.loads(p.stdout.splitlines()[0])
    campaign = tandem.verification.campaign(plant="simbody", runs=12, seed=1, first=3, count=1, progress=False)
    assert [without_wall_time(r) for r in campaign.records] == [without_wall_time(by_cli)]


def test_the_bdf_plant_equals_tandem_verifys_and_is_named(tmp_path):
    out = tmp_path / "runs.jsonl"
    run(tool("tandem-verify"), "--plant", "cvode", "--integrator", "bdf", "--runs", "2", "--seed", "5",
        "--out", out)
    by_cli = [json.loads(line) for line in open(out)]
    campaign = tandem.verification.campaign(plant="cvode", integrator="bdf", runs=2, seed=5, progress=False)
    assert [without_wall_time(r) for r in campaign.records] == [without_wall_time(r) for r in by_cli]
    assert {r["plant"] for r in by_cli} == {"cvode-bdf"}
    assert all(" --integrator bdf " in r["reproduce"] for r in by_cli)


def test_a_negative_control_is_caught():
    # No tank on the polishing sweep: the storage inequality fails (tandem-verify's negative control).
    campaign = tandem.verification.campaign(plant="cvode", runs=50, seed=3, sweep="polishing", tank="disabled",
                                            first=0, count=4, progress=False)
    assert not campaign.passed()


@pytest.mark.parametrize("kwargs, message", [
    ({"plant": "mujoco"}, "plant: found 'mujoco', allowed: cvode, simbody"),
    ({"sweep": "random"}, "sweep: found 'random'"),
    ({"runs": 0}, "runs: found 0, allowed: >= 1"),
    ({"integrator": "euler"}, "integrator: found 'euler', allowed: adams, bdf"),
    ({"plant": "simbody", "integrator": "bdf"}, "integrator: found 'bdf' for the Simbody FR3"),
    ({"first": 5, "runs": 3}, "first: found 5"),
])
def test_bad_choices_are_value_errors_naming_the_field(kwargs, message):
    with pytest.raises(ValueError, match=message):
        tandem.verification.campaign(progress=False, **kwargs)
