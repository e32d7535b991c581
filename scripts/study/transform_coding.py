# Prototype of a transform-coded factorization stage, measured against the PCA baseline and MLVQ
# (docs/accuracy-vs-time.md, "A transform-coded stage, prototyped"). Not a codec of the product: it decides
# what the next stage of the Compressor should be, on the same onionBTFs and with the same scoring
# as the rate-distortion study (scripts/study/rd.py).
#
# The factorization is the PCA baseline's (per channel, YCbCr, mean + K components of the SVD); the
# coding is what differs: one uniform quantization step for every element of both factors instead
# of 8 bits per vector between its min and max, and every component's codes deflated (zlib) instead
# of stored raw. Coefficients are stored as sigma u (they reach the error through the unit vector v),
# the basis as sigma v (it reaches the error through the unit vector u), so one step gives every
# element the same error-per-bit slope (high-rate reverse water-filling); a component whose scaled
# basis rounds to zeros everywhere is dropped, so the step also chooses K. The coefficients are
# refitted by least squares to the quantized basis before they are quantized (as pca_baseline does).
#
#   python transform_coding.py prepare MATERIAL --build BUILD --work DIR [--side 64]
#   python transform_coding.py measure ONION.onionBTF OUT.json [--max-components 200]
#          [--caps none 64 24] [--steps ...] [--save-prefix P --save CAP:STEP ...]
#   python transform_coding.py render MATERIAL MEASURED.json OUT.json --onion ONION.onionBTF
#          --build BUILD --work DIR --match CODE.codeBTF --reference ORIGINAL.png [--workers 2]
#
# prepare: the study's onionBTF of a bundled material (rd.py's chain), the bundled compress.xml's
# codeBTF of it and that codeBTF's compare run (whose original.png is the reference rendering).
# measure: relative RMSE (linear RGB, against the onionBTF, as the tools report it) and bytes of
# the baseline's scheme at a ladder of K and of the transform coding at each step and cap on K;
# --save writes the decoded onionBTF of chosen points. render: rendered PSNR / MSSIM of each saved
# point and of the PCA baseline at the same bytes (pca_baseline --bytes), against the onionBTF's own
# rendering of compare.xml's scene (ORIGINAL.png: the original.png of a Previewer compare run).
import argparse
import json
import os
import subprocess
import sys
import time
import zlib
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import onion_file

# The Compressor's colour transforms (data/OpenCL/common/color_transforms.h), in numpy.
# YCbCr, Eq. 3.4 on normalised values: ycc = M rgb + offset.
M_YCBCR = np.array([[65.738, 129.057, 25.064], [-37.945, -74.494, 112.439], [112.439, -94.154, -18.285]]) / 256.0
OFFSET = np.array([16.0, 128.0, 128.0]) / 255.0
# LogLuv, Eq. 3.6 then 3.7 with continuous, normalised L = (log2 Y + 64) / 256.
M_XYZ = np.array([[0.497, 0.339, 0.164], [0.256, 0.678, 0.066], [0.023, 0.113, 0.864]])
STEPS = [0.8, 0.4, 0.2, 0.1, 0.05, 0.03, 0.02, 0.012, 0.008, 0.005]


class YCbCr:
    name = "YCbCr"

    @staticmethod
    def forward(x):
        return (x @ M_YCBCR.T + OFFSET).astype(np.float32)

    @staticmethod
    def inverse(y):
        return ((y - OFFSET) @ np.linalg.inv(M_YCBCR).T).astype(np.float32)

    # Each channel's step relative to Y's: equal gain to the RGB squared error (column norms of the
    # inverse matrix), which is what the relative RMSE measures.
    step_scale = np.sqrt((np.linalg.inv(M_YCBCR) ** 2).sum(0)[0] / (np.linalg.inv(M_YCBCR) ** 2).sum(0))


