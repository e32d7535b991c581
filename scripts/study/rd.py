# The rate-distortion mode of the study (docs/accuracy-vs-time.md, "Rate-distortion: MLVQ against
# PCA"): per material, MLVQ at several thresholds, the factor codec (compress_factor.xml) at several
# steps, and the PCA baseline at exactly the bytes of each of those files, every file scored against
# the *uncompressed onionBTF* (so resampling error is not counted twice): rendered PSNR and MSSIM on
# compare.xml's scene, RMSE against the onionBTF and against the analytic ground truth, compression
# CPU seconds and 4D decode rate. Run by run-rd.sh.
import argparse
import csv
import json
import os
import shutil
import sys
import time

import variants
from runner import StepError, Tools, parallel

# name: (bundled material, Preprocessor config, repeats?)
MATERIALS = {
    "weave": ("default.xml", "preprocess_ubo2003.xml", True),
    "stone_rough": ("stone_rough.xml", "preprocess_ubo2003.xml", False),
    "lacquer_glossy": ("lacquer_glossy.xml", "preprocess_utia.xml", False),
    "slate_hdr": ("slate_hdr.xml", "preprocess_atrium_hdr.xml", False),
}
THRESHOLDS = [0.9, 0.94, 0.97, 0.98, 0.99]
FACTOR_STEPS = [1.6, 0.8, 0.4, 0.2, 0.1]

COLUMNS = ["material", "periodic", "side", "codec", "setting", "bytes", "ratio", "psnr", "mssim", "onion_rmse",
           "onion_rel_rmse", "truth_rmse", "compress_s", "compress_cpu_s", "decode_4d_evals_per_s",
           "decode_4d_evals_per_cpu_s", "file", "unreachable"]


