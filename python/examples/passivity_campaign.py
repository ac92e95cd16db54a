"""A passivity campaign on the CVODE task-space plant (tandem-verify's runs), its records as a
table and the smallest tank energy of each run.

    python3 passivity_campaign.py [--runs N] [--sweep standard|depleting|polishing] [--out DIR]
"""

import argparse
import os

import tandem

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--runs", type=int, default=20)
parser.add_argument("--sweep", default="depleting")
parser.add_argument("--out", default="campaign")
args = parser.parse_args()

campaign = tandem.verification.campaign(plant="cvode", runs=args.runs, seed=1, sweep=args.sweep)
print(campaign.summary)
os.makedirs(args.out, exist_ok=True)
frame = campaign.dataframe()
frame.to_csv(os.path.join(args.out, "runs.csv"), index=False)

import matplotlib.pyplot as plt  # noqa: E402

fig, ax = plt.subplots(figsize=(7, 3.5))
ax.bar(frame["run"], frame["psi_min"] - frame["psi_low"])
ax.set_xlabel("run")
ax.set_ylabel("min psi - psi_low (J)")
ax.set_title("%s sweep: %d runs, %d violating" % (args.sweep, campaign.summary["runs"],
                                                   campaign.summary["violating_runs"]))
fig.savefig(os.path.join(args.out, "campaign.png"), dpi=100)
print("figure", os.path.join(args.out, "campaign.png"))
