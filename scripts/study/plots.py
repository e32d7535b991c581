# Plots of the accuracy-vs-time study (matplotlib, headless): rendered-image MSSIM and ground-truth
# RMSE against compression time, compression ratio and decode rate, one panel per material, each
# knob in its own marker, the Pareto front (no other point better on both axes) drawn as a line.
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

# (file, x column, x label, x larger is better, log x)
AXES = [("compress_time", "compress_s", "compression time [s]", False, True),
        ("ratio", "ratio", "compression ratio (raw : file)", True, True),
        # per CPU-second of the bench process (PoCL's threads included): the machine is shared, and
        # wall-clock rates of the same file moved 5x with the load of other jobs
        ("decode_rate", "decode_evals_per_cpu_s", "decode rate [evaluations per CPU-second, random queries]", True, True)]
# (name suffix, column, label, larger is better)
QUALITIES = [("mssim", "mssim", "MSSIM of the rendered images", True),
             # inside the measured elevations: beyond them clamping, not the knobs, decides the value
             ("truth", "truth_rmse_inside", "RMSE vs. ground truth (onion grid, measured range)", False)]
# one marker per knob of scripts/study/sweep.py (14 with default and pca)
MARKERS = "osD^v<>pXh*Pd8"
COLORS = matplotlib.colormaps["tab20"]


def pareto(points, x_up, y_up):
    """Indices of the non-dominated (x, y) points, sorted by x."""
    sx = 1 if x_up else -1
    sy = 1 if y_up else -1
    front = []
    for i, (x, y) in enumerate(points):
        dominated = any(sx * x2 >= sx * x and sy * y2 >= sy * y and (x2, y2) != (x, y) for x2, y2 in points)
        if not dominated:
            front.append(i)
    return sorted(front, key=lambda i: points[i][0])


def figure(rows, xcol, xlabel, x_up, logx, ycol, ylabel, y_up, path):
    materials = sorted({r["material"] for r in rows})
    knobs = sorted({r["knob"] for r in rows})
    cols = 2 if len(materials) > 1 else 1
    lines = (len(materials) + cols - 1) // cols
    fig, axes = plt.subplots(lines, cols, figsize=(6.4 * cols, 4.6 * lines), squeeze=False)
    for ax, material in zip(axes.flat, materials):
        mine = [r for r in rows if r["material"] == material]
        for j, knob in enumerate(knobs):
            sel = [r for r in mine if r["knob"] == knob]
            if not sel:
                continue
            ax.scatter([r[xcol] for r in sel], [r[ycol] for r in sel], marker=MARKERS[j % len(MARKERS)],
                       color=COLORS(j % 20), s=36, alpha=0.85)
            for r in sel:
                if knob != "default":
                    ax.annotate(str(r["value"]), (r[xcol], r[ycol]), fontsize=6, xytext=(3, 2),
                                textcoords="offset points")
        xy = [(r[xcol], r[ycol]) for r in mine]
        front = pareto(xy, x_up, y_up)
        ax.plot([xy[i][0] for i in front], [xy[i][1] for i in front], "k--", lw=1)
        ax.scatter([xy[i][0] for i in front], [xy[i][1] for i in front], facecolors="none", edgecolors="k",
                   s=110, lw=1)
        xs = [x for x, _ in xy]
        if logx and min(xs) > 0 and max(xs) / min(xs) > 3:  # a log axis over less spreads no ticks
            ax.set_xscale("log")
        if ycol.startswith("truth_rmse"):
            ax.set_yscale("log")
        ax.set_title(material)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.grid(True, which="both", alpha=0.3)
    for ax in list(axes.flat)[len(materials):]:
        ax.axis("off")
    # one legend for all panels: every knob keeps its marker and colour across materials
    handles = [Line2D([], [], ls="", marker=MARKERS[j % len(MARKERS)], color=COLORS(j % 20), label=k)
               for j, k in enumerate(knobs)]
    handles.append(Line2D([], [], ls="--", color="k", marker="o", mfc="none", label="Pareto front"))
    fig.legend(handles=handles, loc="lower center", ncol=min(8, len(handles)), fontsize=8)
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    plt.close(fig)
    os.replace(tmp, path)


def write_all(rows, out_dir):
    os.makedirs(out_dir, exist_ok=True)
    written = []
    for name, xcol, xlabel, x_up, logx in AXES:
        if xcol == "compress_s" and all(r.get("compress_cpu_s") not in (None, "") for r in rows):
            # CPU seconds of the compressor process: wall-clock times moved 2x with the load
            xcol, xlabel = "compress_cpu_s", "compression time [CPU s of the compressor process]"
        for qname, ycol, ylabel, y_up in QUALITIES:
            path = os.path.join(out_dir, f"{qname}_vs_{name}.png")
            figure(rows, xcol, xlabel, x_up, logx, ycol, ylabel, y_up, path)
            written.append(path)
    return written
