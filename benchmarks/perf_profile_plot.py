"""Bar chart of a callgrind profile's instructions per step by function, of two builds side by side
(CSV columns function, before_instr_per_step, after_instr_per_step; benchmarks/results/perf_profile.csv,
doc/benchmarks.md). Writes the PNG next to the CSV.

    /usr/bin/python3 benchmarks/perf_profile_plot.py benchmarks/results/perf_profile.csv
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
