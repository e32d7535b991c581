# Checks of the accuracy-vs-time study's output (the quick mode's ctest, tests/study/): the CSV is
# complete and finite, the plots are real PNGs, and sizes, ratios and qualities behave as the knobs
# promise. Prints "study check: passed" or every failure and "study check: FAILED".
import csv
import filecmp
import json
import math
import os
import sys

NUMERIC = ["resample_s", "compress_s", "compress_cpu_s", "codebtf_bytes", "ratio", "mssim", "psnr", "truth_rmse", "truth_rel_rmse",
           "truth_rmse_inside", "onion_truth_rmse", "input_rmse", "input_mean_ssim", "decode_evals_per_s",
           "decode_evals_per_cpu_s"]


def check(out):
    failures = []

    def expect(ok, what):
        if not ok:
            failures.append(what)

    with open(os.path.join(out, "run.json")) as f:
        run = json.load(f)
    with open(os.path.join(out, "study.csv")) as f:
        rows = list(csv.DictReader(f))
    expect(len(rows) == run["points"] and rows, f"CSV has {len(rows)} rows, the sweep {run['points']} points")
    for r in rows:
        where = f"{r['material']} {r['knob']}={r['value']}"
        for c in NUMERIC:
            if c == "input_mean_ssim" and r["method"] == "pca" and r[c] == "":
                continue  # pca_baseline reports RMSE, not SSIM, against its input
            try:
                v = float(r[c])
            except (KeyError, ValueError):
                failures.append(f"{where}: {c} = {r.get(c)!r} is not a number")
                continue
            expect(math.isfinite(v), f"{where}: {c} = {v} is not finite")
            expect(v >= 0, f"{where}: {c} = {v} is negative")
        if failures:
            continue
        # The ratio is raw 8-bit measured bytes over the file: a codeBTF smaller than its input.
        expect(float(r["ratio"]) > 1, f"{where}: ratio {r['ratio']} <= 1")
        expect(0.2 < float(r["mssim"]) <= 1.0, f"{where}: MSSIM {r['mssim']} outside (0.2, 1]")
        expect(10 < float(r["psnr"]) < 100, f"{where}: PSNR {r['psnr']} dB outside (10, 100)")
        expect(float(r["truth_rmse"]) > 0, f"{where}: RMSE vs truth is 0: nothing was compared")
        expect(os.path.getsize(os.path.join(out, r["file"])) == int(r["codebtf_bytes"]),
               f"{where}: {r['file']} is not {r['codebtf_bytes']} bytes")
    if failures:
        return failures
    for material in sorted({r["material"] for r in rows}):
        mine = [r for r in rows if r["material"] == material and r["method"] == "mlvq"]
        default = next(r for r in mine if r["knob"] == "default")
        by = lambda knob: [r for r in mine if r["knob"] == knob]  # noqa: E731
        # A stricter threshold never gives a smaller codeBTF on the same input (more blocks fail to
        # match an existing entry, so more entries are stored).
        ladder = sorted(by("threshold") + [dict(default, value="0.97")], key=lambda r: float(r["value"]))
        for a, b in zip(ladder, ladder[1:]):
            expect(int(b["codebtf_bytes"]) >= int(a["codebtf_bytes"]),
                   f"{material}: threshold {b['value']} gives {b['codebtf_bytes']} bytes < {a['codebtf_bytes']} at {a['value']}")
        # Pruning is exact (docs/compressor.md): the exhaustive search writes the same bytes with and
        # without it, only faster.
        for r in by("prune"):
            for e in by("index"):
                expect(filecmp.cmp(os.path.join(out, r["file"]), os.path.join(out, e["file"]), shallow=False),
                       f"{material}: prune=off codeBTF differs from the pruned exhaustive one")
        # Huffman is used only where smaller; packing to minimum bits never grows a codebook.
        for knob in ("huffman", "optimize"):
            for r in by(knob):
                expect(int(r["codebtf_bytes"]) >= int(default["codebtf_bytes"]),
                       f"{material}: {knob}=off gives {r['codebtf_bytes']} bytes < {default['codebtf_bytes']} with it")
        # More bits per quantized value never give a smaller file (the matching is the same).
        bits = sorted(by("floatBits") + [dict(default, value="8")], key=lambda r: int(r["value"]))
        for a, b in zip(bits, bits[1:]):
            expect(int(b["codebtf_bytes"]) >= int(a["codebtf_bytes"]),
                   f"{material}: floatBits {b['value']} gives {b['codebtf_bytes']} bytes < {a['codebtf_bytes']} at {a['value']}")
        # Decode interpolation changes the decode only: same file; nearest is the cheapest per
        # evaluation (1 tap against 16 and 64; CPU-seconds, so the machine's load cancels out).
        interp = {r["value"]: r for r in by("interpolation")}
        for r in interp.values():
            expect(r["file"] == default["file"], f"{material}: interpolation {r['value']} used another codeBTF")
        if "nearest" in interp and "6d" in interp:
            expect(float(interp["nearest"]["decode_evals_per_cpu_s"]) > float(interp["6d"]["decode_evals_per_cpu_s"]),
                   f"{material}: nearest decodes slower than 6D")
    for plot in run["plots"]:
        ok = os.path.exists(plot) and os.path.getsize(plot) > 10000
        if ok:
            with open(plot, "rb") as f:
                ok = f.read(8) == b"\x89PNG\r\n\x1a\n"
        expect(ok, f"{plot}: not a PNG of a plot")
    expect(len(run["plots"]) >= 3, "fewer than 3 plots")
    return failures


if __name__ == "__main__":
    out = sys.argv[1]
    failures = check(out)
    for f in failures:
        print(f"study check: {f}")
    print("study check: FAILED" if failures else f"study check: passed ({out})")
    sys.exit(1 if failures else 0)
