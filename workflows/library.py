# A material library for the workflow (workflows/Snakefile, docs/scale-out.md): reads and checks the
# YAML description, and writes OUT/library.csv and library.md from the tools' JSON reports.
"""Library description and summary table of the btfcut Snakemake workflow."""

import csv
import json
import os
import re
import sys

LAYOUTS = {"ubo2003": "preprocess_ubo2003.xml", "utia": "preprocess_utia.xml", "atrium": "preprocess_atrium_hdr.xml"}
KINDS = ("tempBTF", "onionBTF", "codeBTF", "stateBTF")  # what `keep` may name
MATERIAL_KEYS = {"name", "input", "layout", "shards", "preprocess", "resample", "compress"}
TOP_KEYS = {"materials", "keep"}
NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]*$")


class LibraryError(Exception):
    """A library description that cannot be run: names the file and the field."""


def load(path, config):
    """The checked library: `config` is the YAML as Snakemake read it (or as yaml.safe_load gives it)."""
    where = os.path.abspath(path)
    base = os.path.dirname(where)

    def fail(field, expected):
        raise LibraryError(f"{where}: {field}: {expected}")

    unknown = set(config) - TOP_KEYS - {"out", "bin", "data", "library"}
    if unknown:
        fail(sorted(unknown)[0], f"unknown key (expected {', '.join(sorted(TOP_KEYS))})")
    materials = config.get("materials")
    if not isinstance(materials, list) or not materials:
        fail("materials", "a non-empty list of {name, input, layout} entries")
    keep = config.get("keep", list(KINDS))
    if not isinstance(keep, list) or any(k not in KINDS for k in keep):
        fail("keep", f"a list of file kinds out of {', '.join(KINDS)}")
    checked, seen = [], set()
    for i, m in enumerate(materials):
        at = f"materials[{i}]"
        if not isinstance(m, dict):
            fail(at, "a mapping with name, input and layout")
        for key in sorted(set(m) - MATERIAL_KEYS):
            fail(f"{at}.{key}", f"unknown key (expected {', '.join(sorted(MATERIAL_KEYS))})")
        for key in ("name", "input", "layout"):
            if not isinstance(m.get(key), str) or not m[key]:
                fail(f"{at}.{key}", "a non-empty string")
        name = m["name"]
        if not NAME.match(name):
            fail(f"{at}.name", f"'{name}': letters, digits, '_', '.', '-' (it names files)")
        if name in seen:
            fail(f"{at}.name", f"'{name}' is used twice")
        seen.add(name)
        if m["layout"] not in LAYOUTS:
            fail(f"{at}.layout", f"'{m['layout']}': one of {', '.join(LAYOUTS)}")
        shards = m.get("shards", 0)
        if not isinstance(shards, int) or isinstance(shards, bool) or shards < 0 or shards > 1024:
            fail(f"{at}.shards", "an integer 0..1024 (0: one compressor run)")
        entry = {"name": name, "layout": m["layout"], "shards": shards, "input": os.path.join(base, m["input"])}
        for stage, default in (("preprocess", LAYOUTS[m["layout"]]), ("resample", "resample.xml"), ("compress", "compress.xml")):
            entry[stage] = os.path.join(base, m[stage]) if stage in m else os.path.join(config["data"], "configs", default)
            if not os.path.isfile(entry[stage]):
                fail(f"{at}.{stage}", f"'{entry[stage]}' is not a file")
        if not os.path.isdir(entry["input"]):
            fail(f"{at}.input", f"'{entry['input']}' is not a folder (the raw measurement)")
        checked.append(entry)
    return checked, keep


