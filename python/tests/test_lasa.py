"""The LASA benchmark's field from Python against a brute-force reading of eqs (4)-(6) and
(14) in numpy: the nearest demonstrated sample by a full scan, the feedback Lambda_L
(x_i - x) plus that sample's velocity, the sum limited in norm to v_th."""

import numpy as np
import pytest

import tandem


def brute_force(demo, points, lam, speed_factor):
    x, v = demo["x"], demo["v"]
    v_th = speed_factor * np.max(np.linalg.norm(v, axis=1))
    out = np.empty_like(points)
    for k, p in enumerate(points):
        i = np.argmin(np.sum((x - p) ** 2, axis=1))  # eq (4)
        f = lam * (x[i] - p) + v[i]  # eqs (5)-(6), alpha_h = 0, no obstacles
        n = np.linalg.norm(f)
        out[k] = f if n <= v_th else f * (v_th / n)  # eq (14)
    return out


@pytest.mark.parametrize("shape", ["Line", "Sshape", "Leaf_2"])
def test_the_field_is_eqs_4_to_14_on_the_mean_demonstration(shape):
    split = tandem.lasa.split(shape)
    assert len(split["train"]) == 4 and len(split["test"]) == 3
    mean = tandem.lasa.mean(split["train"])
    np.testing.assert_allclose(mean["x"], np.mean([t["x"] for t in split["train"]], axis=0), rtol=0, atol=1e-12)
    field = tandem.lasa.field(mean, lambda_=2.0, speed_factor=1.5)
    rng = np.random.default_rng(7)
    lo, hi = mean["x"].min(axis=0) - 10, mean["x"].max(axis=0) + 10
    points = rng.uniform(lo, hi, size=(300, 2))
    np.testing.assert_allclose(field.velocity(points), brute_force(mean, points, 2.0, 1.5), rtol=1e-9, atol=1e-9)


def test_the_grid_is_the_field_at_its_points():
    field = tandem.lasa.field(tandem.lasa.mean(tandem.lasa.split("Line")["train"]))
    X, Y, U, V = tandem.lasa.grid(field, (-45, 5), (-10, 10), n=7)
    assert U.shape == (7, 7)
    at = field.velocity(np.column_stack([X.ravel(), Y.ravel()]))
    np.testing.assert_array_equal(U.ravel(), at[:, 0])
    np.testing.assert_array_equal(V.ravel(), at[:, 1])


def test_a_bad_demonstration_is_a_value_error():
    with pytest.raises(ValueError, match="at least two samples"):
        tandem.lasa.VpfField(np.zeros((1, 2)), np.zeros((1, 2)), np.zeros(1))
    with pytest.raises(ValueError, match=r"v: expected shape \(3, 2\)"):
        tandem.lasa.VpfField(np.zeros((3, 2)), np.zeros((2, 2)), np.zeros(3))
    with pytest.raises(ValueError, match="lambda and speed_factor must be positive"):
        tandem.lasa.VpfField(np.zeros((3, 2)), np.zeros((3, 2)), np.arange(3.0), lambda_=-1.0)
