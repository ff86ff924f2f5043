#!/usr/bin/env python3
"""Summarise a bench_dist JSON run (Google Benchmark, --benchmark_repetitions with aggregates) as CSV:
one row per query, median ns per query of the kernel and of the textbook routine, their ratio
(kernel / textbook), and the hand-counted flops of each.  Usage: dist_summarize.py RUN.json > RUN.csv"""
import csv
import json
import sys

run = json.load(open(sys.argv[1]))
median = {b["run_name"]: b for b in run["benchmarks"] if b.get("aggregate_name") == "median"}
out = csv.writer(sys.stdout)
out.writerow(["query", "kernel_cpu_ns", "textbook_cpu_ns", "ratio_cpu", "kernel_real_ns", "textbook_real_ns", "ratio_real", "kernel_flops", "textbook_flops"])
for name in sorted({n[3:].rsplit("_", 1)[0] for n in median}):
    k, t = median[f"BM_{name}_Kernel"], median[f"BM_{name}_Textbook"]
    out.writerow([
        name, f"{k['cpu_time']:.2f}", f"{t['cpu_time']:.2f}", f"{k['cpu_time'] / t['cpu_time']:.2f}", f"{k['real_time']:.2f}", f"{t['real_time']:.2f}",
        f"{k['real_time'] / t['real_time']:.2f}", f"{k['flops']:.0f}", f"{t['flops']:.0f}"
    ])
