"""Every example runs (shortened where it simulates) and writes what it says it writes."""

import os
import subprocess
import sys

import pytest

EXAMPLES = os.path.join(os.path.dirname(__file__), "..", "examples")

CASES = [
    ("teach_and_generate.py", [], ["button_press_task.hpp", "button_press_task.cpp"]),
    ("run_controller.py", [], ["commands.csv", "controller.png"]),
    ("button_press.py", ["--seconds", "1"], ["force.png", "trajectory.csv", "summary.json"]),
    ("passivity_campaign.py", ["--runs", "3"], ["runs.csv", "campaign.png"]),
    ("lasa_streamlines.py", ["--shape", "Line"], ["Line.png"]),
]


def test_every_example_is_run_here():
    assert sorted(f for f in os.listdir(EXAMPLES) if f.endswith(".py")) == sorted(c[0] for c in CASES)


@pytest.mark.parametrize("script, args, outputs", CASES, ids=[c[0] for c in CASES])
def test_the_example_runs(tmp_path, script, args, outputs):
    out = tmp_path / "out"
    p = subprocess.run([sys.executable, os.path.join(EXAMPLES, script), "--out", str(out)] + args,
                       capture_output=True, text=True, env=dict(os.environ, MPLBACKEND="Agg"))
    assert p.returncode == 0, p.stdout + p.stderr
    for name in outputs:
        assert (out / name).stat().st_size > 0, name


def test_the_installed_package_imports(tmp_path):
    from conftest import BUILD, run

    run("cmake", "--install", BUILD, "--prefix", tmp_path)
    site = tmp_path / "lib" / "python3" / "dist-packages"
    p = subprocess.run([sys.executable, "-c", "import tandem, sys; print(tandem.__file__); "
                        "print(len(tandem.Task(sys.argv[1]).keys()))",
                        os.path.join(os.path.dirname(__file__), "..", "..", "model", "tasks", "button_press",
                                     "task.yaml")],
                       capture_output=True, text=True, env=dict(os.environ, PYTHONPATH=str(site)), cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    assert p.stdout.startswith(str(site)) and int(p.stdout.split()[-1]) > 40
