"""bench_evaluator's --mode/--backend/--set filters: only the chosen cases run, under the usual JSON keys.
   bench_filters_test.py BENCH_EVALUATOR GOLDEN.codeBTF"""
import json
import subprocess
import sys

bench, golden = sys.argv[1], sys.argv[2]
run = subprocess.run([bench, golden, "--mode", "4d", "--backend", "cpu", "--repeats", "1", "--cpu-queries", "4096",
                      "--quiet", "--no-log-file"], capture_output=True, text=True, check=True)
figures = json.loads(run.stdout)
assert "opencl" not in figures and "opencl_precise_math" not in figures, figures.keys()
assert set(figures["cpu"]) == {"4d", "threads"}, figures["cpu"].keys()
for case in ("random", "coherent"):
    entry = figures["cpu"]["4d"][case]
    assert entry["queries"] == 4096 and entry["evaluations_per_second"] > 0, entry
run = subprocess.run([bench, golden, "--mode", "nearest", "--backend", "cpu", "--set", "coherent", "--repeats", "1",
                      "--cpu-queries", "4096", "--quiet", "--no-log-file"], capture_output=True, text=True, check=True)
figures = json.loads(run.stdout)
assert set(figures["cpu"]["nearest"]) == {"coherent"}, figures["cpu"]["nearest"].keys()
bad = subprocess.run([bench, golden, "--mode", "5d"], capture_output=True, text=True)
assert bad.returncode != 0 and "5d" in bad.stderr, (bad.returncode, bad.stderr)
print("bench_evaluator filters: ok")
