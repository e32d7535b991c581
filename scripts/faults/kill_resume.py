"""kill -9 a real compression at random moments and resume it each time (issue 15.5; benchmark,
not CI: it takes minutes). Usage: see kill-resume.sh, which calls this with the build folder.

One material goes through the bundled chain (synthesize, preprocess, resample) once; the bundled
compress.xml then runs uninterrupted for the reference codeBTF. After that, rounds of killed runs:
each attempt starts the compressor (fresh with --state, or --resume once a snapshot exists),
kills it with SIGKILL after a random delay, and records how far the snapshot had got and whether
the output existed; when an attempt finishes before its kill, the round's codeBTF must equal the
reference byte for byte. Rounds repeat until the asked number of kills has happened, so the kill
moments fall in every stage: before the first snapshot, in the seed and rest stages, in the
post-process (refinement, codebook optimisation) and in the output write. After every kill the
real output name either does not exist or holds the reference's bytes (never a partial file).
"""
import argparse
import json
import os
import random
import shutil
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "study"))
import variants  # noqa: E402  (the study's config helpers: material sizes, config copies)


def run(cmd, env, log):
    with open(log, "a") as f:
        f.write("$ " + " ".join(cmd) + "\n")
        f.flush()
        subprocess.run(cmd, env=env, stdout=f, stderr=f, check=True)


def texels_done(btfinfo, state, env):
    """Texels the snapshot holds (0 when there is none yet)."""
    if not os.path.exists(state):
        return 0
    text = subprocess.run([btfinfo, state], env=env, capture_output=True, text=True).stdout
    for line in text.splitlines():
        if line.strip().startswith("texels done"):
            return int(line.split(":", 1)[1].split()[0])
    raise RuntimeError(f"btfinfo gave no 'texels done' line for {state}:\n{text}")


