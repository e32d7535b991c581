# summary.md of the accuracy-vs-time study: one Markdown table per material (every point, and each
# point's time, size, quality and decode rate relative to the material's default point).
# Also `python summary.py study.csv`: the tables of an earlier run, on stdout.
import csv
import os
import sys


def _fmt(v, digits=3):
    if isinstance(v, float):
        return f"{v:.{digits}g}" if abs(v) < 1e5 else f"{v:,.0f}"
    return str(v)


def table(rows):
    default = next(r for r in rows if r["knob"] == "default")
    head = ("| knob | value | resample s | compress s | compress CPU s | codeBTF bytes | ratio | MSSIM | PSNR dB | "
            "RMSE vs truth (inside) | decode M eval/CPU-s | time × | size × | ΔMSSIM |")
    cpu = any(isinstance(r.get("compress_cpu_s"), float) for r in rows)
    if not cpu:  # runs before the study recorded CPU seconds
        head = head.replace(" compress CPU s |", "")
    out = [head, "|" + "---|" * (head.count("|") - 1)]
    for r in rows:
        out.append("| " + " | ".join([
            r["knob"], str(r["value"]), f"{r['resample_s']:.2f}", f"{r['compress_s']:.2f}",
            *([f"{r['compress_cpu_s']:.2f}"] if cpu else []),
            f"{r['codebtf_bytes']:,}", f"1:{r['ratio']:.0f}", f"{r['mssim']:.4f}", f"{r['psnr']:.2f}",
            f"{r['truth_rmse']:.4g} ({r['truth_rmse_inside']:.4g})", f"{r['decode_evals_per_cpu_s'] / 1e6:.2f}",
            f"{r['compress_s'] / default['compress_s']:.2f}", f"{r['codebtf_bytes'] / default['codebtf_bytes']:.2f}",
            f"{r['mssim'] - default['mssim']:+.4f}"]) + " |")
    return "\n".join(out)


def pca_pairs(rows):
    """MLVQ against the PCA baseline at (nearly) the same file size: one line per pair."""
    head = ("| material | MLVQ point | MLVQ bytes | PCA bytes | MLVQ MSSIM | PCA MSSIM | MLVQ RMSE vs truth | "
            "PCA RMSE vs truth | MLVQ decode M eval/CPU-s | PCA decode M eval/CPU-s |")
    out = [head, "|" + "---|" * (head.count("|") - 1)]
    for r in rows:
        if r["method"] != "pca":
            continue
        knob, _, value = r["value"].removeprefix("= ").partition(" ")
        m = next(x for x in rows if x["material"] == r["material"] and x["method"] == "mlvq" and x["knob"] == knob
                 and (knob == "default" or x["value"] == value))
        out.append(f"| {r['material']} | {(knob + ' ' + value).strip()} | {m['codebtf_bytes']:,} | {r['codebtf_bytes']:,} | "
                   f"{m['mssim']:.4f} | {r['mssim']:.4f} | {m['truth_rmse']:.4g} | {r['truth_rmse']:.4g} | "
                   f"{m['decode_evals_per_cpu_s'] / 1e6:.2f} | {r['decode_evals_per_cpu_s'] / 1e6:.2f} |")
    return "\n".join(out) if len(out) > 2 else ""


def write(rows, notes, path, mode, seconds):
    parts = [f"# Accuracy-vs-time study: {mode} mode, {len(rows)} points, {seconds:.0f} s", ""]
    for material in sorted({r["material"] for r in rows}, key=lambda m: [r["material"] for r in rows].index(m)):
        parts += [f"## {material}", "", table([r for r in rows if r["material"] == material]), ""]
    pairs = pca_pairs(rows)
    if pairs:
        parts += ["## MLVQ and the PCA baseline at equal sizes", "", pairs, ""]
    if notes:
        parts += ["## Left out", ""] + [f"- {n}" for n in notes] + [""]
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(parts))
    os.replace(tmp, path)


def read_csv(path):
    """study.csv back into rows of numbers (the inverse of Study.write_csv)."""
    rows = []
    with open(path) as f:
        for r in csv.DictReader(f):
            for k, v in r.items():
                if k not in ("value", "material", "knob", "method", "interpolation", "resampler", "config", "file"):
                    r[k] = float(v) if v not in ("", None) else ""
            r["codebtf_bytes"] = int(r["codebtf_bytes"])
            rows.append(r)
    return rows


if __name__ == "__main__":
    rows = read_csv(sys.argv[1])
    for material in dict.fromkeys(r["material"] for r in rows):
        print(f"#### {material}\n\n{table([r for r in rows if r['material'] == material])}\n")
    pairs = pca_pairs(rows)
    if pairs:
        print(pairs)