class LogLuv:
    name = "LogLuv"

    @staticmethod
    def forward(x):
        xyz = x.astype(np.float64) @ M_XYZ.T
        y = np.maximum(xyz[..., 1], 2.0 ** -64)
        d = xyz[..., 0] + 15 * xyz[..., 1] + 3 * xyz[..., 2]
        ok = (d > 1e-30) & (xyz[..., 1] > 0)
        u = np.where(ok, 4 * xyz[..., 0] / np.where(ok, d, 1), 4 / 19)
        v = np.where(ok, 9 * xyz[..., 1] / np.where(ok, d, 1), 9 / 19)
        return np.stack([(np.log2(y) + 64) / 256, u, v], -1).astype(np.float32)

    @staticmethod
    def inverse(luv):
        luv = luv.astype(np.float64)
        lum = np.exp2(luv[..., 0] * 256 - 64)
        bad = ~(luv[..., 2] > 1e-12)
        u = np.where(bad, 4 / 19, luv[..., 1])
        v = np.where(bad, 9 / 19, luv[..., 2])
        xyz = np.stack([lum * 9 * u / (4 * v), lum, lum * (12 - 3 * u - 20 * v) / (4 * v)], -1)
        return (xyz @ np.linalg.inv(M_XYZ).T).astype(np.float32)

    # An error e in L is a factor 2^(256 e) in the value (relative error 177 e); in u' or v' (0.2 to
    # 0.5) it shifts the colour by a relative 2 to 5 e: about 50 times less per unit.
    step_scale = np.array([1.0, 50.0, 50.0])


class SquareRootYCbCr:
    """YCbCr of the signed square roots of linear RGB: the domain the MLVQ's upper levels compare HDR
    in (docs/compressor.md, "HDR"); close to the tone curve the renders are judged through."""
    name = "YCbCr of square roots"

    @staticmethod
    def forward(x):
        return YCbCr.forward(np.sign(x) * np.sqrt(np.abs(x)))

    @staticmethod
    def inverse(y):
        r = YCbCr.inverse(y)
        return np.sign(r) * r * r

    step_scale = YCbCr.step_scale


DOMAINS = {"ycbcr": YCbCr, "logluv": LogLuv, "sqrt-ycbcr": SquareRootYCbCr}


def quantize_8bit(v):
    """The baseline's vector coding: 8 bits between the vector's min and max."""
    lo, hi = float(v.min()), float(v.max())
    if hi <= lo:
        return np.full_like(v, lo)
    s = (hi - lo) / 255.0
    return (lo + np.round((v - lo) / s) * s).astype(np.float32)


def deflated_bytes(codes):
    codes = codes.astype(np.int16 if np.abs(codes).max() > 127 else np.int8)
    return len(zlib.compress(codes.tobytes(), 9))


class Channel:
    """Mean and the leading components of one channel's texel x sample matrix (Gram eigenproblem)."""

    def __init__(self, values, max_components):
        self.mean = values.mean(0)
        self.mean_8bit = quantize_8bit(self.mean)
        self.centred = values - self.mean_8bit  # what the coefficients are fitted to
        z = values - self.mean
        w, u = np.linalg.eigh((z @ z.T).astype(np.float64))
        order = np.argsort(w)[::-1][:max_components]
        sigma = np.sqrt(np.maximum(w[order], 0))
        keep = sigma > 1e-9 * sigma[0]  # rank below K: nothing to span, no NaN from 0 / 0
        self.sigma = np.where(keep, sigma, 0)
        self.v = np.zeros((max_components, z.shape[1]), np.float32)
        self.v[keep] = (u[:, order][:, keep].T.astype(np.float32) @ z) / sigma[keep, None].astype(np.float32)


def baseline(ch, k):
    """pca_baseline's scheme at K components: reconstruction and bytes."""
    t, s = ch.centred.shape
    if k == 0:
        return np.broadcast_to(ch.mean_8bit, (t, s)), s + 8
    b = np.stack([quantize_8bit(ch.v[i]) for i in range(k)])
    c = (ch.centred @ b.T) @ np.linalg.pinv(b @ b.T)
    c = np.stack([quantize_8bit(c[:, i]) for i in range(k)], 1)
    return ch.mean_8bit + c @ b, s + k * (s + t) + 8 * (2 * k + 1)


