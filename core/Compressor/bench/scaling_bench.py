#!/usr/bin/env python3
"""How the Compressor's time and memory grow with the texel count (docs/compressor.md, "How it scales").

    scaling_bench.py BUILD OUT [--materials default stone_rough] [--sides 32 64 128 256]
                     [--config data/configs/compress.xml] [--compressor OTHER_BUILD/bin/compressor ...]

Each material is synthesized at each side through the bundled chain (synthesize, preprocess,
resample; cached in OUT, so a second run only compresses), then compressed with the given
config. Every run is measured by the kernel's accounting of the child process (wait4: user and
system CPU seconds, peak resident set); wall seconds from a monotonic clock. Several
--compressor binaries (e.g. an older build) run side by side, alternating on every input, so
that a comparison between builds is taken under the same load. Prints one table row per run and
writes OUT/scaling.csv and OUT/scaling.json (with each run's --report). The machine should be
quiet: the CPU utilisation column is (user + system) / wall, so other load lowers it.
"""
import argparse
import csv
import json
import os
import resource
import shutil
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "scripts", "study"))
import variants  # noqa: E402  (material sizes)

QUIET = ["--quiet", "--no-log-file", "--no-progress"]


class StepError(RuntimeError):
    pass


def run(cmd, env, log):
    with open(log, "a") as f:
        f.write("$ " + " ".join(cmd) + "\n")
        f.flush()
        p = subprocess.run(cmd, env=env, stdout=f, stderr=subprocess.STDOUT)
    if p.returncode != 0:
        raise StepError(f"{os.path.basename(cmd[0])} exited {p.returncode}: see {log}")


def measured(cmd, env, log):
    """Runs cmd; returns wall s, user s, system s, peak RSS bytes (wait4 of this child alone)."""
    with open(log, "a") as f:
        f.write("$ " + " ".join(cmd) + "\n")
        f.flush()
        start = time.monotonic()
        p = subprocess.Popen(cmd, env=env, stdout=f, stderr=subprocess.STDOUT)
        _, status, usage = os.wait4(p.pid, 0)
        wall = time.monotonic() - start
    if os.waitstatus_to_exitcode(status) != 0:
        raise StepError(f"{cmd[0]} exited {os.waitstatus_to_exitcode(status)}: see {log}")
    return wall, usage.ru_utime, usage.ru_stime, usage.ru_maxrss * 1024


