"""Bar chart of benchmarks/results/perf_profile_<date>.csv (instructions per step by function,
before and after the contact-loop optimisation; callgrind, see doc/peers.md).

    /usr/bin/python3 benchmarks/perf_profile_plot.py benchmarks/results/perf_profile_2026-12-13.csv
"""
import csv
import sys

import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt

path = sys.argv[1]
rows = list(csv.DictReader(open(path)))
names = [r['function'] for r in rows]
before = [float(r['before_instr_per_step']) / 1e6 for r in rows]
after = [float(r['after_instr_per_step']) / 1e6 for r in rows]
fig, ax = plt.subplots(figsize=(8, 5))
y = range(len(rows))
ax.barh([i + 0.2 for i in y], before, height=0.4, label='before (c4734e4)')
ax.barh([i - 0.2 for i in y], after, height=0.4, label='after')
ax.set_yticks(list(y))
ax.set_yticklabels(names, fontsize=8)
ax.invert_yaxis()
ax.set_xlabel('million instructions per step (inclusive), 320 cubes, steps 2001-2101')
ax.legend()
fig.tight_layout()
out = path.rsplit('.', 1)[0] + '.png'
fig.savefig(out, dpi=120)
print('wrote', out)
