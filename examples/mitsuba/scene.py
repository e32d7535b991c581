"""The bundled Mitsuba 3 scene: a sphere on a plane, both covered with one material, under a sky
environment map and a directional sun (docs/mitsuba.md). Any BSDF dict can stand in for the
material, so the same scene renders with btfcut, a roughconductor or the raw-data baseline."""

import math

import numpy as np

SUN_DEG = (45.0, 200.0)  # elevation from +z, azimuth from +x: towards the sun (the Previewer's sky)
SUN_IRRADIANCE = 2.0
SPHERE_TILES = 4
PLANE_TILES = 6


def write_sky(mi, path, width=128, height=64):
    """A lat-long sky written with Mitsuba's Bitmap (EXR): blue zenith, bright horizon, dark ground,
    the procedural sky of the Previewer in spirit (the sun itself is the directional light)."""
    rows = (np.arange(height) + 0.5) / height  # 0 = zenith, 1 = nadir
    elevation = (0.5 - rows) * math.pi  # above the horizon > 0
    up = np.clip(np.sin(elevation), 0, 1)[:, None]
    zenith, horizon, ground = np.array([0.25, 0.45, 0.9]), np.array([0.9, 0.9, 0.85]), np.array([0.08, 0.07, 0.06])
    sky = horizon + (zenith - horizon) * up ** 0.6
    colour = np.where((elevation > 0)[:, None], sky, ground)
    image = np.repeat(colour[:, None, :], width, axis=1).astype(np.float32)
    mi.Bitmap(image).write(path)


def build_scene(mi, bsdf_for_tiles, sky_path, resolution=256, spp=64, max_depth=3):
    """bsdf_for_tiles(tiles) -> a BSDF dict: the sphere and the plane repeat the texture differently."""
    T = mi.ScalarTransform4f
    e, a = (math.radians(x) for x in SUN_DEG)
    towards_sun = [math.cos(a) * math.sin(e), math.sin(a) * math.sin(e), math.cos(e)]
    return {
        "type": "scene",
        "integrator": {"type": "path", "max_depth": max_depth},
        "sensor": {
            "type": "perspective", "fov": 35, "fov_axis": "y",
            "to_world": T().look_at(origin=[0, -5.5, 2.6], target=[0, 0, 0.8], up=[0, 0, 1]),
            "film": {"type": "hdrfilm", "width": resolution, "height": resolution, "pixel_format": "rgb"},
            "sampler": {"type": "independent", "sample_count": spp},
        },
        # Mitsuba's lat-long map has +y up; the scene has +z up.
        "sky": {"type": "envmap", "filename": sky_path, "to_world": T().rotate([1, 0, 0], 90)},
        "sun": {"type": "directional", "direction": [-c for c in towards_sun], "irradiance": SUN_IRRADIANCE},
        "sphere": {"type": "sphere", "center": [0, 0, 1], "radius": 1, "bsdf": bsdf_for_tiles(SPHERE_TILES)},
        "plane": {"type": "rectangle", "to_world": T().scale([3, 3, 1]), "bsdf": bsdf_for_tiles(PLANE_TILES)},
    }
