# The rate-distortion mode (scripts/study/run-rd.sh) end to end on an 8 x 8 stone: one MLVQ threshold,
# one factor step, the PCA at each file's bytes; every row complete and finite, the plots and the
# summary written, and the codecs' figures where they must be (the factor row is a factor-coded
# codeBTF, a larger step gives a smaller file). About a minute.
import csv
import math
import os
import shutil
import subprocess
import sys


def fail(message):
    print(f"rd check: FAILED: {message}")
    sys.exit(1)


def main():
    build, out = (os.path.abspath(p) for p in sys.argv[1:3])
    shutil.rmtree(out, ignore_errors=True)  # every row from this run
    script = os.path.join(os.path.dirname(__file__), "..", "..", "scripts", "study", "run-rd.sh")
    r = subprocess.run(["bash", script, "--side", "8", "--materials", "stone_rough", "--thresholds", "0.9",
                        "--factor-steps", "0.4", "1.6", "--workers", "2", build, out], capture_output=True, text=True)
    if r.returncode != 0:
        fail(f"run-rd.sh exited {r.returncode}:\n{r.stdout[-2000:]}\n{r.stderr[-2000:]}")
    with open(os.path.join(out, "rd.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    codecs = sorted(r["codec"] for r in rows)
    if codecs != ["factor", "factor", "mlvq", "pca", "pca", "pca"]:
        fail(f"rows of codecs {codecs}")
    for row in rows:
        if row["unreachable"]:
            continue
        for column in ("bytes", "psnr", "mssim", "onion_rel_rmse", "truth_rmse", "decode_4d_evals_per_s"):
            value = float(row[column])
            if not math.isfinite(value) or value <= 0:
                fail(f"{row['codec']} {row['setting']}: {column} = {row[column]}")
    factor = {r["setting"]: r for r in rows if r["codec"] == "factor"}
    if not int(factor["step 1.6"]["bytes"]) < int(factor["step 0.4"]["bytes"]):
        fail("a larger factor step did not give a smaller file")
    if not float(factor["step 0.4"]["onion_rel_rmse"]) < float(factor["step 1.6"]["onion_rel_rmse"]):
        fail("a smaller factor step did not give a smaller error")
    info = subprocess.run([os.path.join(build, "bin", "btfinfo"), os.path.join(out, factor["step 0.4"]["file"]),
                           "--json"], capture_output=True, text=True)
    if info.returncode != 0 or '"codec": "factor"' not in info.stdout:
        fail(f"the factor row's file is not a factor-coded codeBTF: {info.stdout[:300]} {info.stderr[:300]}")
    for name in ("summary.md", os.path.join("plots", "rd-stone_rough.png")):
        if not os.path.exists(os.path.join(out, name)):
            fail(f"{name} missing")
    print("rd check: passed")


if __name__ == "__main__":
    main()
