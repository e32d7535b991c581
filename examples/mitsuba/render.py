"""Renders the bundled scene (scene.py: a sphere on a plane under a sky and a sun) with a codeBTF
through the btfcut Mitsuba 3 plugin; prints the render time and the BTF lookups per second.
Run through scripts/mitsuba/render.sh, which sets up the venv; docs/mitsuba.md."""

import argparse
import json
import os
import resource
import sys
import tempfile
import time

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)


def parse_args(argv):
    p = argparse.ArgumentParser(
        prog="render.sh", description="Render the bundled Mitsuba 3 scene with a codeBTF (docs/mitsuba.md).",
        formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    p.add_argument("codebtf", help="the compressed material (.codeBTF)")
    p.add_argument("output", help="the image to write (.exr, linear RGB)")
    p.add_argument("--spp", type=int, default=64, help="samples per pixel")
    p.add_argument("--resolution", type=int, default=256, help="image width and height in pixels")
    p.add_argument("--variant", default="llvm_ad_rgb", choices=["llvm_ad_rgb", "scalar_rgb"],
                   help="Mitsuba variant (llvm_ad_rgb needs LLVM 19: DRJIT_LIBLLVM_PATH)")
    p.add_argument("--report", help="write figures as JSON here")
    p.add_argument("--bsdf", default="btfcut", choices=["btfcut", "roughconductor", "raw-nn"],
                   help="the material: our plugin; Mitsuba's rough aluminium (no BTF); or the raw-data "
                        "nearest-neighbour baseline (what measuredbtf does, examples/mitsuba/raw_btf.py)")
    p.add_argument("--interpolation", default="4d", choices=["nearest", "4d", "6d"])
    p.add_argument("--sampling", default="btf", choices=["btf", "cosine"], help="btfcut's importance sampling")
    p.add_argument("--backend", default="auto", choices=["auto", "cpu", "opencl"], help="the Evaluator's backend")
    p.add_argument("--max-depth", type=int, default=3, help="path length (3: one bounce between sphere and plane)")
    a = p.parse_args(argv)
    if a.spp < 1 or a.resolution < 1 or a.max_depth < 1:
        p.error("--spp, --resolution and --max-depth must be at least 1")
    if not os.path.isfile(a.codebtf):
        p.error(f"{a.codebtf}: no such file")
    for path in (a.output, a.report):
        if path:  # checked before the render, not after it
            os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    return a


def write_atomically(path, write):
    """write(temp_path) then rename over `path`: a reader never sees half a file."""
    directory, name = os.path.split(os.path.abspath(path))
    stem, ext = os.path.splitext(name)
    fd, temp = tempfile.mkstemp(prefix=f".{stem}.", suffix=f".tmp{ext}", dir=directory)
    os.close(fd)
    try:
        write(temp)
        os.replace(temp, path)
    except BaseException:
        if os.path.exists(temp):
            os.unlink(temp)
        raise


def main(argv=None):
    a = parse_args(argv)
    import drjit as dr
    import mitsuba as mi

    mi.set_variant(a.variant)
    import btfcut.mitsuba
    import raw_btf
    import scene as bundled

    log = lambda text: print(text, file=sys.stderr, flush=True)  # noqa: E731
    if a.bsdf == "raw-nn":
        plugin = raw_btf.register(mi, progress=log)
        kind, sampling = "raw_nn_btf", "cosine"
    else:
        plugin = btfcut.mitsuba.register()
        kind, sampling = "btfcut", a.sampling
    path = os.path.abspath(a.codebtf)

    def bsdf_for_tiles(tiles):
        if a.bsdf == "roughconductor":
            return {"type": "roughconductor", "material": "Al", "distribution": "ggx", "alpha": 0.25}
        return {"type": kind, "filename": path, "interpolation": a.interpolation, "uv_scale": float(tiles),
                "sampling": sampling, "backend": a.backend}

    with tempfile.TemporaryDirectory(prefix="btfcut-mitsuba-") as work:
        sky = os.path.join(work, "sky.exr")
        bundled.write_sky(mi, sky)
        start = time.perf_counter()
        scene = mi.load_dict(bundled.build_scene(mi, bsdf_for_tiles, sky, a.resolution, a.spp, a.max_depth))
        load_seconds = time.perf_counter() - start
        log(f"rendering {a.resolution}x{a.resolution} at {a.spp} spp with {a.variant}, bsdf {a.bsdf}"
            f" (scene loaded in {load_seconds:.1f} s)")
        wall, cpu = time.perf_counter(), time.process_time()
        image = mi.render(scene)
        dr.eval(image)
        dr.sync_thread()
        wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
    write_atomically(a.output, lambda temp: mi.Bitmap(image).write(temp))

    used = plugin.instances if a.bsdf != "roughconductor" else []
    lookups = sum(b.lookups for b in used)
    lookup_seconds = sum(b.lookup_seconds for b in used)
    distinct = {id(b.material): b.material for b in used}.values()
    figures = {
        "codebtf": path, "output": os.path.abspath(a.output), "variant": a.variant, "bsdf": a.bsdf,
        "interpolation": a.interpolation, "sampling": sampling if a.bsdf != "roughconductor" else None,
        "resolution": a.resolution, "spp": a.spp, "max_depth": a.max_depth,
        "load_seconds": load_seconds, "render_seconds": wall, "render_cpu_seconds": cpu,
        # Lookups per second inside the BSDF's evaluate calls (NumPy conversion included), and the
        # seconds spent there and in BTF sampling (sample and pdf).
        "btf_lookups": lookups, "btf_lookup_seconds": lookup_seconds,
        "btf_lookups_per_second": lookups / lookup_seconds if lookup_seconds > 0 else 0.0,
        "btf_sampling_seconds": sum(b.sampling_seconds for b in used),
        "material_bytes": sum(m.file_bytes for m in distinct),
        "peak_rss_bytes": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024,
    }
    print(f"render: {wall:.2f} s wall, {cpu:.2f} s CPU; {lookups} BTF lookups in {lookup_seconds:.2f} s "
          f"({figures['btf_lookups_per_second'] / 1e6:.2f} M lookups/s), sampling "
          f"{figures['btf_sampling_seconds']:.2f} s; peak RSS "
          f"{figures['peak_rss_bytes'] / 2**20:.0f} MiB -> {a.output}")
    if a.report:
        write_atomically(a.report, lambda temp: open(temp, "w").write(json.dumps(figures, indent=2) + "\n"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