def transform_coded(ch, step, cap):
    """Reconstruction, bytes (mean at 8 bits + each component's deflated codes + 8 bytes of sigma
    and count), components kept, nonzero coefficients per texel."""
    t, s = ch.centred.shape
    nbytes = s + 8
    kept = []
    for i in range(min(cap or len(ch.sigma), len(ch.sigma))):
        if ch.sigma[i] == 0:
            break
        codes = np.round(ch.v[i] * ch.sigma[i] / step)
        if not codes.any():
            break
        kept.append((i, codes))
    if not kept:
        return np.broadcast_to(ch.mean_8bit, (t, s)), nbytes, 0, np.zeros(t)
    b = np.stack([codes * step / ch.sigma[i] for i, codes in kept]).astype(np.float32)
    c = np.round(((ch.centred @ b.T) @ np.linalg.pinv(b @ b.T)) / step)
    for j, (_, codes) in enumerate(kept):
        nbytes += deflated_bytes(codes) + deflated_bytes(c[:, j]) + 8
    return ch.mean_8bit + (c * step).astype(np.float32) @ b, nbytes, len(kept), (c != 0).sum(1)


def relative_rmse(reference_rgb, transform, coded):
    err = (transform.inverse(coded) - reference_rgb).astype(np.float64)
    return float(np.sqrt((err ** 2).sum() / (reference_rgb.astype(np.float64) ** 2).sum()))


def measure(a):
    start = time.time()
    d = onion_file.read(a.onion)
    x = d["x"]
    t, s, channels = x.shape
    if channels != 3:
        sys.exit(f"{a.onion}: the prototype codes RGB only (YCbCr for LDR, LogLuv for HDR)")
    transform = DOMAINS[a.domain] if a.domain != "auto" else (LogLuv if d["hdr"] else YCbCr)
    raw = d["source_views"] * d["source_lights"] * t * channels * (2 if d["hdr"] else 1)
    ycc = transform.forward(x)
    lo, hi = ycc.min((0, 1)), ycc.max((0, 1))
    chans = [Channel(np.ascontiguousarray(ycc[:, :, c]), a.max_components) for c in range(channels)]
    print(f"{a.onion}: {t} texels x {s} samples, {transform.name}, factorized in {time.time() - start:.0f} s",
          flush=True)
    rows = []
    counts = [0] * channels  # the baseline's allocation: next component to the largest next sigma
    ladder = []
    for _ in range(a.max_components * 2):
        ladder.append(tuple(counts))
        nxt = [ch.sigma[k] if k < a.max_components else -1 for ch, k in zip(chans, counts)]
        counts[int(np.argmax(nxt))] += 1
    for ks in [ladder[i] for i in (1, 3, 6, 10, 16, 24, 36, 54, 80, 120, 180, 260, 360) if i < len(ladder)]:
        rec = np.empty_like(ycc)
        nbytes = 0
        for c, ch in enumerate(chans):
            rec[:, :, c], b = baseline(ch, ks[c])
            nbytes += b
        rec = np.clip(rec, lo, hi)  # as pca_baseline's decoder does (LogLuv's L: an error is a factor)
        rows.append(dict(codec="pca8", K=list(ks), bytes=nbytes, ratio=raw / nbytes,
                         rel_rmse=relative_rmse(x, transform, rec)))
        print(json.dumps(rows[-1]), flush=True)
    save = {(None if c == "none" else int(c), float(st)) for c, st in (p.split(":") for p in a.save or [])}
    for cap in [None if c == "none" else int(c) for c in a.caps]:
        for step in a.steps:
            rec = np.empty_like(ycc)
            nbytes, kept, nonzero = 0, [], np.zeros(t)
            for c, ch in enumerate(chans):
                rec[:, :, c], b, k, nz = transform_coded(ch, step * transform.step_scale[c], cap)
                nbytes, nonzero = nbytes + b, nonzero + nz
                kept.append(k)
            rec = np.clip(rec, lo, hi)  # as the PCA decoder clamps to the channel's input range
            rows.append(dict(codec="tc", cap=cap, step=step, K=kept, bytes=nbytes, ratio=raw / nbytes,
                             rel_rmse=relative_rmse(x, transform, rec), nonzero_per_texel_mean=float(nonzero.mean()),
                             nonzero_per_texel_p95=float(np.percentile(nonzero, 95))))
            if (cap, step) in save:
                rows[-1]["decoded"] = f"{a.save_prefix}-tc-cap{cap}-step{step}.onionBTF"
                onion_file.write_like(a.onion, rows[-1]["decoded"], transform.inverse(rec))
            print(json.dumps(rows[-1]), flush=True)
    with open(a.out, "w") as f:
        json.dump(rows, f, indent=1)
    print(f"{len(rows)} rows in {a.out}, {time.time() - start:.0f} s")


