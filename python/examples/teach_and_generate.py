"""Teach a task from a demonstration CSV, tune it through its parameter table, place it, and
generate its C++ tables (what tandem-codegen writes, and the firmware links).

    python3 teach_and_generate.py [--out DIR]
"""

import argparse
import os

import numpy as np

import tandem

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--out", default="generated", help="folder of the generated files")
args = parser.parse_args()

root = tandem.source_dir
csv = os.path.join(root, "model", "tasks", "button_press", "demonstration.csv")
demo = tandem.read_demonstration(csv)
print("demonstration: %d samples over %.2f s, largest |f| %.1f N" % (
    len(demo["time"]), demo["time"][-1] - demo["time"][0], np.linalg.norm(demo["wrench"][:, :3], axis=1).max()))

# The button task's parameters, on this demonstration.
task = tandem.Task(os.path.join(root, "model", "tasks", "button_press", "task.yaml"), demonstration=csv)
task["tank.psi_initial"] = 18.0     # the task's energy budget is psi_initial - psi_low
task["motion.v_th"] = 0.2           # m/s, eq (14)
try:
    task["tank.psi_low"] = 0.0      # refused: the tank must keep some energy
except tandem.ParameterError as e:
    print("refused:", e)
start, goal = demo["position"][0], demo["position"][-1]
task.place(start=start + [0.0, 0.02, 0.0], goal=goal)  # eqs (2)-(3)
for w in task.warnings():
    print("warning:", w)

os.makedirs(args.out, exist_ok=True)
for path in task.write_generated("button_press", args.out):
    print("wrote", path)
