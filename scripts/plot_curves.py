#!/usr/bin/python3
"""Cumulative error curves of several maps, like Fig. 9 and 11 of the paper.

Each curve is LABEL=DIR[,DIR...]: evaluation directories written by `evaluate` (or by `match`).
Several directories under one label (one per shape pair of a dataset) are pooled: their curves
are averaged with weights equal to the number of points (or triangles) each one measured, which
equals the cumulative curve of all points of the dataset together.

  scripts/plot_curves.py --measure geodesic --output fig.png \
      initial=runs/000_001/initial,runs/000_004/initial  result=runs/000_001/result,runs/000_004/result

Measures: geodesic (x = geodesic error / sqrt(target area)), conformal, area.
Uses Debian's python3-matplotlib (hence /usr/bin/python3, not a virtualenv's python).
"""
import argparse
import csv
import json
import os
import sys

MEASURES = {
    "geodesic": ("geodesic_error_curve.csv", "geodesic_error", "Geodesic error"),
    "conformal": ("conformal_distortion_curve.csv", "conformal_distortion", "Conformal distortion"),
    "area": ("area_distortion_curve.csv", "area_distortion", "Area distortion"),
}


def read_curve(directory, measure):
    csv_name, key, _ = MEASURES[measure]
    path = os.path.join(directory, csv_name)
    if not os.path.isfile(path):
        sys.exit(f"plot_curves: {path} not found (was {directory} evaluated with ground truth?)")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    x = [float(r["threshold"]) for r in rows]
    y = [float(r["fraction"]) for r in rows]
    weight = 1.0
    summary = os.path.join(directory, "summary.json")
    if os.path.isfile(summary):
        with open(summary) as f:
            weight = float(json.load(f).get(key, {}).get("count", 1) or 1)
    return x, y, weight


def pooled_curve(directories, measure):
    xs, total, weight_sum = None, None, 0.0
    for d in directories:
        x, y, w = read_curve(d, measure)
        if xs is None:
            xs, total = x, [0.0] * len(y)
        elif len(x) != len(xs) or any(abs(a - b) > 1e-12 for a, b in zip(x, xs)):
            sys.exit(f"plot_curves: {d} uses different thresholds from the other curves of its label")
        total = [t + w * v for t, v in zip(total, y)]
        weight_sum += w
    return xs, [t / weight_sum for t in total]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("curves", nargs="+", metavar="LABEL=DIR[,DIR...]")
    parser.add_argument("--measure", choices=sorted(MEASURES), default="geodesic")
    parser.add_argument("--output", required=True, help="image file (.png, .pdf, .svg)")
    parser.add_argument("--title", default="")
    parser.add_argument("--xmax", type=float, default=None,
                        help="right end of the x axis (default: where every curve has reached 99%%, "
                             "plus a fifth, so that curves that saturate early stay apart)")
    args = parser.parse_args()
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.exit("plot_curves: matplotlib is missing (Debian: apt-get install python3-matplotlib; "
                 "run with /usr/bin/python3)")

    fig, ax = plt.subplots(figsize=(5, 4), dpi=150)
    right = 0.0
    for item in args.curves:
        if "=" not in item:
            sys.exit(f"plot_curves: '{item}' is not LABEL=DIR[,DIR...]")
        label, dirs = item.split("=", 1)
        directories = [d for d in dirs.split(",") if d]
        x, y = pooled_curve(directories, args.measure)
        ax.plot(x, [100.0 * v for v in y], label=f"{label} ({len(directories)})" if len(directories) > 1 else label)
        reached = [xi for xi, yi in zip(x, y) if yi >= 0.99]
        right = max(right, min(x[-1], 1.2 * reached[0]) if reached else x[-1])
    ax.set_xlabel(MEASURES[args.measure][2])
    ax.set_ylabel("% of points" if args.measure == "geodesic" else "% of triangles")
    ax.set_ylim(0, 100)
    ax.set_xlim(left=0, right=args.xmax if args.xmax else (right if right > 0 else None))
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower right")
    if args.title:
        ax.set_title(args.title)
    fig.tight_layout()
    tmp = args.output + ".tmp" + os.path.splitext(args.output)[1]
    fig.savefig(tmp)
    os.replace(tmp, args.output)
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
