# Plots and the summary table of the rate-distortion mode (rd.py): per material, rendered PSNR
# against bytes for every codec, and a table pairing each MLVQ and factor file with the PCA of its size.
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def write_all(rows, out_dir):
    os.makedirs(out_dir, exist_ok=True)
    written = []
    for material in sorted({r["material"] for r in rows}):
        mine = [r for r in rows if r["material"] == material]
        fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
        for codec, style in (("mlvq", "o-"), ("factor", "^-"), ("pca", "s--")):
            sel = sorted((r for r in mine if r["codec"] == codec and "unreachable" not in r), key=lambda r: r["bytes"])
            for ax, col, label in ((axes[0], "psnr", "rendered PSNR [dB]"), (axes[1], "onion_rel_rmse",
                                                                               "relative RMSE vs onionBTF")):
                if sel:
                    ax.plot([r["bytes"] for r in sel], [r[col] for r in sel], style, label=codec.upper())
                ax.set_xscale("log")
                ax.set_xlabel("file bytes")
                ax.set_ylabel(label)
                ax.grid(True, which="both", alpha=0.3)
        periodic = "periodic" if mine[0]["periodic"] else "non-periodic"
        fig.suptitle(f"{material} ({periodic}, {mine[0]['side']}x{mine[0]['side']} texels): against the onionBTF")
        axes[0].legend()
        path = os.path.join(out_dir, f"rd-{material}.png")
        fig.tight_layout()
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)
    return written


def write_summary(rows, path, seconds):
    lines = ["# Rate-distortion: MLVQ and the factor codec against PCA at equal bytes", "",
             f"{len(rows)} files, {seconds:.0f} s. Quality against the uncompressed onionBTF.", "",
             "| material | codec and setting | bytes | ratio | PSNR codec / PCA [dB] | ΔPSNR | MSSIM codec / PCA | "
             "rel. RMSE codec / PCA | truth RMSE codec / PCA | compress CPU s codec / PCA | 4D evals/s codec / PCA |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    by_point = {r["point"]: r for r in rows}
    coded = sorted((r for r in rows if r["codec"] != "pca"), key=lambda r: (r["material"], r["codec"], r["bytes"]))
    for m in coded:
        p = by_point.get(m["point"].replace(f"-{m['codec']}-", "-pca-"))
        if not p:
            continue
        if "unreachable" in p:
            lines.append(f"| {m['material']} | {m['codec']} {m['setting']} | {m['bytes']:,} | 1:{m['ratio']:.1f} | "
                         f"{m['psnr']:.2f} / — | PCA cannot be this small | {m['mssim']:.4f} / — | "
                         f"{m['onion_rel_rmse']:.4f} / — | {m['truth_rmse']:.4g} / — | {m['compress_cpu_s']:.1f} / — | "
                         f"{m['decode_4d_evals_per_s']:.3g} / — |")
            continue
        lines.append(f"| {m['material']} | {m['codec']} {m['setting']} | {m['bytes']:,} | 1:{m['ratio']:.1f} | "
                     f"{m['psnr']:.2f} / {p['psnr']:.2f} | {m['psnr'] - p['psnr']:+.2f} | "
                     f"{m['mssim']:.4f} / {p['mssim']:.4f} | {m['onion_rel_rmse']:.4f} / {p['onion_rel_rmse']:.4f} | "
                     f"{m['truth_rmse']:.4g} / {p['truth_rmse']:.4g} | {m['compress_cpu_s']:.1f} / {p['compress_cpu_s']:.1f} | "
                     f"{m['decode_4d_evals_per_s']:.3g} / {p['decode_4d_evals_per_s']:.3g} |")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def read_csv(paths):
    """Rows of one or more rd.csv files (several runs, e.g. materials run apart), typed again."""
    import csv
    rows = []
    for path in paths:
        with open(path, newline="") as f:
            for r in csv.DictReader(f):
                for k, v in list(r.items()):
                    if v in ("", None):
                        del r[k]
                    elif k in ("bytes",):
                        r[k] = int(float(v))
                    elif k == "periodic":
                        r[k] = v == "True"
                    elif k == "side":
                        r[k] = int(v)
                    elif k not in ("material", "codec", "setting", "file", "unreachable"):
                        r[k] = float(v)
                r["point"] = f"{r['material']}-{r['codec']}-{r['setting'].split()[-1]}"
                rows.append(r)
    return rows


if __name__ == "__main__":
    # rd_plots.py OUT_DIR RD.csv... : plots and summary of the joined runs into OUT_DIR
    import sys
    out, csvs = sys.argv[1], sys.argv[2:]
    rows = read_csv(csvs)
    write_all(rows, out)
    write_summary(rows, os.path.join(out, "summary.md"), 0)
    print(f"rd_plots: {len(rows)} rows into {out}")
