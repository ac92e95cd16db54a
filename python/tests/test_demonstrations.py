"""Demonstrations read into numpy arrays, against numpy's own CSV reader and the
differentiator's published definition (the chord's slope over +-2 samples)."""

import numpy as np
import pytest

import tandem
from conftest import source

CSV = source("model", "tasks", "button_press", "demonstration.csv")


def columns():
    """The file by numpy: its header line names the columns ('#' lines are comments)."""
    lines = [line for line in open(CSV) if line.strip() and not line.startswith("#")]
    table = np.loadtxt(lines[1:], delimiter=",", ndmin=2)
    return {name: table[:, i] for i, name in enumerate(lines[0].strip().split(","))}


def test_columns_equal_numpys_reading_of_the_file():
    d = tandem.read_demonstration(CSV)
    c = columns()
    np.testing.assert_array_equal(d["time"], c["t"])
    np.testing.assert_array_equal(d["position"], np.column_stack([c["x"], c["y"], c["z"]]))
    np.testing.assert_array_equal(d["wrench"], np.column_stack([c[k] for k in ("fx", "fy", "fz", "tx", "ty", "tz")]))
    q = np.column_stack([c[k] for k in ("qw", "qx", "qy", "qz")])
    # Orientations are normalized on load (the file's are unit quaternions to 9 digits).
    np.testing.assert_allclose(d["orientation"], q / np.linalg.norm(q, axis=1)[:, None], rtol=0, atol=1e-15)
    assert not d["has_velocities"]


def test_velocities_are_the_chord_slope_over_two_samples_each_side():
    d = tandem.read_demonstration(CSV)
    t, x = d["time"], d["position"]
    n, k = len(t), 2
    expected = np.empty_like(x)
    for i in range(n):
        a, b = max(0, i - k), min(n - 1, i + k)  # one-sided near the ends of an open demonstration
        expected[i] = (x[b] - x[a]) / (t[b] - t[a])
    np.testing.assert_allclose(d["velocity"], expected, rtol=1e-12, atol=1e-15)


def test_without_differentiation_there_are_no_velocities():
    d = tandem.read_demonstration(CSV, differentiate=False)
    assert d["velocity"].shape == (0, 3)


def test_a_malformed_file_names_its_line_and_field(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("t,x,y,z,qw,qx,qy,qz,fx,fy,fz,tx,ty,tz\n0,0,0,0,1,0,0,0,0,0,0,0,0,0\n0.1,abc,0,0,1,0,0,0,0,0,0,0,0,0\n")
    with pytest.raises(Exception) as e:
        tandem.read_demonstration(str(bad))
    assert "bad.csv:3" in str(e.value) and "'x'" in str(e.value)


def test_a_missing_file_is_an_error_naming_it(tmp_path):
    with pytest.raises(Exception, match="nothing.csv"):
        tandem.read_demonstration(str(tmp_path / "nothing.csv"))


def test_lasa_shapes_have_seven_demonstrations_of_a_thousand_samples():
    folder = tandem.lasa_folder()
    shapes = tandem.lasa_shapes(folder)
    assert "Line" in shapes and len(shapes) >= 20
    demos = tandem.read_lasa(tandem.lasa.shape_file("Line"))
    assert len(demos) == 7
    for d in demos:
        assert d["pos"].shape == (1000, 2) and d["vel"].shape == (1000, 2) and d["t"].shape == (1000,)
        # Every LASA demonstration ends at the origin, at rest (the dataset's convention).
        np.testing.assert_allclose(d["pos"][-1], [0.0, 0.0], atol=1e-9)
