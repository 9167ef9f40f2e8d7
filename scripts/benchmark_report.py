#!/usr/bin/python3
"""The report of one dataset of scripts/benchmark.sh: a Markdown table, curves and picture panels.

DATASET_DIR holds one match-batch output per method (e.g. injective-lm/, bijective-lbfgs/), each
with its collected.csv and one directory per pair. Written into DATASET_DIR:

  report.md                  the initial map and every method over the pairs finished by every
                             method: mean / median geodesic error and AUC (means over pairs),
                             mean conformal and area distortion (means over pairs), the mean
                             curvature error summed over each class (paper Table 1), iterations
                             and time; per-class tables when the pairs have classes
  curve_geodesic.png, curve_conformal.png, curve_area.png
                             cumulative curves pooled over those pairs (scripts/plot_curves.py)
  panel_<class>.png          per class, the first such pair: each method's panel.png
                             (target | initial | result) one above the other

  scripts/benchmark_report.py OUT/shrec07 --title "SHREC'07" [--methods injective-lm,bijective-lm]

Uses Debian's python3-matplotlib (hence /usr/bin/python3).
"""
import argparse
import csv
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def number(text):
    try:
        return float(text) if text not in ("", None) else None
    except ValueError:
        return None


def read_method(directory):
    path = os.path.join(directory, "collected.csv")
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def mean(values):
    values = [v for v in values if v is not None]
    return sum(values) / len(values) if values else None


def total(values):
    values = [v for v in values if v is not None]
    return sum(values) if values else None


def fmt(x, pattern="%.4g"):
    return "–" if x is None else pattern % x


def stage_value(row, stage, field):
    return number(row.get(f"{stage}_{field}"))


def summary_row(label, rows, stage, groups, with_solver_columns=True):
    cells = [label, str(len(rows))]
    cells.append(fmt(mean(stage_value(r, stage, "geodesic_mean") for r in rows)))
    cells.append(fmt(mean(stage_value(r, stage, "geodesic_median") for r in rows)))
    cells.append(fmt(mean(stage_value(r, stage, "geodesic_auc") for r in rows)))
    cells.append(fmt(mean(stage_value(r, stage, "conformal_mean") for r in rows)))
    cells.append(fmt(mean(stage_value(r, stage, "conformal_median") for r in rows)))
    cells.append(fmt(mean(stage_value(r, stage, "area_mean") for r in rows)))
    for g in groups:
        cells.append(fmt(total(stage_value(r, stage, "mean_curvature_error") for r in rows if r["group"] == g)))
    if with_solver_columns:
        cells.append(fmt(mean(number(r["iterations"]) for r in rows), "%.1f"))
        cells.append(fmt(mean(number(r["seconds_total"]) for r in rows), "%.1f"))
        cells.append(fmt(total(number(r["seconds_total"]) for r in rows), "%.0f"))
    else:
        cells += ["–", "–", "–"]
    return "| " + " | ".join(cells) + " |"


def plot(dataset_dir, methods, common, measure, title):
    first = methods[0]
    args = [f"initial={','.join(os.path.join(dataset_dir, first, p, 'evaluation', 'initial') for p in common)}"]
    for m in methods:
        args.append(f"{m}={','.join(os.path.join(dataset_dir, m, p, 'evaluation', 'result') for p in common)}")
    out = os.path.join(dataset_dir, f"curve_{measure}.png")
    r = subprocess.run(["/usr/bin/python3", os.path.join(HERE, "plot_curves.py"), "--measure", measure,
                        "--output", out, "--title", f"{title}: {measure}"] + args,
                       capture_output=True, text=True)
    if r.returncode != 0:
        print(f"benchmark_report: {measure} curve not drawn: {r.stderr.strip() or r.stdout.strip()}", file=sys.stderr)
        return None
    return os.path.basename(out)


