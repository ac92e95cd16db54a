#!/usr/bin/env python3
"""Writes the two synthetic sample demonstrations of model/tasks (not from any dataset).

sample_reach: an S-shaped reach to above a button, then a 2 cm press with the exerted force
              rising to 15 N downward (one minimum-jerk timing for the whole motion).
sample_loop:  a closed, counter-clockwise leaf-like curve in a horizontal plane with a
              constant 5 N downward polishing force; the last sample repeats the first.
button_press: the reach of sample_reach onto an emergency-stop button (top 0.115 m; the
              simulation's snap-through button, sim/tandem/sim/world/button.hpp): the exerted force
              rises with the button's spring to 15 N at 12 mm travel, and the
              demonstrator holds 15 N through the snap to the hard stop at 0.100 m, where
              the demonstration ends (the goal: the robot keeps pressing). The tool points
              down as a Franka Research 3's flange does in its ready posture.
leaf_polish:  the loop of sample_loop (a leaf-shaped, counter-clockwise contour, 5 N),
              tool pointing down.
Usage: model/make_sample_demonstrations.py  (from the repository root)
"""
import math
import os


def write(path, rows):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write("# synthetic sample demonstration, written by model/make_sample_demonstrations.py\n")
        f.write("t,x,y,z,qw,qx,qy,qz,fx,fy,fz,tx,ty,tz\n")
        for r in rows:
            f.write(",".join("%.9g" % v for v in r) + "\n")


def quat_z(angle):
    return (math.cos(angle / 2), 0.0, 0.0, math.sin(angle / 2))


def quat_down(angle):
    """Tool pointing down (a half turn about x), then `angle` about the tool axis: the
    Franka Research 3's flange in its ready posture is quat_down(pi / 4)."""
    return (0.0, math.cos(angle / 2), -math.sin(angle / 2), 0.0)


def min_jerk(s):
    return 10 * s**3 - 15 * s**4 + 6 * s**5


def ramp_force(z, u):
    return -15.0 * u


def button_force(z, u):
    """The force a demonstrator exerts on the snap-through button at height z: its spring
    (0 at the top, 0.115 m, to 15 N at 0.103 m), then 15 N held to the hard stop."""
    depth = 0.115 - z
    return -15.0 * min(max(depth / 0.012, 0.0), 1.0)


def reach(orientation=quat_z, force_at=ramp_force):
    """One minimum-jerk timing over the whole path, so the demonstrator never stops on the
    way; the last 2 cm descend onto the button while the force rises to 15 N."""
    rows = []
    n, duration = 1000, 5.0
    a, b = (0.40, -0.20, 0.32), (0.60, 0.20, 0.10)
    press = 0.85  # path parameter where the press begins
    for i in range(n):
        t = duration * i / (n - 1)
        s = min_jerk(t / duration)
        if s <= press:
            u = s / press
            x = a[0] + (b[0] - a[0]) * u + 0.06 * math.sin(2 * math.pi * u)
            y = a[1] + (b[1] - a[1]) * u
            z = a[2] + (b[2] + 0.02 - a[2]) * u + 0.05 * math.sin(math.pi * u)
            force = 0.0
        else:
            u = (s - press) / (1.0 - press)
            x, y, z = b[0], b[1], b[2] + 0.02 * (1.0 - u)
            force = force_at(z, u)
        qw, qx, qy, qz = orientation(0.3 * min(s / press, 1.0))
        rows.append((t, x, y, z, qw, qx, qy, qz, 0.0, 0.0, force, 0.0, 0.0, 0.0))
    return rows


def loop(orientation=(1.0, 0.0, 0.0, 0.0)):
    rows = []
    n, duration = 1000, 8.0
    centre, a, b = (0.5, 0.0, 0.15), 0.15, 0.08
    for i in range(n):
        t = duration * i / (n - 1)
        th = 2 * math.pi * i / (n - 1)
        x = centre[0] + a * math.cos(th)
        y = centre[1] + b * math.sin(th) * (1.0 + 0.5 * math.cos(th)) ** 2
        rows.append((t, x, y, centre[2]) + orientation + (0.0, 0.0, -5.0, 0.0, 0.0, 0.0))
    rows[-1] = (rows[-1][0],) + rows[0][1:]
    return rows


def button_press():
    return reach(lambda a: quat_down(math.pi / 4 + a), button_force)


write("model/tasks/sample_reach/demonstration.csv", reach())
write("model/tasks/sample_loop/demonstration.csv", loop())
write("model/tasks/button_press/demonstration.csv", button_press())
write("model/tasks/leaf_polish/demonstration.csv", loop(quat_down(math.pi / 4)))