def onion_for(build, out, material, side, env, log):
    folder = os.path.join(out, f"{material}-{side}")
    onion = os.path.join(folder, "input.onionBTF")
    if os.path.exists(onion):
        return onion
    os.makedirs(folder, exist_ok=True)
    tool = lambda name: os.path.join(build, "bin", name)  # noqa: E731
    xml = variants.material_variant(os.path.join(ROOT, "data", "materials", material + ".xml"),
                                    os.path.join(folder, "material.xml"), side)
    layout = ET.parse(xml).getroot().find("Material").find("Output").get("layout", "ubo2003")
    raw, temp = os.path.join(folder, "raw"), os.path.join(folder, "input.tempBTF")
    print(f"== chain: {material} at {side}x{side}", flush=True)
    run([tool("synthesizer"), xml, raw, "--replace"] + QUIET, env, log)
    run([tool("preprocessor"), os.path.join(ROOT, "data", "configs", f"preprocess_{layout}.xml"), raw, temp] + QUIET,
        env, log)
    shutil.rmtree(raw)
    run([tool("resampler"), os.path.join(ROOT, "data", "configs", "resample.xml"), temp, onion + ".part"] + QUIET,
        env, log)
    os.remove(temp)
    os.rename(onion + ".part", onion)
    return onion


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("build")
    ap.add_argument("out")
    ap.add_argument("--materials", nargs="+", default=["default", "stone_rough"])
    ap.add_argument("--sides", nargs="+", type=int, default=[32, 64, 128, 256])
    ap.add_argument("--config", default=os.path.join(ROOT, "data", "configs", "compress.xml"))
    ap.add_argument("--compressor", nargs="+", help="compressor binaries to compare (default BUILD/bin/compressor)")
    ap.add_argument("--repeat", type=int, default=1, help="runs of each binary per input (median reported)")
    ap.add_argument("--extra", nargs="*", default=[], help="more compressor arguments (e.g. --threads 1)")
    ap.add_argument("--prepare-only", action="store_true", help="only synthesize the inputs (e.g. ahead of a quiet hour)")
    args = ap.parse_args()
    build = os.path.abspath(args.build)
    out = os.path.abspath(args.out)
    os.makedirs(out, exist_ok=True)
    log = os.path.join(out, "scaling.log")
    env = dict(os.environ, BTFCUT_TEMP_DIR=os.path.join(out, "tmp"))
    binaries = [os.path.abspath(b) for b in (args.compressor or [os.path.join(build, "bin", "compressor")])]
    rows = []
    header = f"{'material':<12} {'side':>5} {'binary':<28} {'wall s':>8} {'CPU s':>8} {'CPU %':>6} " \
             f"{'s/texel':>9} {'peak RSS GiB':>12} {'bytes':>10} {'ratio':>8} {'mean SSIM':>9} {'rel RMSE':>8}"
    try:
        for material in args.materials:
            for side in args.sides:
                onion = onion_for(build, out, material, side, env, log)
                if args.prepare_only:
                    continue
                runs = {b: [] for b in binaries}
                for rep in range(args.repeat):
                    for k, binary in enumerate(binaries):
                        code = os.path.join(out, f"{material}-{side}", f"out{k}.codeBTF")
                        report = code + ".json"
                        wall, user, system, rss = measured(
                            [binary, args.config, onion, code, "--report", report] + QUIET + args.extra, env, log)
                        with open(report) as f:
                            rep_json = json.load(f)
                        runs[binary].append((wall, user, system, rss, rep_json))
                for k, binary in enumerate(binaries):
                    done = sorted(runs[binary], key=lambda r: r[0])
                    wall, user, system, rss, rep_json = done[len(done) // 2]
                    texels = side * side
                    row = {
                        "material": material, "side": side, "binary": binary, "texels": texels,
                        "wall_seconds": round(wall, 2), "cpu_seconds": round(user + system, 2),
                        "user_seconds": round(user, 2), "system_seconds": round(system, 2),
                        "cpu_utilisation": round((user + system) / wall, 3) if wall > 0 else 0,
                        "seconds_per_texel": round(wall / texels, 5), "peak_rss_bytes": rss,
                        "bytes": rep_json["output"]["bytes"], "ratio": round(rep_json["compression_ratio"], 2),
                        "mean_ssim": round(rep_json["quality"]["mean_ssim"], 5),
                        "relative_rmse": round(rep_json["quality"]["relative_rmse"], 5),
                        "phases": rep_json.get("phases", {}), "runs": len(done),
                        "all_wall_seconds": [round(r[0], 2) for r in runs[binary]],
                    }
                    rows.append(row)
                    if len(rows) == 1:
                        print(header)
                    print(f"{material:<12} {side:>5} {os.path.relpath(binary, ROOT)[-28:]:<28} {row['wall_seconds']:>8.1f} "
                          f"{row['cpu_seconds']:>8.1f} {100 * row['cpu_utilisation']:>5.0f}% {row['seconds_per_texel']:>9.5f} "
                          f"{rss / 2**30:>12.2f} {row['bytes']:>10} {'1:%.1f' % row['ratio']:>8} {row['mean_ssim']:>9.5f} "
                          f"{row['relative_rmse']:>8.5f}", flush=True)
    except StepError as e:
        print(f"scaling_bench: {e}", file=sys.stderr)
        return 1
    finally:
        if rows:
            with open(os.path.join(out, "scaling.csv"), "w", newline="") as f:
                fields = [k for k in rows[0] if k not in ("phases", "all_wall_seconds")]
                w = csv.DictWriter(f, fieldnames=fields, extrasaction="ignore")
                w.writeheader()
                w.writerows(rows)
            with open(os.path.join(out, "scaling.json"), "w") as f:
                json.dump(rows, f, indent=1)
    print(f"wrote {os.path.join(out, 'scaling.csv')} and scaling.json")
    return 0


if __name__ == "__main__":
    sys.exit(main())