def panel(dataset_dir, methods, pair, group):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.image as mpimg
    import matplotlib.pyplot as plt
    images = []
    for m in methods:
        path = os.path.join(dataset_dir, m, pair, "panel.png")
        if os.path.isfile(path):
            img = mpimg.imread(path)
            # Drop the white rows above and below the shapes (keep the width, so panes line up).
            content = (img[:, :, :3] < 0.97).any(axis=(1, 2)).nonzero()[0]
            if len(content):
                img = img[max(content[0] - 4, 0):content[-1] + 5]
            images.append((m, img))
    if not images:
        return None
    height = max(img.shape[0] for _, img in images)
    width = images[0][1].shape[1]
    fig_w = 9.0
    fig_h = fig_w * height / width * len(images) + 0.35 * len(images) + 0.3
    fig, axes = plt.subplots(len(images), 1, figsize=(fig_w, fig_h), dpi=110, squeeze=False)
    for ax, (m, img) in zip(axes[:, 0], images):
        ax.imshow(img)
        ax.set_axis_off()
        ax.set_title(f"{m}  (target | initial | result)", fontsize=9)
    fig.suptitle(f"{group}: {pair}", fontsize=10)
    fig.tight_layout()
    out = os.path.join(dataset_dir, f"panel_{group}.png")
    tmp = out + ".tmp.png"
    fig.savefig(tmp)
    plt.close(fig)
    os.replace(tmp, out)
    return os.path.basename(out)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dataset_dir")
    parser.add_argument("--title", default="")
    parser.add_argument("--methods", default="", help="comma-separated method directories (default: all)")
    args = parser.parse_args()
    d = args.dataset_dir
    title = args.title or os.path.basename(os.path.normpath(d))
    if args.methods:
        methods = [m for m in args.methods.split(",") if m]
    else:
        methods = sorted(m for m in os.listdir(d) if os.path.isfile(os.path.join(d, m, "collected.csv")))
    methods = [m for m in methods if os.path.isfile(os.path.join(d, m, "collected.csv"))]
    if not methods:
        sys.exit(f"benchmark_report: no method directory with collected.csv in {d}")
    tables = {m: read_method(os.path.join(d, m)) for m in methods}

    # Compare like with like: the pairs every method finished, in manifest order.
    order = [r["name"] for r in tables[methods[0]]]
    finished = {m: {r["name"] for r in rows if r["status"] == "finished"} for m, rows in tables.items()}
    common = [p for p in order if all(p in finished[m] for m in methods)]
    by_name = {m: {r["name"]: r for r in rows} for m, rows in tables.items()}
    groups = []
    for p in common:
        g = by_name[methods[0]][p]["group"] or "all"
        if g not in groups:
            groups.append(g)
    for m in methods:
        for p in common:
            by_name[m][p]["group"] = by_name[m][p]["group"] or "all"

    lines = [f"## {title}", ""]
    lines.append(f"{len(common)} of {len(order)} pairs finished by every method ({', '.join(methods)}); "
                 "all figures are over those pairs. Geodesic error is normalised by √(target area) "
                 "(dense ground truth on FAUST_r, the held-out landmarks on SHREC'07); mean, median and AUC "
                 "(area under the cumulative curve on [0, 0.25]) are means over pairs, as are the mean (and median) conformal "
                 "(σ1/σ2 + σ2/σ1 − 2) and mean area (|log a/â|) distortions — the conformal mean is dominated by "
                 "the few near-degenerate mapped triangles, the median is the typical triangle; the mean curvature error ‖PH̃ − H‖_X is "
                 "summed over each class (paper Table 1). Iterations and seconds (end to end, incl. evaluation) "
                 "are per pair; Σ s is the total.")
    for m in methods:
        problems = [f"{r['name']} ({r['status']})" for r in tables[m] if r["status"] not in ("finished", "not run")]
        not_run = sum(r["status"] == "not run" for r in tables[m])
        notes = ([f"{not_run} pair(s) not run"] if not_run else []) + problems
        if notes:
            lines.append(f"\n{m}: {', '.join(notes)}.")
    lines.append("")
    if common:
        header = ["map", "pairs", "geodesic mean", "geodesic median", "AUC", "conformal mean", "conformal median",
                  "area mean"]
        header += [f"Σ curvature error ({g})" for g in groups] + ["iterations", "s / pair", "Σ s"]
        lines.append("| " + " | ".join(header) + " |")
        lines.append("|" + "---|" * len(header))
        initial_rows = [by_name[methods[0]][p] for p in common]
        lines.append(summary_row(f"initial map ({methods[0]} runs)", initial_rows, "initial", groups, False))
        for m in methods:
            lines.append(summary_row(m, [by_name[m][p] for p in common], "result", groups))
        # Initial maps of the other methods, if they differ (they should not: same initializer).
        for m in methods[1:]:
            a = [stage_value(by_name[methods[0]][p], "initial", "geodesic_mean") for p in common]
            b = [stage_value(by_name[m][p], "initial", "geodesic_mean") for p in common]
            if any(x is not None and y is not None and abs(x - y) > 1e-9 for x, y in zip(a, b)):
                lines.append(summary_row(f"initial map ({m} runs)", [by_name[m][p] for p in common], "initial",
                                         groups, False))
        if len(groups) > 1:
            lines += ["", "Per class (geodesic mean, means over pairs):", ""]
            lines.append("| map | " + " | ".join(groups) + " |")
            lines.append("|" + "---|" * (len(groups) + 1))
            for label, m, stage in [("initial map", methods[0], "initial")] + [(m, m, "result") for m in methods]:
                cells = [fmt(mean(stage_value(by_name[m][p], stage, "geodesic_mean") for p in common
                                  if by_name[m][p]["group"] == g)) for g in groups]
                lines.append(f"| {label} | " + " | ".join(cells) + " |")
        lines += ["", "Per pair (geodesic mean, initial → result):", ""]
        lines.append("| pair | " + " | ".join(methods) + " |")
        lines.append("|" + "---|" * (len(methods) + 1))
        for p in common:
            cells = [f"{fmt(stage_value(by_name[m][p], 'initial', 'geodesic_mean'))} → "
                     f"{fmt(stage_value(by_name[m][p], 'result', 'geodesic_mean'))}" for m in methods]
            lines.append(f"| {p} | " + " | ".join(cells) + " |")

        images = []
        for measure in ("geodesic", "conformal", "area"):
            name = plot(d, methods, common, measure, title)
            if name:
                images.append(f"![{measure}]({name})")
        for g in groups:
            first = next(p for p in common if by_name[methods[0]][p]["group"] == g)
            name = panel(d, methods, first, g)
            if name:
                images.append(f"![{g}: {first}]({name})")
        lines += ["", "Cumulative curves (pooled over the pairs) and one picture panel per class:", ""]
        lines += [" ".join(images[:3]), ""] + [x for img in images[3:] for x in (img, "")]
    report = "\n".join(lines) + "\n"
    tmp = os.path.join(d, "report.md.tmp")
    with open(tmp, "w") as f:
        f.write(report)
    os.replace(tmp, os.path.join(d, "report.md"))
    print(f"wrote {os.path.join(d, 'report.md')}")


if __name__ == "__main__":
    main()
