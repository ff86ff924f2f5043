"""Plot a bench_threads run (results/threads_<date>.json, the newest one unless a path is given):
ns per pair-step on 1 and 2 threads, own or swapped slices (median and each repetition), and the
speed-ups per scene.
Writes the PNG next to the JSON."""
import glob
import json
import os
import sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
runs = sys.argv[1:] or sorted(glob.glob(os.path.join(here, "results", "threads_*.json")))
if not runs:
    sys.exit("plot_threads.py: no results/threads_*.json: run bench_threads first")
path = runs[-1]
run = json.load(open(path))
summary = run["summary"]
scenes = [s["scene"] for s in summary]
fig, (ax_ns, ax_up) = plt.subplots(1, 2, figsize=(9, 3.6))
modes = ((1, False, "nsPerPairStep1", "1 thread"), (2, False, "nsPerPairStep2", "2 threads, own slices"),
         (2, True, "nsPerPairStep2Alternating", "2 threads, slices swapped every step"))
for k, (threads, alternating, key, label) in enumerate(modes):
    xs = [i + (k - 1) * 0.27 for i in range(len(scenes))]
    ax_ns.bar(xs, [s[key] for s in summary], 0.25, color=f"C{k}", label=label)
    for x, scene in zip(xs, scenes):
        reps = [r["nsPerPairStep"] for r in run["rows"] if r["scene"] == scene and r["threads"] == threads and r["alternating"] == alternating]
        ax_ns.plot([x] * len(reps), reps, "k.", ms=4)
ax_ns.set_xticks(range(len(scenes)))
ax_ns.set_xticklabels(scenes)
ax_ns.set_ylabel("ns per pair-step (wall / pairs)")
ax_ns.set_ylim(bottom=0)
ax_ns.legend(fontsize=7, loc="upper left")
ax_ns.set_title(f"{run['pairs']} touching pairs, {run['steps']} steps, {run['reps']} reps (dots)", fontsize=9)
for k, (key, label) in enumerate((("speedup", "own slices"), ("speedupAlternating", "slices swapped every step"))):
    xs = [i + (k - 0.5) * 0.38 for i in range(len(scenes))]
    ax_up.bar(xs, [s[key] for s in summary], 0.36, color=f"C{k + 1}", label=label)
    for x, s in zip(xs, summary):
        ax_up.annotate(f"×{s[key]:.2f}", (x, s[key]), ha="center", va="bottom", fontsize=8)
ax_up.axhline(2, color="gray", ls=":", label="ideal")
ax_up.axhline(1.8, color="C3", ls="--", lw=0.8, label="target ×1.8")
ax_up.set_xticks(range(len(scenes)))
ax_up.set_xticklabels(scenes)
ax_up.set_ylabel("speed-up, 2 threads against 1")
ax_up.set_ylim(0, 2.6)
ax_up.legend(fontsize=7, loc="upper left")
pp = sorted(s["pingPongNs"] for s in summary)
ax_up.set_title(f"cache-line ping-pong round trip {pp[len(pp) // 2]:.0f} ns (same run)", fontsize=9)
fig.suptitle("Narrow phase alone (FeatureContactFinder, kept terms), std::threads", fontsize=10)
fig.tight_layout()
fig.savefig(os.path.splitext(path)[0] + ".png", dpi=110)
print("wrote", os.path.splitext(path)[0] + ".png")
