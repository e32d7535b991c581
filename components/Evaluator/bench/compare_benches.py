# compare_benches.py: runs two bench_evaluator builds (a baseline and a candidate) alternately on one
# codeBTF and prints per-case medians and candidate/baseline ratios; the machine is shared and noisy.
#
#   python3 compare_benches.py BASELINE_BENCH CANDIDATE_BENCH FILE.codeBTF [--rounds N] [ARGS...]
#
# Each round runs both executables once (ARGS, any option the script does not know, go to both); the figure of a case
# in one round is that run's evaluations_per_second; medians are over the rounds.
import argparse
import json
import os
import statistics
import subprocess
import sys


def Run(bench, path, args, libraryPath):
    env = dict(os.environ)
    if libraryPath:
        env["LD_LIBRARY_PATH"] = libraryPath
    done = subprocess.run([bench, path, *args], capture_output=True, text=True, check=True, env=env)
    return json.loads(done.stdout)


def Cases(result):
    for path in ("opencl", "cpu"):
        for mode in ("nearest", "4d", "6d"):
            for kind in ("random", "coherent"):
                entry = result.get(path, {}).get(mode, {}).get(kind)
                if entry:
                    yield (path, mode, kind), entry["evaluations_per_second"], entry.get("kernel_evaluations_per_second")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("baseline")
    parser.add_argument("candidate")
    parser.add_argument("file")
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--candidate-extra", default="", help="more arguments for the candidate only")
    parser.add_argument("--baseline-library-path", default="",
                        help="LD_LIBRARY_PATH of the baseline only (a copied build whose RUNPATH points elsewhere)")
    options, options.args = parser.parse_known_args()
    figures = {"baseline": {}, "candidate": {}}
    for _ in range(options.rounds):
        for name in ("baseline", "candidate"):
            bench = getattr(options, name)
            args = options.args + (options.candidate_extra.split() if name == "candidate" else [])
            library = options.baseline_library_path if name == "baseline" else ""
            for case, wall, kernel in Cases(Run(bench, options.file, args, library)):
                figures[name].setdefault(case, []).append((wall, kernel))
    print(f"{'case':28} {'baseline M/s':>13} {'candidate M/s':>14} {'ratio':>6}   (medians of {options.rounds} rounds; kernel-only in brackets)")
    for case in figures["candidate"]:
        if case not in figures["baseline"]:
            continue
        base = statistics.median(w for w, _ in figures["baseline"][case])
        cand = statistics.median(w for w, _ in figures["candidate"][case])
        kernels = [k for _, k in figures["candidate"][case] if k]
        baseKernels = [k for _, k in figures["baseline"][case] if k]
        extra = ""
        if kernels and baseKernels:
            extra = f"   [{statistics.median(baseKernels) / 1e6:.2f} -> {statistics.median(kernels) / 1e6:.2f}]"
        print(f"{' '.join(case):28} {base / 1e6:13.2f} {cand / 1e6:14.2f} {cand / base:6.2f}{extra}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