def _report(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


COLUMNS = ["name", "status", "shards", "ratio", "psnr_db", "mssim", "codebtf_bytes", "raw_bytes", "mean_ssim", "relative_rmse",
           "preprocess_s", "resample_s", "compress_s", "compress_critical_s", "compare_s"]


def row(out, material):
    """One material's figures from its reports ('' where a step has not run)."""
    name, shards = material["name"], material["shards"]
    reports = os.path.join(out, "reports")
    r = {c: "" for c in COLUMNS}
    r.update(name=name, shards=shards or "")
    seconds = lambda rep: round(rep["wall_seconds"], 2) if rep and "wall_seconds" in rep else ""
    r["preprocess_s"] = seconds(_report(os.path.join(reports, f"{name}.preprocess.json")))
    r["resample_s"] = seconds(_report(os.path.join(reports, f"{name}.resample.json")))
    final = _report(os.path.join(reports, f"{name}.compress.json" if not shards else f"{name}.merge.json"))
    if final and final.get("status") == "ok":
        r.update(ratio=round(final["compression_ratio"], 2), codebtf_bytes=final["output"]["bytes"], raw_bytes=final["raw"]["bytes"])
        quality = final.get("quality", {})
        r.update(mean_ssim=round(quality.get("mean_ssim", 0), 5), relative_rmse=round(quality.get("relative_rmse", 0), 5))
        if not shards:
            r["compress_s"] = r["compress_critical_s"] = seconds(final)
        else:
            # All work (CPU-side sum) and the critical path (seed, the slowest shard, merge).
            seed = _report(os.path.join(reports, f"{name}.seed.json"))
            parts = [_report(os.path.join(reports, f"{name}.shard{i}.json")) for i in range(shards)]
            if seed and all(parts):
                walls = [p["wall_seconds"] for p in parts]
                r["compress_s"] = round(seed["wall_seconds"] + sum(walls) + final["wall_seconds"], 2)
                r["compress_critical_s"] = round(seed["wall_seconds"] + max(walls) + final["wall_seconds"], 2)
    compare = _report(os.path.join(out, f"{name}.compare.json"))
    if compare and compare.get("status") == "ok":
        r.update(psnr_db=compare["compare"]["psnr"], mssim=round(compare["compare"]["mssim"], 5), compare_s=seconds(compare))
        r["status"] = "ok"
    else:
        r["status"] = "not done"  # failed, or not run yet: OUT/logs/NAME.*.log say which step
    if isinstance(r["psnr_db"], float):
        r["psnr_db"] = round(r["psnr_db"], 2)
    return r


def _atomic_write(path, text):
    tmp = f"{path}.tmp.{os.getpid()}"
    with open(tmp, "w", newline="") as f:
        f.write(text)
    os.replace(tmp, path)


def write_tables(out, materials, csv_path, md_path):
    rows = [row(out, m) for m in materials]
    lines = []

    class Lines:
        def write(self, s):
            lines.append(s)

    writer = csv.DictWriter(Lines(), fieldnames=COLUMNS, lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    _atomic_write(csv_path, "".join(lines))
    md = ["# Material library", "", "Ratio, PSNR and MSSIM (the Previewer's compare scene), codeBTF and raw bytes, the Compressor's own",
          "mean SSIM and relative RMSE, and wall seconds per step (sharded: all work, and seed + slowest shard + merge).", "",
          "| " + " | ".join(COLUMNS) + " |", "|" + "---|" * len(COLUMNS)]
    md += ["| " + " | ".join(str(r[c]) for c in COLUMNS) + " |" for r in rows]
    _atomic_write(md_path, "\n".join(md) + "\n")
    return rows


def main(argv):
    """library.py LIBRARY.yaml OUT DATA: the tables from whatever reports exist (after a failed run)."""
    import yaml

    library, out, data = argv[1:4]
    with open(library) as f:
        config = yaml.safe_load(f) or {}
    config["data"] = data
    try:
        materials, _ = load(library, config)
    except LibraryError as e:
        print(f"library: {e}", file=sys.stderr)
        return 2
    os.makedirs(out, exist_ok=True)
    rows = write_tables(out, materials, os.path.join(out, "library.csv"), os.path.join(out, "library.md"))
    failed = [r["name"] for r in rows if r["status"] != "ok"]
    print(f"library: {len(rows) - len(failed)} of {len(rows)} materials done" + (f"; not done: {', '.join(failed)}" if failed else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