class RateDistortion:
    def __init__(self, args):
        self.root = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
        self.configs = os.path.join(self.root, "data", "configs")
        self.out = os.path.abspath(args.out)
        self.side = args.side
        self.thresholds = args.thresholds
        self.steps = args.factor_steps
        self.edits = dict(kv.split("=", 1) for kv in args.edit or [])
        self.workers = args.workers
        self.materials = args.materials
        self.reuse = os.path.abspath(args.reuse) if args.reuse else None
        self.tools = Tools(args.build, self.out, args.timeout)
        for d in ("materials", "data", "configs", "code", "compare", "reports", "truth"):
            os.makedirs(self.p(d), exist_ok=True)
        self.rows = []

    def p(self, *parts):
        return os.path.join(self.out, *parts)

    def report(self, name):
        return self.p("reports", name + ".json")

    def onion(self, name):
        return self.p("data", name + ".onionBTF")

    def prepare(self, name):
        if self.reuse:  # another run's onionBTF and material (same side)
            for sub, ext in (("data", ".onionBTF"), ("materials", ".xml"), ("data", ".tempBTF")):
                src = os.path.join(self.reuse, sub, name + ext)
                if not os.path.exists(self.p(sub, name + ext)):
                    os.symlink(src, self.p(sub, name + ext))
            return
        xml, preprocess, _ = MATERIALS[name]
        material = variants.material_variant(os.path.join(self.root, "data", "materials", xml),
                                             self.p("materials", name + ".xml"), self.side)
        raw, temp = self.p("data", name + "-raw"), self.p("data", name + ".tempBTF")
        self.tools.run_report(f"synthesize-{name}", "synthesizer", [material, raw, "--replace"],
                              self.report(f"synthesize-{name}"))
        self.tools.run_report(f"preprocess-{name}", "preprocessor", [os.path.join(self.configs, preprocess), raw, temp],
                              self.report(f"preprocess-{name}"))
        self.tools.run_report(f"resample-{name}", "resampler", [os.path.join(self.configs, "resample.xml"), temp,
                                                                 self.onion(name)], self.report(f"resample-{name}"))
        shutil.rmtree(raw, ignore_errors=True)  # the raw images are the bulk of the disk use

    def mlvq(self, name, t):
        point = f"{name}-mlvq-{t}"
        edits = {"threshold": t}
        edits.update({k: (v.lower() == "true" if v.lower() in ("true", "false") else v) for k, v in self.edits.items()})
        config = variants.compressor_config(self.configs, "compress.xml", self.p("configs", point), edits)
        code = self.p("code", point + ".codeBTF")
        _, r = self.tools.run_report(f"compress-{point}", "compressor", [config, self.onion(name), code],
                                     self.report(f"compress-{point}"))
        return {"material": name, "codec": "mlvq", "setting": f"threshold {t}", "file": code, "bytes": r["output"]["bytes"],
                "ratio": r["compression_ratio"], "onion_rmse": r["quality"]["rmse"],
                "onion_rel_rmse": r["quality"]["relative_rmse"], "compress_s": r["wall_seconds"],
                "compress_cpu_s": self.tools.cpu_seconds[f"compress-{point}"], "point": point}

    def factor(self, name, step):
        point = f"{name}-factor-{step}"
        config = variants.factor_config(self.configs, self.p("configs", point), step)
        code = self.p("code", point + ".codeBTF")
        _, r = self.tools.run_report(f"compress-{point}", "compressor", [config, self.onion(name), code],
                                     self.report(f"compress-{point}"))
        return {"material": name, "codec": "factor", "setting": f"step {step}", "file": code,
                "bytes": r["output"]["bytes"], "ratio": r["compression_ratio"], "onion_rmse": r["quality"]["rmse"],
                "onion_rel_rmse": r["quality"]["relative_rmse"], "compress_s": r["wall_seconds"],
                "compress_cpu_s": self.tools.cpu_seconds[f"compress-{point}"], "point": point}

    def pca(self, m):
        point = m["point"].replace(f"-{m['codec']}-", "-pca-")
        pca = self.p("code", point + ".pcaBTF")
        row = {"material": m["material"], "codec": "pca", "setting": f"= {m['setting']}", "point": point}
        try:
            _, r = self.tools.run_report(f"pca-{point}", "pca_baseline", ["compress", self.onion(m["material"]), pca,
                                                                           "--match", m["file"]],
                                         self.report(f"pca-{point}"), options_first=True)
        except StepError as e:
            # The MLVQ file is smaller than the PCA's means alone (one value per angular sample and
            # channel): no PCA of that size exists, MLVQ has that size to itself.
            with open(self.report(f"pca-{point}")) as f:
                row["unreachable"] = json.load(f).get("error", str(e).splitlines()[-1])
            row["bytes"] = m["bytes"]
            return row
        decoded = self.p("data", point + "-decoded.onionBTF")
        self.tools.run_report(f"pca-decode-{point}", "pca_baseline", ["decode", pca, decoded],
                              self.report(f"pca-decode-{point}"), options_first=True)
        return {**row, "file": pca, "decoded": decoded, "match": m["file"], "match_point": m["point"],
                "bytes": r["output"]["bytes"], "ratio": r["compression_ratio"],
                "onion_rmse": r["quality"]["rmse"], "onion_rel_rmse": r["quality"]["relative_rmse"],
                "compress_s": r["wall_seconds"], "compress_cpu_s": self.tools.cpu_seconds[f"pca-{point}"], "point": point}

    def render(self, row):
        """Rendered quality against the onionBTF's own rendering of compare.xml's scene."""
        config = os.path.join(self.configs, "compare.xml")
        onion = self.onion(row["material"])
        if row["codec"] != "pca":
            _, r = self.tools.run_report(f"compare-{row['point']}", "previewer",
                                         [config, onion, row["file"], self.p("compare", row["point"])],
                                         self.report(f"compare-{row['point']}"))
        else:
            # The PCA's decoded onionBTF rendered as the 'original' of a compare run, scored against
            # the onionBTF's rendering (original.png of the matched MLVQ compare, same scene).
            render = self.p("compare", row["point"] + "-render")
            self.tools.run_report(f"render-{row['point']}", "previewer", [config, row["decoded"], row["match"], render],
                                  self.report(f"render-{row['point']}"))
            reference = os.path.join(self.p("compare", row["match_point"]), "original.png")
            _, r = self.tools.run_report(f"quality-{row['point']}", "previewer",
                                         [os.path.join(self.configs, "previewer_quality.xml"), reference,
                                          os.path.join(render, "original.png"),
                                          self.p("compare", row["point"] + "-difference.png")],
                                         self.report(f"quality-{row['point']}"))
        row["psnr"], row["mssim"] = r["quality"]["psnr"], r["quality"]["mssim"]

    def bench(self, row):
        out = self.report(f"bench-{row['point']}")
        if row["codec"] == "pca":
            _, r = self.tools.run_report(f"bench-{row['point']}", "pca_baseline",
                                         ["bench", row["file"], "--queries", "65536", "--repeats", "2"], out,
                                         options_first=True)
            rates = r["bench"]
            rate = rates.get("opencl", rates.get("cpp"))["4d"]
        else:
            self.tools.run(f"bench-{row['point']}", "bench_evaluator",
                           [row["file"], "--no-side-by-side", "--quiet", "--no-log-file", "--queries", "65536",
                            "--cpu-queries", "8192", "--repeats", "2"], stdout_file=out)
            with open(out) as f:
                rates = json.load(f)
            rate = rates.get("opencl", rates.get("cpu"))["4d"]
            rate = rate.get("random", rate)
        row["decode_4d_evals_per_s"] = rate["evaluations_per_second"]
        row["decode_4d_evals_per_cpu_s"] = rate["evaluations_per_cpu_second"]

    def truth(self, name, rows):
        files = [r.get("decoded", r["file"]) for r in rows]
        out = self.p("truth", name + ".json")
        self.tools.run(f"truth-{name}", "study_truth_rmse", [self.p("materials", name + ".xml"), out] + files)
        with open(out) as f:
            by_file = {e["file"]: e for e in json.load(f)["files"]}
        for r in rows:
            r["truth_rmse"] = by_file[r.get("decoded", r["file"])]["rmse"]

    def run(self):
        for name in self.materials:
            t0 = time.monotonic()
            self.prepare(name)
            mlvq = parallel([lambda t=t: self.mlvq(name, t) for t in self.thresholds], self.workers)
            mlvq += parallel([lambda s=s: self.factor(name, s) for s in self.steps], self.workers)  # coded files
            pca = parallel([lambda m=m: self.pca(m) for m in mlvq], self.workers)
            reached = [r for r in pca if "unreachable" not in r]
            parallel([lambda r=r: self.render(r) for r in mlvq], self.workers)
            parallel([lambda r=r: self.render(r) for r in reached], self.workers)
            parallel([lambda r=r: self.bench(r) for r in mlvq + reached], 1)  # rates: one at a time
            self.truth(name, mlvq + reached)
            for r in mlvq + pca:
                r.update(periodic=MATERIALS[name][2], side=self.side)
                if "file" in r:
                    r["file"] = os.path.relpath(r["file"], self.out)
                else:
                    print(f"rd: note: {r['point']}: {r['unreachable']}", flush=True)
            self.rows += mlvq + pca
            self.write_csv()
            print(f"rd: {name} done in {time.monotonic() - t0:.0f} s", flush=True)

    def write_csv(self):
        path = self.p("rd.csv")
        with open(path + ".tmp", "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=COLUMNS, extrasaction="ignore")
            w.writeheader()
            for r in self.rows:
                w.writerow({c: (f"{v:.6g}" if isinstance(v, float) else v) for c, v in r.items() if c in COLUMNS})
        os.replace(path + ".tmp", path)
        return path


def main():
    ap = argparse.ArgumentParser(description="MLVQ and the factor codec against the PCA baseline at equal bytes")
    ap.add_argument("--build", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--side", type=int, default=64)
    ap.add_argument("--materials", nargs="*", choices=sorted(MATERIALS), default=sorted(MATERIALS))
    ap.add_argument("--thresholds", nargs="*", type=float, default=THRESHOLDS)
    ap.add_argument("--factor-steps", nargs="*", type=float, default=FACTOR_STEPS,
                    help="steps of the factor codec (compress_factor.xml); none: MLVQ and PCA only")
    ap.add_argument("--edit", nargs="*", help="extra compressor edits KNOB=VALUE (scripts/study/variants.py)")
    ap.add_argument("--workers", type=int, default=1)
    ap.add_argument("--timeout", type=int, default=7200)
    ap.add_argument("--reuse", help="the output folder of an earlier run: its onionBTFs instead of new ones")
    args = ap.parse_args()
    start = time.monotonic()
    rd = RateDistortion(args)
    rd.run()
    import rd_plots  # matplotlib only after the measurements
    written = rd_plots.write_all(rd.rows, rd.p("plots"))
    rd_plots.write_summary(rd.rows, rd.p("summary.md"), time.monotonic() - start)
    print(f"rd: {len(rd.rows)} rows in {rd.p('rd.csv')}, {len(written)} plots, {time.monotonic() - start:.0f} s")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except StepError as e:
        print(f"rd: FAILED: {e}", file=sys.stderr)
        sys.exit(1)