def stale_temporaries(folder, name):
    return sorted(f for f in os.listdir(folder) if f.startswith("." + name + ".tmp."))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("build")
    ap.add_argument("out")
    ap.add_argument("--material", default="stone_rough", help="data/materials/NAME.xml (default stone_rough)")
    ap.add_argument("--side", type=int, default=32, help="texels per side (default 32)")
    ap.add_argument("--kills", type=int, default=20, help="kills in all (default 20)")
    ap.add_argument("--snapshot-texels", type=int, default=8, help="snapshot every N texels (default 8)")
    ap.add_argument("--seed", type=int, default=1, help="random seed of the kill moments")
    args = ap.parse_args()

    root = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
    bin_dir = os.path.join(os.path.abspath(args.build), "bin")
    tool = lambda name: os.path.join(bin_dir, name)  # noqa: E731
    out = os.path.abspath(args.out)
    os.makedirs(out, exist_ok=True)
    log = os.path.join(out, "kill-resume.log")
    env = dict(os.environ, BTFCUT_TEMP_DIR=os.path.join(out, "tmp"))
    quiet = ["--quiet", "--no-log-file", "--no-progress"]

    onion = os.path.join(out, "input.onionBTF")
    if not os.path.exists(onion):
        material = variants.material_variant(os.path.join(root, "data", "materials", args.material + ".xml"),
                                             os.path.join(out, "material.xml"), args.side)
        raw, temp = os.path.join(out, "raw"), os.path.join(out, "input.tempBTF")
        layout = ET.parse(material).getroot().find("Material").get("layout", "ubo2003")
        print(f"== chain: {args.material} at {args.side}x{args.side} ({layout} layout)", flush=True)
        run([tool("synthesizer"), material, raw, "--replace"] + quiet, env, log)
        run([tool("preprocessor"), os.path.join(root, "data", "configs", f"preprocess_{layout}.xml"), raw, temp] + quiet,
            env, log)
        run([tool("resampler"), os.path.join(root, "data", "configs", "resample.xml"), temp, onion] + quiet, env, log)
        shutil.rmtree(raw)

    # The bundled compress.xml, copied with a frequent snapshot (the snapshot settings are not part
    # of the resume fingerprint and do not change the bytes).
    config = variants.compressor_config(os.path.join(root, "data", "configs"), "compress.xml",
                                        os.path.join(out, "config"), {})
    tree = ET.parse(config)
    comp = tree.getroot().find("Compressor")
    for old in comp.findall("StateBTF"):
        comp.remove(old)
    ET.SubElement(comp, "StateBTF", texels=str(args.snapshot_texels), seconds="0")
    tree.write(config, encoding="UTF-8", xml_declaration=True)

    reference = os.path.join(out, "reference.codeBTF")
    start = time.monotonic()
    cpu0 = os.times()
    run([tool("compressor"), config, onion, reference] + quiet, env, log)
    whole = time.monotonic() - start
    cpu1 = os.times()
    whole_cpu = (cpu1.children_user - cpu0.children_user) + (cpu1.children_system - cpu0.children_system)
    ref_bytes = open(reference, "rb").read()
    total = args.side * args.side
    print(f"== uninterrupted: {whole:.1f} s wall, {whole_cpu:.1f} s CPU, {len(ref_bytes)} bytes", flush=True)

    rng = random.Random(args.seed)
    kills, rounds, attempts, failures = [], 0, 0, []
    work = os.path.join(out, "killed")
    while len(kills) < args.kills:
        rounds += 1
        shutil.rmtree(work, ignore_errors=True)
        os.makedirs(work)
        state, target = os.path.join(work, "run.stateBTF"), os.path.join(work, "out.codeBTF")
        while True:
            attempts += 1
            resume = os.path.exists(state)
            cmd = [tool("compressor"), config, onion, target, "--resume" if resume else "--state", state] + quiet
            process = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
            # Delays up to 40 % of the uninterrupted run: a resumed process re-reads its input and
            # rebuilds the index first, so a round takes several attempts and the moments spread.
            # Once the kills are all spent, the round runs to its end so that it is checked too.
            delay = rng.uniform(0.02, 0.4) * whole if len(kills) < args.kills else None
            try:
                _, err = process.communicate(timeout=delay)
                finished = True
            except subprocess.TimeoutExpired:
                process.kill()  # SIGKILL
                _, err = process.communicate()
                finished = False
            if finished:
                if process.returncode != 0:
                    failures.append(f"round {rounds}: exit {process.returncode}: {err.decode(errors='replace')[-400:]}")
                    break
                same = open(target, "rb").read() == ref_bytes
                print(f"   round {rounds} finished after {attempts} attempts: "
                      f"{'same bytes as the reference' if same else 'BYTES DIFFER'}", flush=True)
                if not same:
                    failures.append(f"round {rounds}: the resumed codeBTF differs from the reference")
                break
            done = texels_done(tool("btfinfo"), state, env)
            present = os.path.exists(target)
            if present and open(target, "rb").read() != ref_bytes:
                failures.append(f"kill {len(kills) + 1}: {target} exists but is not the reference (a partial file)")
            phase = ("before the first snapshot" if done == 0 and not present else
                     "output written" if present else
                     "post-process or write" if done >= total else f"search, {done}/{total} texels")
            kills.append({"round": rounds, "delay_s": round(delay, 2), "resumed": resume, "texels_done": done,
                          "output_present": present, "phase": phase,
                          "stale_temporaries": len(stale_temporaries(work, "out.codeBTF"))})
            print(f"   kill {len(kills):2d} after {delay:5.1f} s ({'resumed' if resume else 'fresh'}): {phase}", flush=True)
    phases = sorted({k["phase"].split(",")[0] for k in kills})
    summary = {"material": args.material, "side": args.side, "kills": len(kills), "rounds": rounds,
               "attempts": attempts, "uninterrupted_wall_s": round(whole, 2), "uninterrupted_cpu_s": round(whole_cpu, 2),
               "reference_bytes": len(ref_bytes), "phases": phases, "failures": failures, "kill_log": kills}
    with open(os.path.join(out, "kill-resume.json"), "w") as f:
        json.dump(summary, f, indent=2)
    print(f"== {len(kills)} kills in {rounds} rounds ({attempts} processes); phases hit: {', '.join(phases)}")
    print(f"== {'every round ended at the reference bytes' if not failures else 'FAILURES:'}")
    for f in failures:
        print("   " + f)
    print(f"== figures: {os.path.join(out, 'kill-resume.json')}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
