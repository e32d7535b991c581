"""The figures of docs/mitsuba.md in one run: the bundled scene rendered by each contender in its
own process (so that each has its own peak memory), one after the other on the same machine, then
one table. Contenders: btfcut (llvm_ad_rgb, BTF and cosine sampling), Mitsuba's roughconductor,
the raw-data nearest-neighbour baseline (raw_btf.py), and btfcut and roughconductor in scalar_rgb
at a smaller size (--scalar-resolution, --scalar-spp: a Python call per sample takes hours at
256 x 256 x 64).

    benchmark.sh CODE.codeBTF OUT_DIR [--spp 64] [--resolution 256] [--scalar-resolution 64] [--scalar-spp 4]
"""

import argparse
import json
import os
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))


def contenders(a):
    big = ["--resolution", str(a.resolution), "--spp", str(a.spp), "--variant", "llvm_ad_rgb"]
    small = ["--resolution", str(a.scalar_resolution), "--spp", str(a.scalar_spp), "--variant", "scalar_rgb"]
    return [
        ("btfcut-llvm-btf", big + ["--bsdf", "btfcut", "--sampling", "btf"]),
        ("btfcut-llvm-cosine", big + ["--bsdf", "btfcut", "--sampling", "cosine"]),
        ("roughconductor-llvm", big + ["--bsdf", "roughconductor"]),
        ("raw-nn-llvm", big + ["--bsdf", "raw-nn"]),
        ("btfcut-scalar-btf", small + ["--bsdf", "btfcut", "--sampling", "btf"]),
        ("roughconductor-scalar", small + ["--bsdf", "roughconductor"]),
    ]


def main():
    p = argparse.ArgumentParser(prog="benchmark.sh", description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    p.add_argument("codebtf")
    p.add_argument("out_dir")
    p.add_argument("--spp", type=int, default=64)
    p.add_argument("--resolution", type=int, default=256)
    p.add_argument("--scalar-resolution", type=int, default=64)
    p.add_argument("--scalar-spp", type=int, default=4)
    p.add_argument("--only", nargs="*", help="run only these contenders (names as in the table)")
    a = p.parse_args()
    os.makedirs(a.out_dir, exist_ok=True)
    rows = []
    for name, args in contenders(a):
        if a.only and name not in a.only:
            continue
        report = os.path.join(a.out_dir, name + ".json")
        print(f"benchmark: {name}", file=sys.stderr, flush=True)
        subprocess.run([sys.executable, os.path.join(here, "render.py"), a.codebtf,
                        os.path.join(a.out_dir, name + ".exr"), "--report", report, *args], check=True)
        with open(report) as f:
            rows.append((name, json.load(f)))
    print("| contender | size, spp | render s (wall) | CPU s | BTF lookups | M lookups/s | sampling s | peak RSS MiB | material bytes |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name, r in rows:
        print(f"| {name} | {r['resolution']}², {r['spp']} | {r['render_seconds']:.1f} | {r['render_cpu_seconds']:.1f} | "
              f"{r['btf_lookups']} | {r['btf_lookups_per_second'] / 1e6:.2f} | {r['btf_sampling_seconds']:.1f} | "
              f"{r['peak_rss_bytes'] / 2**20:.0f} | {r['material_bytes']} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