def prepare(a):
    import rd
    study = rd.RateDistortion(argparse.Namespace(build=a.build, out=a.work, side=a.side, thresholds=[], factor_steps=[],
                                                 edit=None,
                                                 workers=1, materials=[a.material], reuse=None, timeout=7200))
    if not os.path.exists(study.onion(a.material)):
        study.prepare(a.material)
    point = f"{a.material}-mlvq-default"
    code = study.p("code", point + ".codeBTF")
    _, r = study.tools.run_report(f"compress-{point}", "compressor",
                                  [os.path.join(study.configs, "compress.xml"), study.onion(a.material), code],
                                  study.report(f"compress-{point}"))
    _, q = study.tools.run_report(f"compare-{point}", "previewer",
                                  [os.path.join(study.configs, "compare.xml"), study.onion(a.material), code,
                                   study.p("compare", point)], study.report(f"compare-{point}"))
    print(json.dumps(dict(material=a.material, codec="mlvq-default", bytes=r["output"]["bytes"],
                          rel_rmse=r["quality"]["relative_rmse"], psnr=q["quality"]["psnr"],
                          mssim=q["quality"]["mssim"], onion=study.onion(a.material), match=code,
                          reference=os.path.join(study.p("compare", point), "original.png"))), flush=True)


def render(a):
    env = dict(os.environ, POCL_CACHE_DIR=os.path.join(a.work, "pocl-cache"),
               BTFCUT_DATA_DIR=os.path.join(os.path.dirname(__file__), "..", "..", "data"))
    configs = os.path.join(os.path.dirname(__file__), "..", "..", "data", "configs")
    tool = lambda name: os.path.join(a.build, "bin", name)  # noqa: E731

    def run(args):
        r = subprocess.run(args, env=env, capture_output=True, text=True)
        if r.returncode:
            raise RuntimeError(" ".join(args) + "\n" + r.stderr[-2000:])

    def quality(decoded, tag):
        out = os.path.join(a.work, tag)
        run([tool("previewer"), os.path.join(configs, "compare.xml"), decoded, a.match, out + "-render", "--quiet",
             "--no-log-file"])
        run([tool("previewer"), os.path.join(configs, "previewer_quality.xml"), a.reference,
             os.path.join(out + "-render", "original.png"), out + "-difference.png", "--quiet", "--no-log-file",
             "--report", out + ".json"])
        with open(out + ".json") as f:
            q = json.load(f)["quality"]
        return q["psnr"], q["mssim"]

    def point(row):
        res = dict(row, material=a.material, codec="tc")
        res["psnr"], res["mssim"] = quality(row["decoded"], os.path.basename(row["decoded"])[:-9])
        pca = os.path.join(a.work, f"{a.material}-pca-{row['bytes']}.pcaBTF")
        run([tool("pca_baseline"), "--quiet", "--no-log-file", "--report", pca + ".json", "compress", a.onion, pca,
             "--bytes", str(row["bytes"])])
        with open(pca + ".json") as f:
            r = json.load(f)
        run([tool("pca_baseline"), "--quiet", "--no-log-file", "decode", pca, pca + ".onionBTF"])
        res["pca_bytes"], res["pca_rel_rmse"] = r["output"]["bytes"], r["quality"]["relative_rmse"]
        res["pca_psnr"], res["pca_mssim"] = quality(pca + ".onionBTF", os.path.basename(pca))
        os.remove(pca + ".onionBTF")
        os.remove(row["decoded"])  # 666 MB each at 64 x 64
        print(json.dumps(res), flush=True)
        return res

    with open(a.measured) as f:
        rows = [r for r in json.load(f) if "decoded" in r]
    with ThreadPoolExecutor(a.workers) as pool:
        results = list(pool.map(point, rows))
    with open(a.out, "w") as f:
        json.dump(results, f, indent=1)


CSV_COLUMNS = ["material", "codec", "cap", "step", "K", "bytes", "ratio", "rel_rmse", "psnr", "mssim",
               "nonzero_per_texel_mean", "pca_bytes", "pca_rel_rmse", "pca_psnr", "pca_mssim"]


