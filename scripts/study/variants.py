# Config variants of the accuracy-vs-time study, derived from the bundled XML (data/configs/) with
# xml.etree: every sweep point changes exactly the attributes of its knob and nothing else.
import os
import re
import threading
import xml.etree.ElementTree as ET


def _parse(path):
    """ET.parse without the comments: some bundled comments hold "--" (e.g. "--report"), which
    pugixml accepts and expat does not."""
    with open(path, encoding="utf-8") as f:
        text = re.sub(r"<!--.*?-->", "", f.read(), flags=re.S)
    return ET.ElementTree(ET.fromstring(text.encode("utf-8")))


def _write(tree, path):
    """Atomically (parallel jobs may write the same shared config)."""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    ET.indent(tree, space="  ")
    tmp = f"{path}.{os.getpid()}.{threading.get_ident()}.tmp"
    tree.write(tmp, encoding="UTF-8", xml_declaration=True)
    os.replace(tmp, path)


def _nodes(pipeline):
    return pipeline.getroot().findall("Node")


# --- pipeline edits (on an ElementTree of a <Pipeline> file) ---------------------------------

def set_threshold(pipeline, value):
    """Every compare node's threshold, for LDR and HDR inputs alike (hdrThreshold dropped)."""
    for n in _nodes(pipeline):
        if "threshold" in n.attrib:
            n.set("threshold", str(value))
            n.attrib.pop("hdrThreshold", None)


def set_leaf_threshold(pipeline, value):
    """The threshold of every compare node below the colour transform (the bundled pipelines' P2,
    P1, I2, I1: the luminance and chrominance leaves); the nodes above keep theirs. Applied after
    `threshold` (knob order), so that "threshold=T leafThreshold=L" is T above and L below."""
    nodes = {n.get("id"): n for n in _nodes(pipeline)}
    below, todo = set(), [n.get("child") for n in nodes.values() if n.get("type") == "Transform"]
    while todo:
        node = nodes.get(todo.pop())
        if node is None or node.get("id") in below:
            continue
        below.add(node.get("id"))
        todo += [node.get("child")] + [o.get("target") for o in node.findall("Output")]
    if not below:
        raise ValueError("leafThreshold: the pipeline has no Transform node to be below of")
    for i in below:
        if "threshold" in nodes[i].attrib:
            nodes[i].set("threshold", str(value))
            nodes[i].attrib.pop("hdrThreshold", None)


def set_search(pipeline, mode):
    for n in _nodes(pipeline):
        if "compare" in n.attrib:
            n.set("search", mode)


def set_prune(pipeline, on):
    for u in pipeline.getroot().findall("CompareUnit"):
        if u.get("type", "").startswith("Block"):
            u.set("prune", "true" if on else "false")


def set_index(pipeline, on):
    """The candidate index of the block units (docs/compressor.md, "Candidate index"); off is the
    exhaustive search."""
    for u in pipeline.getroot().findall("CompareUnit"):
        if u.get("type", "").startswith("Block"):
            u.set("index", "true" if on else "false")


def drop_scaling(pipeline):
    """Every node compares with the plain unit: the scaling modifier (4.4.5) off."""
    for n in _nodes(pipeline):
        if n.get("compare", "").endswith("Scaling"):
            n.set("compare", n.get("compare")[: -len("Scaling")])


def make_spectral(pipeline):
    """hfm10 without the colour transform and the luminance/chrominance split: M passes straight
    to the luminance branch (P2, P1), which then carries every band. For > 3 channels."""
    root = pipeline.getroot()
    by_id = {n.get("id"): n for n in _nodes(pipeline)}
    transform = next(n for n in _nodes(pipeline) if n.get("type") == "Transform")
    split = by_id[transform.get("child")]
    targets = [o.get("target") for o in split.findall("Output")]
    parent = next(n for n in _nodes(pipeline) if n.get("child") == transform.get("id"))
    parent.set("child", targets[0])
    removed = {transform.get("id"), split.get("id")}
    # the chrominance branch: everything reachable from the second output only
    todo = list(targets[1:])
    while todo:
        nid = todo.pop()
        removed.add(nid)
        if by_id[nid].get("child"):
            todo.append(by_id[nid].get("child"))
    for nid in removed:
        root.remove(by_id[nid])


def keep_modifiers(pipeline, which):
    """On a pipeline with rotate/mirror attributes (pipelines/modifiers.xml): keep only `which`
    ("rotate", "mirror" or "rotate+mirror") of them."""
    keep = set(which.split("+"))
    for n in _nodes(pipeline):
        for attr in ("rotate", "mirror"):
            if attr not in keep:
                n.attrib.pop(attr, None)


