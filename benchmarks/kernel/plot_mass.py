"""Plot results/mass_nonconvex.csv (from `bench_mass --csv`): run time and error against relTol."""
import csv
import os
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
rows = list(csv.DictReader(open(os.path.join(here, "results", "mass_nonconvex.csv"))))
shapes = [s for s in dict.fromkeys(r["shape"] for r in rows) if not s.startswith("convex")]
fig, (ax_err, ax_time) = plt.subplots(1, 2, figsize=(11, 4.2))
for i, s in enumerate(shapes):
    rs = [r for r in rows if r["shape"] == s]
    tol = [float(r["relTol"]) for r in rs]
    colour = f"C{i}"
    ax_err.loglog(tol, [float(r["estimatedRelError"]) for r in rs], "-", color=colour, label=f"{s}: estimate")
    ax_err.loglog(tol, [max(float(r["trueVolumeRelError"]), 1e-16) for r in rs], "o", color=colour, label=f"{s}: true (volume)")
    ax_err.loglog(tol, [max(float(r["trueInertiaRelError"]), 1e-16) for r in rs], "x", color=colour, label=f"{s}: true (inertia)")
    ax_time.loglog([float(r["seconds"]) for r in rs], [float(r["trueVolumeRelError"]) for r in rs], "o-", color=colour, label=s)
ax_err.loglog([1e-8, 1e-2], [1e-8, 1e-2], "k:", label="relTol")
ax_err.set_xlabel("relTol")
ax_err.set_ylabel("relative error")
ax_err.invert_xaxis()
ax_err.legend(fontsize=6)
ax_time.set_xlabel("run time [s] (one core)")
ax_time.set_ylabel("true relative volume error")
ax_time.legend(fontsize=7)
convex = [r for r in rows if r["shape"].startswith("convex")]
if convex:
    ax_time.set_title(f"exact convex path, 300 faces: {float(convex[0]['seconds']) * 1e3:.2f} ms", fontsize=8)
fig.suptitle("Adaptive mass properties of non-convex spheropolytopes")
fig.tight_layout()
fig.savefig(os.path.join(here, "results", "mass_nonconvex.png"), dpi=120)
