# Checks the transform-coding prototype (scripts/study/transform_coding.py) on an 8 x 8 stone_rough
# made by the real chain: that its numpy emulation of the PCA baseline gives the real pca_baseline's
# relative RMSE, that a saved decoded onionBTF is one the C++ reader accepts and holds what was
# measured, and that the one step behaves as a rate knob (coarser: fewer bytes, more error).
#
#   python transform_coding_check.py BUILD_DIR WORK_DIR
import argparse
import json
import os
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "scripts", "study"))
import numpy as np  # noqa: E402

import onion_file  # noqa: E402
import rd  # noqa: E402
import transform_coding  # noqa: E402

failures = []


def check(ok, what):
    print(("ok: " if ok else "FAILED: ") + what, flush=True)
    if not ok:
        failures.append(what)


def main():
    build, work = (os.path.abspath(p) for p in sys.argv[1:3])
    study = rd.RateDistortion(argparse.Namespace(build=build, out=work, side=8, thresholds=[], factor_steps=[],
                                                 edit=None, workers=1,
                                                 materials=["stone_rough"], reuse=None, timeout=600))
    onion = study.onion("stone_rough")
    if not os.path.exists(onion):
        study.prepare("stone_rough")
    measured = os.path.join(work, "measured.json")
    steps = [0.4, 0.2, 0.1, 0.05]
    transform_coding.measure(argparse.Namespace(onion=onion, out=measured, max_components=20, domain="auto",
                                                caps=["none"], steps=steps, save_prefix=os.path.join(work, "s"),
                                                save=["none:0.1"]))
    with open(measured) as f:
        rows = json.load(f)

    # The emulated baseline against the real tool at the same K per channel. The tool's SVD is the
    # Gram method at 64 texels, as numpy's; both quantize to 8 bits per vector and refit. 0.1 %
    # relative: float32 against float64 products move the rounding of a few codes, not the error
    # (they agree to 5 digits; 7-bit codes instead of 8 move it by 0.6 %).
    pca = [r for r in rows if r["codec"] == "pca8"]
    for row in (pca[1], pca[-1]):  # luminance only; every channel
        k = ",".join(str(c) for c in row["K"])
        report = os.path.join(work, f"pca-{k}.json")
        subprocess.run([os.path.join(build, "bin", "pca_baseline"), "--quiet", "--no-log-file", "--report", report,
                        "compress", onion, os.path.join(work, f"pca-{k}.pcaBTF"), "--components", k], check=True)
        with open(report) as f:
            real = json.load(f)["quality"]["relative_rmse"]
        check(abs(row["rel_rmse"] - real) <= 0.001 * real,
              f"emulated PCA K={k}: relative RMSE {row['rel_rmse']:.5f}, pca_baseline {real:.5f}")

    # A coarser step gives fewer bytes and more error: the step is the only rate knob.
    tc = sorted((r for r in rows if r["codec"] == "tc"), key=lambda r: r["step"])
    check(all(a["bytes"] > b["bytes"] for a, b in zip(tc, tc[1:])), "bytes fall as the step grows: "
          + ", ".join(f"{r['step']}: {r['bytes']}" for r in tc))
    check(all(a["rel_rmse"] < b["rel_rmse"] for a, b in zip(tc, tc[1:])), "error grows with the step: "
          + ", ".join(f"{r['step']}: {r['rel_rmse']:.4f}" for r in tc))
    check(all(np.isfinite(r["rel_rmse"]) and r["rel_rmse"] < 1 for r in rows), "every error finite and below 1")

    # The saved point: the C++ reader accepts it (header, sizes, every block's CRC), and the values
    # read back give the measured error (float32 written and read exactly; 1e-6 for the sum's order).
    saved = next(r for r in tc if "decoded" in r)
    subprocess.run([os.path.join(build, "bin", "pca_baseline"), "--quiet", "--no-log-file", "compress",
                    saved["decoded"], os.path.join(work, "reread.pcaBTF"), "--components", "1", "--no-quality"],
                   check=True)
    check(True, f"{saved['decoded']} read by the C++ reader")
    x, y = onion_file.read(onion)["x"].astype(np.float64), onion_file.read(saved["decoded"])["x"].astype(np.float64)
    again = float(np.sqrt(((y - x) ** 2).sum() / (x ** 2).sum()))
    check(abs(again - saved["rel_rmse"]) <= 1e-6,
          f"read back: relative RMSE {again:.7f}, measured {saved['rel_rmse']:.7f}")
    print("transform coding check: " + ("FAILED: " + "; ".join(failures) if failures else "passed"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
