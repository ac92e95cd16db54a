"""The Python path's overhead: ticks per second of Controller.tick_batch (numpy arrays in and
out, the loop in C++) and of one Controller.tick call per tick, each against the C++ loop
over the same measurements (a vector of Measurement ticked into a vector of Command) in the
same run. The three are measured in turns, several rounds, and the median of each is taken
(the machine may be busy: a benchmark, not a test).

    python3 batch_tick.py --recording run.tlog [--rounds 5] [--out DIR]

Writes DIR/batch_tick.{csv,json,png}.
"""

import argparse
import json
import os
import statistics
import time

import numpy as np

import tandem

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--recording", required=True, help="a recorded button_press run (tandem-record --out)")
parser.add_argument("--rounds", type=int, default=5)
parser.add_argument("--per-tick", type=int, default=2000, help="ticks of the per-tick Python loop per round")
parser.add_argument("--out", default="benchmark")
args = parser.parse_args()

task = tandem.Task(os.path.join(tandem.source_dir, "model", "tasks", "button_press", "task.yaml"))
controller = tandem.Controller(task)
recording = tandem.read_recording(args.recording)
q, qdot, w_est, w_s, counter = recording.q, recording.qdot, recording.w_est, recording.w_s, recording.counter
n = len(recording)


def batch():
    controller.reset()
    start = time.perf_counter()
    controller.tick_batch(q, qdot, w_est, w_s, counter)
    return n / (time.perf_counter() - start)


def per_tick():
    controller.reset()
    k = min(args.per_tick, n)
    start = time.perf_counter()
    for i in range(k):
        controller.tick(q[i], qdot[i], w_est[i], w_s[i], counter=int(counter[i]))
    return k / (time.perf_counter() - start)


rates = {"cpp_loop": [], "batch": [], "per_tick": []}
for r in range(args.rounds):
    rates["cpp_loop"].append(controller._cpp_loop_ticks_per_second(recording, 1))
    rates["batch"].append(batch())
    rates["per_tick"].append(per_tick())
    print("round %d/%d: C++ loop %.0f, batch %.0f, per tick %.0f ticks/s" % (
        r + 1, args.rounds, rates["cpp_loop"][-1], rates["batch"][-1], rates["per_tick"][-1]), flush=True)

median = {k: statistics.median(v) for k, v in rates.items()}
summary = {
    "ticks": n,
    "rounds": args.rounds,
    "ticks_per_second": median,
    "batch_over_cpp_loop": median["batch"] / median["cpp_loop"],
    "per_tick_over_cpp_loop": median["per_tick"] / median["cpp_loop"],
}
print(json.dumps(summary, indent=1))

os.makedirs(args.out, exist_ok=True)
with open(os.path.join(args.out, "batch_tick.json"), "w") as f:
    json.dump(summary, f, indent=1)
np.savetxt(os.path.join(args.out, "batch_tick.csv"),
           np.column_stack([np.arange(1, args.rounds + 1)] + [rates[k] for k in rates]), delimiter=",",
           header="round," + ",".join(rates), comments="")

import matplotlib.pyplot as plt  # noqa: E402

fig, ax = plt.subplots(figsize=(6, 3.5))
names = ["C++ loop", "tick_batch", "tick per call"]
ax.bar(names, [median[k] for k in rates])
for i, k in enumerate(rates):
    ax.plot([i] * len(rates[k]), rates[k], "k.", ms=4)
ax.set_ylabel("ticks per second")
ax.set_title("batch / C++ loop = %.3f, per call / C++ loop = %.3f" % (
    summary["batch_over_cpp_loop"], summary["per_tick_over_cpp_loop"]))
fig.tight_layout()
fig.savefig(os.path.join(args.out, "batch_tick.png"), dpi=100)
print("figures:", os.path.join(args.out, "batch_tick.png"))
