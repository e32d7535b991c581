# What the accuracy-vs-time study sweeps: the materials of each mode and, per material, one point per
# knob value around the default (every other knob at its default, so each row isolates one knob).
from dataclasses import dataclass, field

# name, bundled material (data/materials/), Preprocessor config, channels
MATERIALS = {
    "diffuse": ("diffuse.xml", "preprocess_ubo2003.xml", 3),
    "specular": ("specular_shadowed.xml", "preprocess_ubo2003.xml", 3),
    "hdr": ("hdr_atrium.xml", "preprocess_atrium_hdr.xml", 3),
    "multispectral": ("multispectral.xml", "preprocess_utia.xml", 5),
    # without repeats (docs/synthesizer.md, "Materials that do not repeat"); not in quick mode
    "stone": ("stone_rough.xml", "preprocess_ubo2003.xml", 3),
    "lacquer": ("lacquer_glossy.xml", "preprocess_utia.xml", 3),
    "slate": ("slate_hdr.xml", "preprocess_atrium_hdr.xml", 3),
}

# side: texels per side; grid: onion discretization (None = the bundled 16 x 7 x 11 x 11);
# scene: compare image side (None = the bundled 160); knobs: materials that get every knob, the
# others get the default, other_thresholds (default: thresholds) and, unless other_interpolation is
# False, the decode interpolation; bench: bench_evaluator's query counts.
MODES = {
    "quick": dict(side=6, grid=(8, 4, 5, 5), scene=64, knobs=["specular"], workers=2,
                  materials=["diffuse", "specular", "hdr", "multispectral"],
                  thresholds=[0.8, 0.99], other_thresholds=[0.8], other_interpolation=False, float_bits=[4],
                  layouts=["hfm10", "split4d"], resamplers=[("nearest", 1), ("rbf-cpu", 16)],
                  modifiers=["mirror", "rotate+mirror"],
                  bench=["--queries", "32768", "--cpu-queries", "4096", "--repeats", "2"], timeout=300),
    "medium": dict(side=8, grid=None, scene=None, knobs=["diffuse", "specular"], workers=1,
                   thresholds=[0.8, 0.9, 0.99], float_bits=[4, 6, 12, 16],
                   layouts=["hfm10", "split1d", "split2d", "split3d", "split4d"],
                   resamplers=[("nearest", 1), ("rbf-cpu", 4), ("rbf-cpu", 16)],
                   modifiers=["rotate", "mirror", "rotate+mirror"],
                   bench=["--queries", "262144", "--cpu-queries", "32768", "--repeats", "3"], timeout=3600),
    # every knob on all four materials at 16 x 16 would take hours here (an hdr compression took
    # over 15 min under load): every knob on two, two workers
    "full": dict(side=16, grid=None, scene=None, knobs=["diffuse", "specular"],
                 workers=2, thresholds=[0.8, 0.9, 0.99], float_bits=[4, 6, 12, 16],
                 layouts=["hfm10", "split1d", "split2d", "split3d", "split4d"],
                 resamplers=[("nearest", 1), ("rbf-cpu", 4), ("rbf-cpu", 16)],
                 modifiers=["rotate", "mirror", "rotate+mirror"],
                 bench=["--queries", "262144", "--cpu-queries", "32768", "--repeats", "3"], timeout=7200),
}

DEFAULT_RESAMPLER = ("rbf-cpu", 8)
DEFAULT_THRESHOLD = 0.97  # every compare node of data/configs/pipelines/hfm10.xml


@dataclass
class Point:
    material: str
    knob: str        # "default" for the reference point of a material
    value: str
    resampler: tuple = DEFAULT_RESAMPLER
    config: str = "compress.xml"            # bundled Compressor config the variant starts from
    edits: dict = field(default_factory=dict)
    interpolation: str = "4d"
    method: str = "mlvq"                    # or "pca"
    match: tuple = ()                       # pca: the code_key of the MLVQ point whose size it takes

    @property
    def id(self):
        return f"{self.material}-{self.knob}-{self.value}".replace(".", "p").replace(" ", "_")

    @property
    def onion(self):
        """Which onionBTF the point compresses (one per material and resampler)."""
        kind, k = self.resampler
        return f"{self.material}-{kind}-k{k}"

    @property
    def code_key(self):
        """Points with the same key share one codeBTF (decode interpolation only changes the decode)."""
        return (self.onion, self.config, tuple(sorted(self.edits.items())), self.method, self.match)


def points(mode, materials, optional):
    """The sweep of `mode`; `optional` maps the knobs that depend on work not yet landed
    ("modifiers", "pca") to whether they are available. Returns (points, notes on what was left out)."""
    m = MODES[mode]
    out, notes = [], []
    for name in materials:
        spectral = MATERIALS[name][2] > 3
        base = {"spectral": True} if spectral else {}

        def add(knob, value, **kw):
            kw["edits"] = {**base, **kw.get("edits", {})}
            out.append(Point(name, knob, str(value), **kw))

        full = name in m["knobs"]
        add("default", "default")
        for t in m["thresholds"] if full else m.get("other_thresholds", m["thresholds"]):
            add("threshold", t, edits={"threshold": t})
        if full or m.get("other_interpolation", True):
            for interp in ("nearest", "6d"):
                add("interpolation", interp, interpolation=interp)
        if not full:
            continue
        add("search", "best", edits={"search": "best"})
        add("scaling", "off", edits={"scaling": False})
        # The bundled search is the candidate index; "index off" is the exhaustive search with the
        # exact pruning bound, "prune off" the exhaustive search without it (the thesis' search).
        add("index", "off", edits={"index": False})
        add("prune", "off", edits={"index": False, "prune": False})
        add("huffman", "off", edits={"huffman": "off"})
        add("optimize", "off", edits={"optimize": False})
        for bits in m["float_bits"]:
            add("floatBits", bits, edits={"floatBits": bits})
        for kind, k in m["resamplers"]:
            add("resampler", "nn" if kind == "nearest" else f"rbf k={k}", resampler=(kind, k))
        if spectral:
            notes.append(f"{name}: layouts skipped (the split layouts separate luminance and chrominance of RGB)")
        else:
            for layout in m["layouts"]:
                add("layout", layout, config=f"compress_{layout}.xml")
        if optional["modifiers"]:
            for which in m["modifiers"]:
                add("modifiers", which, config="compress_modifiers.xml", edits={"modifiers": which})
        else:
            notes.append(f"{name}: rotating/mirroring modifiers skipped (no data/configs/compress_modifiers.xml, or --skip)")
    # The PCA baseline at the size of each MLVQ default and threshold point (pca_baseline --match).
    for mlvq in [p for p in out if p.knob in ("default", "threshold")]:
        if optional["pca"]:
            value = "= default" if mlvq.knob == "default" else f"= threshold {mlvq.value}"
            out.append(Point(mlvq.material, "pca", value, method="pca", match=mlvq.code_key))
    if not optional["pca"]:
        notes.append("PCA baseline skipped (no pca_baseline in the build, or --skip)")
    return out, notes