def plot(a):
    """One CSV of every rendered prototype point, and per material rendered PSNR against bytes:
    the prototype, the PCA at its bytes, and the MLVQ and PCA rows of the study's CSVs (--study)."""
    import csv
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rows = []
    for path in a.rendered:
        with open(path) as f:
            rows += json.load(f)
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "transform-coding.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=CSV_COLUMNS, extrasaction="ignore")
        w.writeheader()
        for r in sorted(rows, key=lambda r: (r["material"], r["bytes"])):
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in r.items()})
    study = []
    for path in a.study or []:
        with open(path) as f:
            study += [r for r in csv.DictReader(f) if r.get("psnr")]
    for material in sorted({r["material"] for r in rows}):
        fig, ax = plt.subplots(figsize=(6.5, 4.4))
        mine = sorted((r for r in rows if r["material"] == material), key=lambda r: r["bytes"])
        ax.plot([r["bytes"] for r in mine], [r["psnr"] for r in mine], "o-", label="transform-coded (prototype)")
        ax.plot([r["pca_bytes"] for r in mine], [r["pca_psnr"] for r in mine], "s--", label="PCA at those bytes")
        # Markers only: the study's CSVs hold several setting families per material.
        for codec, style in (("mlvq", "^"), ("pca", "x")):
            sel = sorted((r for r in study if r["material"] == material and r["codec"] == codec),
                         key=lambda r: int(r["bytes"]))
            if sel:
                ax.plot([int(r["bytes"]) for r in sel], [float(r["psnr"]) for r in sel], style,
                        label=f"{codec.upper()} (rate-distortion study, every setting)")
        ax.set_xscale("log")
        ax.set_xlabel("file bytes")
        ax.set_ylabel("rendered PSNR against the onionBTF [dB]")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
        ax.set_title(f"{material}, 64 x 64: transform coding, PCA, MLVQ")
        fig.tight_layout()
        fig.savefig(os.path.join(a.out, f"tc-{material}.png"), dpi=110)
        plt.close(fig)


def main():
    ap = argparse.ArgumentParser(
        description="Prototype of a transform-coded factorization stage against the PCA baseline")
    sub = ap.add_subparsers(dest="command", required=True)
    q = sub.add_parser("prepare")
    q.add_argument("material")
    q.add_argument("--build", required=True)
    q.add_argument("--work", required=True)
    q.add_argument("--side", type=int, default=64)
    m = sub.add_parser("measure")
    m.add_argument("onion")
    m.add_argument("out")
    m.add_argument("--max-components", type=int, default=200)
    m.add_argument("--domain", choices=["auto"] + sorted(DOMAINS), default="auto",
                   help="auto: the Compressor's choice (YCbCr for LDR, LogLuv for HDR)")
    m.add_argument("--caps", nargs="*", default=["none", "64", "24"])
    m.add_argument("--steps", nargs="*", type=float, default=STEPS)
    m.add_argument("--save-prefix")
    m.add_argument("--save", nargs="*", help="CAP:STEP points whose decoded onionBTF to write")
    r = sub.add_parser("render")
    r.add_argument("material")
    r.add_argument("measured", help="the JSON of a measure run with --save")
    r.add_argument("out")
    r.add_argument("--onion", required=True)
    r.add_argument("--build", required=True)
    r.add_argument("--work", required=True)
    r.add_argument("--match", required=True, help="a codeBTF of the material (the Previewer's second input)")
    r.add_argument("--reference", required=True, help="original.png of a compare run on the onionBTF")
    r.add_argument("--workers", type=int, default=2)
    p = sub.add_parser("plot")
    p.add_argument("out", help="folder for transform-coding.csv and tc-MATERIAL.png")
    p.add_argument("rendered", nargs="+", help="JSONs of render runs")
    p.add_argument("--study", nargs="*", help="rd.csv files of the rate-distortion study, for the MLVQ rows")
    a = ap.parse_args()
    if a.command == "plot":
        plot(a)
    elif a.command == "prepare":
        prepare(a)
    elif a.command == "measure":
        if a.save and not a.save_prefix:
            ap.error("--save needs --save-prefix")
        measure(a)
    else:
        os.makedirs(a.work, exist_ok=True)
        render(a)


if __name__ == "__main__":
    main()
