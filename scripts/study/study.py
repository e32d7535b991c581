# The accuracy-vs-time study (docs/accuracy-vs-time.md): synthesizes the materials, runs every sweep
# point through Resampler, Compressor (or the PCA baseline), Previewer compare, bench_evaluator and
# the ground-truth helper, and writes study.csv, the plots and summary.md. Run by run-study.sh.
import argparse
import csv
import json
import os
import sys
import time

import sweep
import variants
from runner import StepError, Tools, parallel

COLUMNS = ["material", "knob", "value", "method", "interpolation", "resampler", "config",
           "resample_s", "compress_s", "compress_cpu_s", "codebtf_bytes", "ratio", "mssim", "psnr",
           "truth_rmse", "truth_rel_rmse", "truth_rmse_inside", "onion_truth_rmse",
           "input_rmse", "input_mean_ssim", "decode_evals_per_s", "decode_evals_per_cpu_s", "file"]


class Study:
    def __init__(self, args):
        self.root = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
        self.configs = os.path.join(self.root, "data", "configs")
        self.out = os.path.abspath(args.out)
        self.mode = sweep.MODES[args.mode]
        self.workers = args.workers or self.mode["workers"]
        self.tools = Tools(args.build, self.out, self.mode["timeout"])
        for d in ("materials", "data", "configs", "code", "compare", "reports", "truth"):
            os.makedirs(os.path.join(self.out, d), exist_ok=True)
        self.optional = {"modifiers": os.path.exists(os.path.join(self.configs, "compress_modifiers.xml")),
                         "pca": self.tools.exists("pca_baseline")}
        for knob in args.skip or []:  # e.g. a build older than the knob's config
            self.optional[knob] = False
        self.points, self.notes = sweep.points(args.mode, args.materials or self.mode.get("materials", list(sweep.MATERIALS)),
                                               self.optional)
        if args.knobs:  # a partial run: those knobs, the defaults they are read against, and the PCA pairs
            keep = {p.code_key for p in self.points if p.knob in args.knobs or p.knob == "default"}
            self.points = [p for p in self.points if p.knob in args.knobs or p.knob == "default"
                           or (p.method == "pca" and p.match in keep)]

    def p(self, *parts):
        return os.path.join(self.out, *parts)

    def report(self, name):
        return self.p("reports", name + ".json")

    # 1. synthesize and preprocess every material
    def materials(self):
        def one(name):
            xml, preprocess, _ = sweep.MATERIALS[name]
            material = variants.material_variant(os.path.join(self.root, "data", "materials", xml),
                                                 self.p("materials", name + ".xml"), self.mode["side"])
            raw = self.p("data", name + "-raw")
            self.tools.run_report(f"synthesize-{name}", "synthesizer", [material, raw, "--replace"],
                                  self.report(f"synthesize-{name}"))
            self.tools.run_report(f"preprocess-{name}", "preprocessor",
                                  [os.path.join(self.configs, preprocess), raw, self.p("data", name + ".tempBTF")],
                                  self.report(f"preprocess-{name}"))
        names = sorted({pt.material for pt in self.points})
        parallel([lambda n=n: one(n) for n in names], self.workers)

    # 2. one onionBTF per material and resampler
    def resample(self):
        self.resample_s = {}
        onions = {pt.onion: pt for pt in self.points}

        def one(key, pt):
            kind, k = pt.resampler
            config = variants.resampler_config(self.configs, "resample.xml", self.p("configs", f"resample-{kind}-k{k}.xml"),
                                               kind, k, self.mode["grid"])
            _, r = self.tools.run_report(f"resample-{key}", "resampler",
                                         [config, self.p("data", pt.material + ".tempBTF"), self.p("data", key + ".onionBTF")],
                                         self.report(f"resample-{key}"))
            self.resample_s[key] = r["wall_seconds"]
        parallel([lambda k=k, pt=pt: one(k, pt) for k, pt in onions.items()], self.workers)

    # 3. one codeBTF (or pcaBTF) per distinct compression
    def compress(self):
        self.codes = {}
        firsts = {}
        for pt in self.points:
            firsts.setdefault(pt.code_key, pt)

        def one(key, pt):
            onion = self.p("data", pt.onion + ".onionBTF")
            if pt.method == "pca":
                self.codes[key] = self.pca(pt, onion)
                return
            config = variants.compressor_config(self.configs, pt.config, self.p("configs", pt.id), pt.edits)
            code = self.p("code", pt.id + ".codeBTF")
            _, r = self.tools.run_report(f"compress-{pt.id}", "compressor", [config, onion, code],
                                         self.report(f"compress-{pt.id}"))
            self.codes[key] = {"file": code, "compress_s": r["wall_seconds"],
                               "compress_cpu_s": self.tools.cpu_seconds[f"compress-{pt.id}"], "bytes": r["output"]["bytes"],
                               "ratio": r["compression_ratio"], "input_rmse": r["quality"]["rmse"],
                               "input_mean_ssim": r["quality"]["mean_ssim"]}
        mlvq = [(k, pt) for k, pt in firsts.items() if pt.method == "mlvq"]
        parallel([lambda k=k, pt=pt: one(k, pt) for k, pt in mlvq], self.workers)
        # PCA at the sizes MLVQ reached (needs the MLVQ files first)
        pca = [(k, pt) for k, pt in firsts.items() if pt.method == "pca"]
        parallel([lambda k=k, pt=pt: one(k, pt) for k, pt in pca], self.workers)

    def pca(self, pt, onion):
        """pca_baseline compress at the size of the matched codeBTF, and decode to an onionBTF for
        the truth helper and the rendered comparison."""
        match = self.codes[pt.match]["file"]
        pca = self.p("code", pt.id + ".pcaBTF")
        try:
            _, r = self.tools.run_report(f"pca-{pt.id}", "pca_baseline", ["compress", onion, pca, "--match", match],
                                         self.report(f"pca-{pt.id}"), options_first=True)
        except StepError as e:
            # On small materials a codeBTF can be smaller than the PCA's mean and one basis vector
            # per channel (each costs a value per angular sample): then the smallest PCA, K = 1.
            self.notes.append(f"{pt.material}: PCA cannot reach the size of {os.path.basename(match)} "
                              f"({os.path.getsize(match)} bytes): K = 1 per channel instead ({str(e).strip().splitlines()[-1][-90:]})")
            _, r = self.tools.run_report(f"pca-{pt.id}", "pca_baseline", ["compress", onion, pca, "--components", "1"],
                                         self.report(f"pca-{pt.id}"), options_first=True)
        decoded = self.p("data", pt.id + "-decoded.onionBTF")
        self.tools.run_report(f"pca-decode-{pt.id}", "pca_baseline", ["decode", pca, decoded],
                              self.report(f"pca-decode-{pt.id}"), options_first=True)
        return {"file": pca, "decoded": decoded, "match": match, "compress_s": r["wall_seconds"],
                "compress_cpu_s": self.tools.cpu_seconds[f"pca-{pt.id}"],
                "bytes": r["output"]["bytes"], "ratio": r["compression_ratio"], "input_rmse": r["quality"]["rmse"],
                "input_mean_ssim": ""}  # pca_baseline reports no SSIM against its input

    # 4. decode: compare renders and evaluation rates
    def decode(self):
        self.compares, self.benches = {}, {}
        scenes = self.p("configs", "scenes")
        for interp in ("nearest", "4d", "6d"):
            variants.compare_config(self.configs, scenes, self.p("configs", f"compare-{interp}.xml"), interp,
                                    self.mode["scene"])

        def compare(pt):
            code = self.codes[pt.code_key]
            config = self.p("configs", f"compare-{pt.interpolation}.xml")
            if pt.method == "mlvq":
                _, r = self.tools.run_report(f"compare-{pt.id}", "previewer",
                                             [config, self.p("data", pt.material + ".tempBTF"), code["file"],
                                              self.p("compare", pt.id)], self.report(f"compare-{pt.id}"))
                self.compares[pt.id] = r["quality"]
                return
            # PCA: compare renders its original side from an onionBTF exactly as the tempBTF side of
            # the MLVQ points (same scenes, layout, tone mapping); that original.png against the
            # tempBTF's original.png of the matched MLVQ point is the PCA's image quality.
            render = self.p("compare", pt.id + "-render")
            self.tools.run_report(f"render-{pt.id}", "previewer", [config, code["decoded"], code["match"], render],
                                  self.report(f"render-{pt.id}"))
            reference = os.path.join(self.p("compare", self.mlvq_ids[pt.match]), "original.png")
            _, r = self.tools.run_report(f"quality-{pt.id}", "previewer",
                                         [os.path.join(self.configs, "previewer_quality.xml"), reference,
                                          os.path.join(render, "original.png"), self.p("compare", pt.id + "-difference.png")],
                                         self.report(f"quality-{pt.id}"))
            self.compares[pt.id] = r["quality"]

        def bench(key):
            name = os.path.basename(self.codes[key]["file"]).rsplit(".", 1)[0]
            out = self.report(f"bench-{name}")
            if key[3] == "pca":  # the PCA decoder's own bench: same query counts, same JSON shape
                queries, repeats = self.mode["bench"][1], self.mode["bench"][5]
                _, r = self.tools.run_report(f"bench-{name}", "pca_baseline",
                                             ["bench", self.codes[key]["file"], "--queries", queries, "--repeats", repeats],
                                             out, options_first=True)
                self.benches[key] = {("cpu" if k == "cpp" else k): v for k, v in r["bench"].items()}
                return
            self.tools.run(f"bench-{name}", "bench_evaluator",
                           [self.codes[key]["file"], "--no-side-by-side", "--quiet", "--no-log-file"] + self.mode["bench"],
                           stdout_file=out)
            with open(out) as f:
                self.benches[key] = json.load(f)
        self.mlvq_ids = {}
        for pt in self.points:
            if pt.method == "mlvq" and pt.interpolation == "4d":
                self.mlvq_ids.setdefault(pt.code_key, pt.id)
        mlvq = [pt for pt in self.points if pt.method == "mlvq"]
        jobs = [lambda pt=pt: compare(pt) for pt in mlvq]
        jobs += [lambda k=k: bench(k) for k in {pt.code_key for pt in self.points}]
        parallel(jobs, self.workers)
        # PCA renders compare with the MLVQ originals written above
        parallel([lambda pt=pt: compare(pt) for pt in self.points if pt.method == "pca"], self.workers)

    # 5. ground truth: every onionBTF and codeBTF of a material against the analytic model
    def truth(self):
        self.truths = {}

        def one(name):
            files = sorted({self.p("data", pt.onion + ".onionBTF") for pt in self.points if pt.material == name})
            files += sorted({self.decoded(pt) for pt in self.points if pt.material == name})
            out = self.p("truth", name + ".json")
            self.tools.run(f"truth-{name}", "study_truth_rmse", [self.p("materials", name + ".xml"), out] + files)
            with open(out) as f:
                for entry in json.load(f)["files"]:
                    self.truths[entry["file"]] = entry
        parallel([lambda n=n: one(n) for n in sorted({pt.material for pt in self.points})], self.workers)

    def decoded(self, pt):
        """The file the truth helper reads for a point: the codeBTF, or the PCA's decoded onionBTF."""
        code = self.codes[pt.code_key]
        return code.get("decoded", code["file"])

    def row(self, pt):
        code = self.codes[pt.code_key]
        bench = self.benches[pt.code_key]
        backend = "opencl" if "opencl" in bench else "cpu"
        rate = bench[backend][pt.interpolation]
        rate = rate.get("random", rate)  # bench_evaluator splits random/coherent queries, pca_baseline has random only
        truth = self.truths[self.decoded(pt)]
        q = self.compares[pt.id]
        kind, k = pt.resampler
        return {"material": pt.material, "knob": pt.knob, "value": pt.value, "method": pt.method,
                "interpolation": pt.interpolation, "resampler": "nn" if kind == "nearest" else f"{kind} k={k}",
                "config": pt.config, "resample_s": self.resample_s[pt.onion], "compress_s": code["compress_s"],
                "compress_cpu_s": code["compress_cpu_s"],
                "codebtf_bytes": code["bytes"], "ratio": code["ratio"], "mssim": q["mssim"], "psnr": q["psnr"],
                "truth_rmse": truth["rmse"], "truth_rel_rmse": truth["relative_rmse"],
                "truth_rmse_inside": truth["rmse_inside"],
                "onion_truth_rmse": self.truths[self.p("data", pt.onion + ".onionBTF")]["rmse"],
                "input_rmse": code["input_rmse"], "input_mean_ssim": code["input_mean_ssim"],
                "decode_evals_per_s": rate["evaluations_per_second"],
                "decode_evals_per_cpu_s": rate["evaluations_per_cpu_second"],
                "file": os.path.relpath(code["file"], self.out)}

    def write_csv(self, rows):
        path = self.p("study.csv")
        tmp = path + ".tmp"
        with open(tmp, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=COLUMNS)
            w.writeheader()
            for r in rows:
                w.writerow({c: (f"{v:.6g}" if isinstance(v, float) else v) for c, v in r.items()})
        os.replace(tmp, path)
        return path


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--mode", choices=sorted(sweep.MODES), default="quick")
    ap.add_argument("--build", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--materials", nargs="*", choices=sorted(sweep.MATERIALS))
    ap.add_argument("--workers", type=int, default=0)
    ap.add_argument("--knobs", nargs="*", help="only these knobs' points (and the defaults)")
    ap.add_argument("--skip", nargs="*", choices=["modifiers", "pca"], help="leave these optional knobs out")
    args = ap.parse_args()
    start = time.monotonic()
    s = Study(args)
    for note in s.notes:
        print(f"study: note: {note}")
    print(f"study: {args.mode} mode, {len(s.points)} points, {len({p.code_key for p in s.points})} compressions, "
          f"{s.workers} worker(s), output {s.out}", flush=True)
    for step in (s.materials, s.resample, s.compress, s.decode, s.truth):
        t0 = time.monotonic()
        step()
        print(f"study: {step.__name__} done in {time.monotonic() - t0:.1f} s", flush=True)
    rows = [s.row(pt) for pt in s.points]
    csv_path = s.write_csv(rows)
    import plots  # matplotlib: only after the measurements, so a missing venv fails late but clearly
    import summary
    written = plots.write_all(rows, s.p("plots"))
    elapsed = time.monotonic() - start
    summary.write(rows, s.notes, s.p("summary.md"), args.mode, elapsed)
    with open(s.p("run.json"), "w") as f:
        json.dump({"mode": args.mode, "seconds": elapsed, "points": len(rows), "notes": s.notes,
                   "plots": written, "optional": s.optional}, f, indent=2)
    for note in s.notes:
        print(f"study: note: {note}")
    print(f"study: {len(rows)} rows in {csv_path}, {len(written)} plots, {elapsed:.0f} s in all")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except StepError as e:
        print(f"study: FAILED: {e}", file=sys.stderr)
        sys.exit(1)
