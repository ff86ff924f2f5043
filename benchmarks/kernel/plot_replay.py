"""Plot a bench_replay result (results/replay.json by default): the narrow phase's time per step on the
cube pile's trajectory, split into searches and replays, for each caching mode, next to the YADE
InteractionLoop of the timed run the poses came from.

    /usr/bin/python3 benchmarks/kernel/plot_replay.py [benchmarks/kernel/results/replay.json]
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
path = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "results", "replay.json")
data = json.load(open(path))
rows = data["rows"]
names = [r["mode"] for r in rows]
search = [1e-3 * r["searchesPerStep"] * r["nsPerSearch"] for r in rows]
replay = [1e-3 * r["replaysPerStep"] * r["nsPerReplay"] for r in rows]
total = [r["usPerStep"] for r in rows]
fig, ax = plt.subplots(figsize=(7, 4))
x = range(len(rows))
ax.bar(x, search, color="C1", label="searches (timed pass)")
ax.bar(x, replay, bottom=search, color="C0", label="replays of kept terms (timed pass)")
ax.plot(x, total, "k_", markersize=30, mew=2, label="whole trajectory, median (no clock per call)")
for i, r in enumerate(rows):
    ax.text(i, total[i] * 1.03, "x%.2f%s" % (r["speedUp"], "" if r["sameAsFresh"] else " DIFFERENT"), ha="center", fontsize=8)
loop = 1e6 * data.get("yadeLoopSecondsPerStep", 0)
if loop > 0:
    ax.axhline(loop, color="C3", ls="--", label="YADE InteractionLoop, timed run (%.0f us/step)" % loop)
ax.set_ylim(0, 1.35 * max(total + [a + b for a, b in zip(search, replay)] + [loop]))
ax.set_xticks(list(x))
ax.set_xticklabels(names)
ax.set_ylabel("narrow phase [us/step]")
ax.set_title("320-cube pile, %d steps, %d pairs: the narrow phase alone" % (data["steps"], data["pairs"]), fontsize=9)
ax.legend(fontsize=7, loc="upper right", ncol=2)
out = os.path.splitext(path)[0] + ".png"
fig.tight_layout()
fig.savefig(out, dpi=110)
print("wrote", out)
