"""Fig. 4 of the paper for one LASA shape: the streamlines of the project's field on the mean
of the training demonstrations, with the demonstrations.

    python3 lasa_streamlines.py [--shape NAME] [--out DIR]
"""

import argparse
import os

import numpy as np

import tandem

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--shape", default="Leaf_2")
parser.add_argument("--out", default="lasa")
args = parser.parse_args()

split = tandem.lasa.split(args.shape)
mean = tandem.lasa.mean(split["train"])
field = tandem.lasa.field(mean)
every = np.vstack([t["x"] for t in split["train"] + split["test"]])
margin = 0.1 * np.ptp(every, axis=0)
lo, hi = every.min(axis=0) - margin, every.max(axis=0) + margin
X, Y, U, V = tandem.lasa.grid(field, (lo[0], hi[0]), (lo[1], hi[1]), n=80)

import matplotlib.pyplot as plt  # noqa: E402

fig, ax = plt.subplots(figsize=(6, 5))
ax.streamplot(X, Y, U, V, density=1.2, color="0.6", linewidth=0.7)
for t in split["train"]:
    ax.plot(t["x"][:, 0], t["x"][:, 1], "b", lw=1)
for t in split["test"]:
    ax.plot(t["x"][:, 0], t["x"][:, 1], "g", lw=1)
ax.plot(mean["x"][:, 0], mean["x"][:, 1], "r", lw=2, label="mean (encoded)")
ax.set_title("%s: the VPF's streamlines (train blue, test green)" % args.shape)
ax.legend()
os.makedirs(args.out, exist_ok=True)
path = os.path.join(args.out, args.shape + ".png")
fig.savefig(path, dpi=100)
print("figure", path)
