"""Run the controller in-process on a measurement array: the FR3 held at its ready posture
while a human pushes on the tool for half a second; the authority alpha_h rises with the
push, and the tank pays the work. The ticks run in one call (the loop in C++).

    python3 run_controller.py [--out DIR]
"""

import argparse
import os

import numpy as np

import tandem

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--out", default="controller", help="folder of the CSV and the figure")
args = parser.parse_args()

task = tandem.Task(os.path.join(tandem.source_dir, "model", "tasks", "button_press", "task.yaml"))
controller = tandem.Controller(task, robot="fr3")

ticks = 2000
t = np.arange(ticks) * controller.dt
q = np.tile([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785], (ticks, 1))
qdot = np.zeros((ticks, 7))
push = ((t > 0.5) & (t < 1.0))[:, None] * np.array([0.0, 15.0, 0.0, 0.0, 0.0, 0.0])  # N, exerted by the robot
out = controller.tick_batch(q, qdot, w_est=-push, w_s=np.zeros((ticks, 6)))
print("alpha_h: max %.3f; tank: %.3f -> %.3f J; state %s" % (
    out["alpha_h"].max(), out["tank_energy"][0], out["tank_energy"][-1], controller.state["mode"]))

os.makedirs(args.out, exist_ok=True)
np.savetxt(os.path.join(args.out, "commands.csv"),
           np.column_stack([t, out["alpha_h"], out["tank_energy"], out["tau"]]), delimiter=",",
           header="t,alpha_h,psi," + ",".join("tau%d" % j for j in range(7)), comments="")

import matplotlib.pyplot as plt  # noqa: E402

fig, (a, b) = plt.subplots(2, 1, sharex=True, figsize=(7, 5))
a.plot(t, out["alpha_h"])
a.set_ylabel("alpha_h")
b.plot(t, out["tank_energy"])
b.set_ylabel("psi (J)")
b.set_xlabel("t (s)")
fig.suptitle("A push on the held arm (tandem.Controller.tick_batch)")
fig.savefig(os.path.join(args.out, "controller.png"), dpi=100)
print("figure", os.path.join(args.out, "controller.png"))
