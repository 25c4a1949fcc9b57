"""make_references.py [--only NAME]

Renders the reference images of Aether's image tests with Mitsuba 3 (scalar_rgb variant, an
independent renderer) and writes, for each reference NAME, into tests/render/references/:

  NAME.exr         the mean radiance per pixel (RGB, float32)
  NAME-stderr.exr  the standard error of that mean per pixel and channel

Every setting that matters is recorded below (REFERENCES) or forced here: the box pixel filter
(each sample lands in one pixel, so pixels are independent), the resolution, the sample count
and the depth. Each reference is the mean of BATCHES renders with seeds 0, 1, ..., each with
spp / BATCHES samples per pixel; the standard error is the spread of the batches divided by
sqrt(BATCHES). (Mitsuba's `moment` integrator would give second moments in XYZ, from which the
variance of each RGB channel does not follow.) Running this again reproduces the files exactly.
"""
import argparse
import os
import sys
import tempfile
import xml.etree.ElementTree as ET

import mitsuba as mi
import numpy as np

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", ".."))

# name: (scene file relative to the repository, Mitsuba parameters)
REFERENCES = {
    "cornell-box": ("examples/scenes/cornell-box/scene.xml",
                    dict(resx=128, resy=128, spp=1024, max_depth=8)),
    "furnace": ("tests/render/scenes/furnace.xml",
                dict(resx=32, resy=32, spp=256, max_depth=-1)),
    "veach-mis": ("tests/render/scenes/veach-mis.xml",
                  dict(resx=128, resy=96, spp=4096, max_depth=4)),
    # Direct illumination (max depth 2), for examples/integrators/direct.aeth.
    "cornell-box-direct": ("examples/scenes/cornell-box/scene.xml",
                           dict(resx=128, resy=128, spp=4096, max_depth=2)),
    "veach-mis-direct": ("tests/render/scenes/veach-mis.xml",
                         dict(resx=128, resy=96, spp=4096, max_depth=2)),
    "envmap": ("tests/render/scenes/envmap.xml",
               dict(resx=96, resy=64, spp=4096, max_depth=3)),
    "materials": ("tests/render/scenes/materials.xml",
                  dict(resx=96, resy=64, spp=4096, max_depth=6)),
    "rough-glass": ("tests/render/scenes/rough-glass.xml",
                    dict(resx=96, resy=64, spp=4096, max_depth=8)),
}


BATCHES = 16


def prepared_scene(path):
    """The scene's XML with a box filter, as a temporary file beside the scene (so that its
    relative file names still resolve)."""
    tree = ET.parse(path)
    root = tree.getroot()
    for film in root.iter("film"):
        for rfilter in film.findall("rfilter"):
            film.remove(rfilter)
        ET.SubElement(film, "rfilter", {"type": "box"})
    handle, name = tempfile.mkstemp(suffix=".xml", dir=os.path.dirname(path))
    with os.fdopen(handle, "wb") as f:
        tree.write(f)
    return name


def render(name, scene_file, params):
    path = prepared_scene(os.path.join(ROOT, scene_file))
    batch = dict(params, spp=params["spp"] // BATCHES)
    try:
        scene = mi.load_file(path, **{k: str(v) for k, v in batch.items()})
    finally:
        os.remove(path)
    images = np.stack([np.array(mi.render(scene, seed=seed))[:, :, :3]
                       for seed in range(BATCHES)])
    mean = images.mean(axis=0)
    stderr = images.std(axis=0, ddof=1) / np.sqrt(BATCHES)
    out = os.path.join(ROOT, "tests", "render", "references")
    os.makedirs(out, exist_ok=True)
    for suffix, data in (("", mean), ("-stderr", stderr)):
        target = os.path.join(out, name + suffix + ".exr")
        mi.Bitmap(data.astype(np.float32)).write(target)
    print("%s: %dx%d, %d spp, mean %s, mean standard error %.2e"
          % (name, params["resx"], params["resy"], params["spp"],
             np.array2string(mean.reshape(-1, 3).mean(axis=0), precision=4), stderr.mean()))


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[2])
    parser.add_argument("--only", choices=sorted(REFERENCES), help="render one reference")
    args = parser.parse_args(argv)
    mi.set_variant("scalar_rgb")
    for name, (scene_file, params) in sorted(REFERENCES.items()):
        if args.only in (None, name):
            render(name, scene_file, params)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
