#!/usr/bin/env python3
"""Markdown tables of benchmarks/noniso_targets.sh: per pair, then per class (SHREC'07: Σ curvature
error, mean area, Σ flips, mean geodesic error; TOSCA: means), initial / elastic / harmonic.
   noniso_targets_table.py OUT_DIR [CONFIG ...]   (configs default: elastic harmonic)"""
import json
import os
import sys

out = sys.argv[1]
configs = sys.argv[2:] or ["elastic", "harmonic"]


def measures(e):
    return {"geo": e["geodesic_error"]["mean"], "curv": e["mean_curvature_error"],
            "flips": e["flipped_triangles"], "area": e["area_distortion"]["mean"]}


rows = {}  # pair -> {"initial": m, cfg: m, "s_" + cfg: seconds}
for pair in sorted(os.listdir(out)):
    for cfg in configs:
        path = os.path.join(out, pair, cfg, "summary.json")
        if not os.path.exists(path):
            continue
        s = json.load(open(path))
        r = rows.setdefault(pair, {})
        r.setdefault("initial", measures(s["evaluation"]["initial"]))
        r[cfg] = measures(s["evaluation"]["result"])
        r["s_" + cfg] = s["seconds_total"]
        r["it_" + cfg] = s["iterations"]


def cells(r, key, fmt):
    return " / ".join(fmt % r[c][key] if c in r else "–" for c in ["initial"] + configs)


print("| pair | geodesic mean | Σ curvature (elastic ratio) | flipped | area mean | s |")
print("|---|---|---|---|---|---|")
for pair, r in rows.items():
    ratio = " (%.3f)" % (r["elastic"]["curv"] / r["initial"]["curv"]) if "elastic" in r else ""
    print("| %s | %s | %s%s | %s | %s | %s |" % (
        pair, cells(r, "geo", "%.4f"), cells(r, "curv", "%.2f"), ratio, cells(r, "flips", "%d"),
        cells(r, "area", "%.3f"), " / ".join("%.0f" % r["s_" + c] for c in configs if c in r)))

print()
print("| class (pairs) | Σ curvature: initial → elastic (ratio) / harmonic | area mean: initial / "
      "elastic / harmonic | Σ flipped | geodesic mean |")
print("|---|---|---|---|---|")
classes = {}
for pair, r in rows.items():
    classes.setdefault(pair.split("-")[0] if not pair.startswith(("man", "woman")) else "tosca",
                       []).append((pair, r))
for cls, members in classes.items():
    done = [r for _, r in members if all(c in r for c in configs)]
    if not done:
        continue
    stages = ["initial"] + configs
    tot = {c: {k: sum(r[c][k] for r in done) for k in ("geo", "curv", "flips", "area")}
           for c in stages}
    n = len(done)
    names = ", ".join(p.split("-", 1)[1] for p, r in members if all(c in r for c in configs))
    ratio = tot["elastic"]["curv"] / tot["initial"]["curv"] if "elastic" in tot else float("nan")
    curv = "%.2f → %s (%.3f)" % (tot["initial"]["curv"], " / ".join(
        "%.2f" % tot[c]["curv"] for c in configs), ratio)
    print("| %s (%s) | %s | %s | %s | %s |" % (
        cls, names, curv, " / ".join("%.3f" % (tot[c]["area"] / n) for c in stages),
        " / ".join("%d" % tot[c]["flips"] for c in stages),
        " / ".join("%.4f" % (tot[c]["geo"] / n) for c in stages)))
