"""The LASA handwriting benchmark's field of the project's motion generator (Fig. 4)."""

import os

import numpy as np

from . import _tandem

VpfField = _tandem.VpfField


def shape_file(shape, folder=None):
    """The .mat file of a shape (``folder``: default tandem.lasa_folder())."""
    return os.path.join(folder or _tandem.lasa_folder(), shape + ".mat")


def split(shape, folder=None):
    """The benchmark protocol's split of a shape: ``train`` (demonstrations 1-4) and ``test``
    (5-7), each a list of dicts with x (n, 2), v (n, 2), t (n,), every 2nd sample; and the
    ``target``."""
    return _tandem._lasa_split(shape_file(shape, folder))


def mean(trajectories):
    """The sample-by-sample mean of trajectories of one length (the paper's Fig. 4 input)."""
    return _tandem._lasa_mean(list(trajectories))


def field(trajectory, lambda_=2.0, speed_factor=1.5):
    """The VPF of one trajectory (a dict with x, v, t)."""
    return VpfField(trajectory["x"], trajectory["v"], trajectory["t"], lambda_, speed_factor)


def grid(field, xlim, ylim, n=60):
    """The field on an n x n grid over xlim x ylim: (X, Y, U, V) for matplotlib's streamplot."""
    xs = np.linspace(xlim[0], xlim[1], n)
    ys = np.linspace(ylim[0], ylim[1], n)
    u, v = field.grid(xs, ys)
    x, y = np.meshgrid(xs, ys)
    return x, y, u, v
