"""Plot a bench_threads run (results/threads.json unless a path is given): the
2-thread speed-up of each variant and scene, and ns per pair-step on 1 and 2 threads of each variant
(first scene; median of the quiet repetitions, dots: every repetition). Writes the PNG next to the JSON."""
import json
import os
import sys
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
path = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "results", "threads.json")
if not os.path.exists(path):
    sys.exit("plot_threads.py: no %s: run bench_threads first" % path)
run = json.load(open(path))
summary = run["summary"]
# variant: (speed-up key, 1-thread key, 2-thread key)
variants = {
    "own": ("speedup", "nsOwn1", "nsOwn2"),
    "alternating": ("speedupAlternating", "nsOwn1", "nsAlternating2"),
    "bodies": ("speedupBodies", "nsBodies1", "nsBodies2"),
    "forces": ("speedupForces", "nsForces1", "nsForces2"),
    "forces-padded": ("speedupForcesPadded", "nsForcesPadded1", "nsForcesPadded2")
}
names = list(variants)
fig, (ax_up, ax_ns) = plt.subplots(1, 2, figsize=(11, 3.8))
width = 0.8 / len(summary)
for k, s in enumerate(summary):
    xs = [i + (k - (len(summary) - 1) / 2) * width for i in range(len(names))]
    ups = [s[variants[v][0]] for v in names]
    ax_up.bar(xs, ups, width * 0.95, color=f"C{k}", label=s["scene"])
    for x, u in zip(xs, ups):
        ax_up.annotate(f"×{u:.2f}", (x, u), ha="center", va="bottom", fontsize=7)
ax_up.axhline(2, color="gray", ls=":", lw=1)
ax_up.axhline(1.8, color="C3", ls="--", lw=0.8, label="target ×1.8")
ax_up.set_xticks(range(len(names)))
ax_up.set_xticklabels(names, fontsize=8)
ax_up.set_ylim(0, 2.5)
ax_up.set_ylabel("speed-up, 2 threads against 1")
ax_up.legend(fontsize=7, loc="lower left")
pp = sorted(s["pingPongNs"] for s in summary)
ax_up.set_title(f"cache-line ping-pong round trip {pp[len(pp) // 2]:.0f} ns (median, same run)", fontsize=9)
first = summary[0]
for k, threads in enumerate((1, 2)):
    xs = [i + (k - 0.5) * 0.38 for i in range(len(names))]
    ax_ns.bar(xs, [first[variants[v][1 + k]] for v in names], 0.36, color=f"C{k + 2}", label=f"{threads} thread{'s' if threads > 1 else ''}")
    for x, v in zip(xs, names):
        label = "own" if v == "alternating" and threads == 1 else v
        reps = [r["nsPerPairStep"] for r in run["rows"] if r["scene"] == first["scene"] and r["threads"] == threads and r["variant"] == label]
        ax_ns.plot([x] * len(reps), reps, "k.", ms=3)
ax_ns.set_xticks(range(len(names)))
ax_ns.set_xticklabels(names, fontsize=8)
ax_ns.set_ylabel("ns per pair-step (wall / pairs)")
ax_ns.set_ylim(bottom=0)
ax_ns.legend(fontsize=7, loc="lower left")
ax_ns.set_title(f"{first['scene']}: {run['pairs']} touching pairs, {run['steps']} steps, {run['reps']} reps", fontsize=9)
fig.suptitle("Narrow phase (FeatureContactFinder, kept terms) on std::threads, alone and with YADE's kinds of sharing", fontsize=10)
fig.tight_layout()
fig.savefig(os.path.splitext(path)[0] + ".png", dpi=110)
print("wrote", os.path.splitext(path)[0] + ".png")
