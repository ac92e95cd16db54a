"""The worked example of python/README.md: teach the button task from a CSV, place it, run
the button scenario on the Simbody FR3 with it, and plot the force against the reference.

    python3 button_press.py [--seconds S] [--out DIR]
"""

import argparse
import os

import numpy as np

import tandem

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--seconds", type=float, default=None, help="simulated time (default: the scenario's)")
parser.add_argument("--out", default="button_press", help="output folder")
args = parser.parse_args()

root = tandem.source_dir
csv = os.path.join(root, "model", "tasks", "button_press", "demonstration.csv")
task = tandem.Task(os.path.join(root, "model", "tasks", "button_press", "task.yaml"), demonstration=csv)
demo = task.recording
task.place(start=demo["position"][0], goal=demo["position"][-1])  # where it was taught

result = tandem.sim.run(os.path.join(root, "sim", "scenarios", "button_press.yaml"), out=args.out,
                        seconds=args.seconds, task=task)
metrics = result.summary["metrics"]
print({k: metrics[k] for k in sorted(metrics) if isinstance(metrics[k], (int, float))})

import matplotlib.pyplot as plt  # noqa: E402

tr = result.trajectory
fig, ax = plt.subplots(figsize=(8, 4))
ax.plot(tr["t"], tr["f_s"], label="|f_s| (wrist sensor)")
ax.plot(tr["t"], tr["f_ref"], label="|f_ref| (demonstrated, eq 15)")
ax.plot(tr["t"], tr["button_force"], label="button force", alpha=0.6)
ax.set_xlabel("t (s)")
ax.set_ylabel("N")
ax.legend()
fig.savefig(os.path.join(args.out, "force.png"), dpi=100)
print("figure", os.path.join(args.out, "force.png"), "; every tick:", len(tr["t"]), "; largest |f_s|",
      "%.2f N" % np.max(tr["f_s"]))