PIPELINE_EDITS = {
    "modifiers": keep_modifiers,
    "threshold": set_threshold,
    "leafThreshold": set_leaf_threshold,
    "search": set_search,
    "prune": set_prune,
    "index": set_index,
    "scaling": lambda p, on: None if on else drop_scaling(p),
    "spectral": lambda p, on: make_spectral(p) if on else None,
}

OPTION_ATTRS = {"floatBits": "floatBits", "hdrLuminanceBits": "hdrLuminanceBits", "huffman": "huffman",
                "optimize": "optimizeCodebooks", "refine": "refine"}


def compressor_config(configs_dir, base, out_dir, edits):
    """Writes out_dir/compress.xml from configs_dir/base with its Pipeline and Stages files copied
    beside it and `edits` ({knob: value}, knobs of PIPELINE_EDITS or OPTION_ATTRS) applied."""
    tree = _parse(os.path.join(configs_dir, base))
    comp = tree.getroot().find("Compressor")
    ids = None
    for element, sub in (("Pipeline", "pipelines"), ("Stages", "stages")):
        e = comp.find(element)
        src = e.get("src")
        if src is None:
            continue
        part = _parse(os.path.join(configs_dir, src))
        if element == "Pipeline":
            for knob, value in edits.items():
                if knob in PIPELINE_EDITS:
                    PIPELINE_EDITS[knob](part, value)
            ids = {n.get("id") for n in _nodes(part)}
        elif ids is not None:
            # stage overrides of nodes an edit removed (make_spectral) would be config errors
            for stage in part.getroot().findall("Stage"):
                for n in stage.findall("Node"):
                    if n.get("id") not in ids:
                        stage.remove(n)
        name = os.path.join(sub, os.path.basename(src))
        _write(part, os.path.join(out_dir, name))
        e.set("src", name)
    options = comp.find("CodeBTF").find("Options")
    if options is None:
        options = ET.SubElement(comp.find("CodeBTF"), "Options")
    for knob, value in edits.items():
        if knob in OPTION_ATTRS:
            options.set(OPTION_ATTRS[knob], str(value).lower() if isinstance(value, bool) else str(value))
    unknown = set(edits) - set(PIPELINE_EDITS) - set(OPTION_ATTRS)
    if unknown:
        raise ValueError(f"compressor_config: unknown knobs {sorted(unknown)}")
    path = os.path.join(out_dir, "compress.xml")
    _write(tree, path)
    return path


def factor_config(configs_dir, out_dir, step):
    """Writes out_dir/compress.xml: compress_factor.xml with <Factor step> set (the factor codec's
    one rate knob)."""
    tree = _parse(os.path.join(configs_dir, "compress_factor.xml"))
    tree.getroot().find("Compressor").find("Factor").set("step", str(step))
    path = os.path.join(out_dir, "compress.xml")
    _write(tree, path)
    return path


def resampler_config(configs_dir, base, path, interpolator, k, grid):
    """A Resampler config from configs_dir/base with the interpolator type, k and (optionally) the
    discretization (viewAzimuths, viewElevations, alphas, betas) replaced."""
    tree = _parse(os.path.join(configs_dir, base))
    r = tree.getroot().find("Resampler")
    i = r.find("Interpolator")
    i.set("type", interpolator)
    if interpolator == "nearest":
        for a in ("k", "shape", "epsilon", "regularization", "normalize", "clampNegative", "weights"):
            i.attrib.pop(a, None)
    else:
        i.set("k", str(k))
    if grid:
        d = r.find("Discretization")
        for name, value in zip(("viewAzimuths", "viewElevations", "alphas", "betas"), grid):
            d.set(name, str(value))
    _write(tree, path)
    return path


def compare_config(configs_dir, scenes_dir, path, interpolation, scene_side):
    """The Previewer's compare.xml with the interpolation set and its scenes copied to scenes_dir
    (rendered at scene_side x scene_side pixels when given)."""
    tree = _parse(os.path.join(configs_dir, "compare.xml"))
    c = tree.getroot().find("Previewer").find("Compare")
    c.set("interpolation", interpolation)
    for s in c.findall("Scene"):
        src = os.path.normpath(os.path.join(configs_dir, s.get("src")))
        scene = _parse(src)
        if scene_side:
            scene.getroot().set("width", str(scene_side))
            scene.getroot().set("height", str(scene_side))
        out = os.path.join(scenes_dir, os.path.basename(src))
        if not os.path.exists(out):
            _write(scene, out)
        s.set("src", os.path.abspath(out))
    _write(tree, path)
    return path


def material_variant(path, out_path, side):
    """A Synthesizer material at side x side texels (the bundled ones are 32 x 32)."""
    tree = _parse(path)
    m = tree.getroot().find("Material")
    m.set("width", str(side))
    m.set("height", str(side))
    _write(tree, out_path)
    return out_path
