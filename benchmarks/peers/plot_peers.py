"""Plot LAMMPS / ours ratios from benchmarks/peers/cubes.py results (peers_*.csv), one bar pair
(per step, per contact) for each window, time step and LAMMPS skin, against issue 8's target (35)
and the figure quoted there for the fastest spheropolyhedron code known (17).

    /usr/bin/python3 benchmarks/peers/plot_peers.py OUT.png RESULT.csv [RESULT.csv ...]
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main():
    if len(sys.argv) < 3 or not sys.argv[1].endswith(".png"):
        sys.exit("usage: plot_peers.py OUT.png RESULT.csv [RESULT.csv ...]")
    labels, perStep, perContact = [], [], []
    for path in sys.argv[2:]:
        for r in csv.DictReader(open(path)):
            if r["code"] != "yade" or not r["ratioLammpsPerStep"]:
                continue
            labels.append("%s %s\nsteps %s\ndt %s, skin %s" %
                          (r["shape"], "forming" if r["window"].startswith("2000") else "settled", r["window"], r["dt"], r["lammpsSkin"]))
            perStep.append(float(r["ratioLammpsPerStep"]))
            perContact.append(float(r["ratioLammpsPerContact"]))
    fig, ax = plt.subplots(figsize=(max(6, 1.3 * len(labels)), 4.2))
    x = range(len(labels))
    ax.bar([i - 0.2 for i in x], perStep, 0.4, label="per step")
    ax.bar([i + 0.2 for i in x], perContact, 0.4, label="per contact (each code's own count)")
    for i in x:
        ax.text(i - 0.2, perStep[i] + 0.8, "%.1f" % perStep[i], ha="center", fontsize=7)
    ax.axhline(35, color="C3", ls="--", label="target x35")
    ax.axhline(17, color="0.5", ls=":", label="fastest code known to the issue, x17")
    ax.set_xticks(list(x))
    ax.set_xticklabels(labels, fontsize=7)
    ax.set_ylabel("LAMMPS time / our time")
    ax.set_title("320 rounded bodies (cubes, tetrahedra):\nLAMMPS body/rounded/polyhedron against ours (1 core each)", fontsize=9)
    ax.set_ylim(0, 1.3 * max(perStep + perContact + [35]))  # room for the legend above the bars
    ax.legend(fontsize=7, loc="upper right", ncol=2)
    fig.tight_layout()
    fig.savefig(sys.argv[1], dpi=110)
    print("wrote", sys.argv[1])


main()
