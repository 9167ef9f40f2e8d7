#!/usr/bin/env python3
"""Markdown tables of benchmarks/noniso_targets.sh: per pair, per SHREC'07 class (Σ curvature
error, mean area, Σ flips, mean geodesic error) and TOSCA (per pair and the mean); every cell lists
initial / CONFIG ... in the order given. Flip cells read "flips (large)": the large ones are the
flipped triangles of at least 1 % of their rest area (flipped_large_triangles); runs written
before that key existed show the flips alone.
   noniso_targets_table.py OUT_DIR [CONFIG ...]   (default: elastic harmonic; a CONFIG is a run
   directory name under OUT_DIR/<pair>/, e.g. a symlink to another run of the same initial maps)"""
import json
import os
import sys

out = sys.argv[1]
configs = sys.argv[2:] or ["elastic", "harmonic"]
stages = ["initial"] + configs


def measures(e):
    return {"geo": e["geodesic_error"]["mean"], "curv": e["mean_curvature_error"],
            "flips": e["flipped_triangles"], "large": e.get("flipped_large_triangles"),
            "area": e["area_distortion"]["mean"]}


def flips(m, fmt="%d"):  # "flips (large)", or the flips alone without the large count
    return fmt % m["flips"] + ("" if m.get("large") is None else " (" + fmt % m["large"] + ")")


def total(ms, key):  # Σ over ms; None when a run lacks the key (the large flips)
    values = [m[key] for m in ms]
    return None if any(v is None for v in values) else sum(values)


rows = {}  # pair -> {stage: measures, "s": {config: seconds}}
for pair in sorted(os.listdir(out)):
    for cfg in configs:
        path = os.path.join(out, pair, cfg, "summary.json")
        if not os.path.exists(path):
            continue
        s = json.load(open(path))
        r = rows.setdefault(pair, {"s": {}})
        r.setdefault("initial", measures(s["evaluation"]["initial"]))
        r[cfg] = measures(s["evaluation"]["result"])
        r["s"][cfg] = s["seconds_total"]
complete = {p: r for p, r in rows.items() if all(c in r for c in configs)}


def joined(values, fmt):
    return " / ".join(fmt % v for v in values)


def with_ratio(values, fmt):  # initial → a (ratio) / b (ratio) ...
    return fmt % values[0] + " → " + " / ".join(
        fmt % v + " (%.3f)" % (v / values[0]) for v in values[1:])


print("Per pair (" + " / ".join(stages) + "):\n")
print("| pair | geodesic mean | curvature error (ratio) | flipped (large) | area mean | s |")
print("|---|---|---|---|---|---|")
for pair, r in rows.items():
    def per_run(key, fmt):
        return " / ".join(fmt % r[c][key] if c in r else "–" for c in stages)

    curv = "%.2f → " % r["initial"]["curv"] + " / ".join(
        "%.2f (%.3f)" % (r[c]["curv"], r[c]["curv"] / r["initial"]["curv"]) if c in r else "–"
        for c in configs)
    print("| %s | %s | %s | %s | %s | %s |" % (
        pair, per_run("geo", "%.4f"), curv, " / ".join(flips(r[c]) if c in r else "–" for c in stages),
        per_run("area", "%.3f"),
        " / ".join("%.0f" % r["s"][c] if c in r else "–" for c in configs)))

print("\nSHREC'07 (Σ over the pairs named; area and geodesic error are means over them):\n")
print("| class (pairs) | Σ curvature error (ratio) | area mean | Σ flipped (large) | geodesic mean |")
print("|---|---|---|---|---|")
classes = {}
for pair, r in rows.items():
    if not pair.startswith(("man", "woman")):
        classes.setdefault(pair.split("-")[0], []).append((pair, r))
for cls, members in classes.items():
    # Σ over the pairs with every run; a class where none has every run: "–" for the runs missing
    full = [(p, r) for p, r in members if all(c in r for c in configs)]
    members = full or members
    have = [c for c in stages if all(c in r for _, r in members)]
    n = len(members)
    tot = {c: {k: total([r[c] for _, r in members], k)
               for k in ("geo", "curv", "flips", "large", "area")}
           for c in have}

    def cell(key, fmt, scale=1.0):
        return " / ".join(fmt % (tot[c][key] * scale) if c in tot else "–" for c in stages)

    curv = "%.2f → " % tot["initial"]["curv"] + " / ".join(
        "%.2f (%.3f)" % (tot[c]["curv"], tot[c]["curv"] / tot["initial"]["curv"]) if c in tot
        else "–" for c in configs)
    print("| %s (%s) | %s | %s | %s | %s |" % (
        cls, ", ".join(p.split("-", 1)[1] for p, _ in members), curv, cell("area", "%.3f", 1 / n),
        " / ".join(flips(tot[c]) if c in tot else "–" for c in stages), cell("geo", "%.4f", 1 / n)))

tosca = [(p, r) for p, r in complete.items() if p.startswith(("man", "woman"))]  # every run
if tosca:
    print("\nTOSCA man ↔ woman:\n")
    print("| pair | geodesic mean (ratio) | flipped (large) | curvature error | area mean |")
    print("|---|---|---|---|---|")
    mean = {c: {k: None if total([r[c] for _, r in tosca], k) is None
                else total([r[c] for _, r in tosca], k) / len(tosca)
                for k in ("geo", "curv", "flips", "large", "area")}
            for c in stages}
    for pair, r in tosca + [("mean (%d pairs)" % len(tosca), mean)]:
        print("| %s | %s | %s | %s | %s |" % (
            pair, with_ratio([r[c]["geo"] for c in stages], "%.4f"),
            " / ".join(flips(r[c], "%.0f") for c in stages),
            joined([r[c]["curv"] for c in stages], "%.2f"),
            joined([r[c]["area"] for c in stages], "%.3f")))
