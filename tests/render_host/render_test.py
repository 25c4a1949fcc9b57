"""render_test.py TOOL SOURCE_DIR WORK_DIR

The renderer's side of `aethc render`, through render-plugin (TOOL) and the hand-written plugin
plugins/constant.cpp, whose radiance for pixel (x, y) is (r, x, y): the images hold what the
plugin computed for each pixel, in every format asked for; the scene's integrator parameters and
the command line reach the plugin; errors in them leave no image behind; a second render of the
same plugin compiles nothing.
"""
import os
import shutil
import subprocess
import sys

import numpy as np

TOOL, SOURCE, WORK = sys.argv[1:4]
PLUGIN = os.path.join(SOURCE, "plugins", "constant.cpp")
FLAT = os.path.join(SOURCE, "scenes", "flat.xml")


def render(*args, scene=FLAT):
    return subprocess.run([TOOL, PLUGIN, "--scene", scene, *args], capture_output=True,
                          text=True, timeout=120)


def read_pfm(path):
    with open(path, "rb") as f:
        assert f.readline() == b"PF\n"
        width, height = map(int, f.readline().split())
        assert float(f.readline()) < 0  # little-endian
        pixels = np.frombuffer(f.read(), dtype="<f4").reshape(height, width, 3)
    return pixels[::-1]  # PFM rows run from the bottom up


def expect(condition, message, result=None):
    if not condition:
        print("FAIL:", message)
        if result is not None:
            print("exit code", result.returncode, "stderr:\n" + result.stderr)
        sys.exit(1)


def expect_image(path, width, height, radiance):
    image = read_pfm(path)
    expect(image.shape == (height, width, 3), f"{path}: {image.shape}")
    ys, xs = np.mgrid[0:height, 0:width]
    expect(np.all(image[..., 0] == np.float32(radiance)), f"{path}: radiance {image[0, 0, 0]}")
    expect(np.all(image[..., 1] == xs) and np.all(image[..., 2] == ys),
           f"{path}: a pixel holds another pixel's values")


def expect_error(result, text, outputs):
    expect(result.returncode == 1, "exit code 1 expected", result)
    expect(text in result.stderr, f"'{text}' expected on stderr", result)
    for output in outputs:
        expect(not os.path.exists(output), f"{output} written despite the error")


def cached_objects():
    cache = os.path.join(os.environ["XDG_CACHE_HOME"], "aether", "integrators")
    return sorted(f for f in os.listdir(cache) if f.endswith(".so"))


def main():
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    pfm, exr = os.path.join(WORK, "flat.pfm"), os.path.join(WORK, "flat.exr")

    # Every -o gets the image; the summary line says what was rendered.
    result = render("-o", pfm, "-o", exr)
    expect(result.returncode == 0, "the render failed", result)
    expect("rendered 12x8, 2 spp" in result.stderr, "no summary line", result)
    expect_image(pfm, 12, 8, 0.75)
    expect(os.path.getsize(exr) > 0, "no EXR image")
    objects = cached_objects()

    # The command line overrides the film and the sampler; nothing is compiled again.
    small = os.path.join(WORK, "small.pfm")
    result = render("-o", small, "--resolution", "5x3", "--spp", "3", "--max-depth", "2",
                    "--threads", "1")
    expect(result.returncode == 0, "the render failed", result)
    expect("rendered 5x3, 3 spp, 1 threads" in result.stderr, "options not applied", result)
    expect_image(small, 5, 3, 0.75)
    expect(cached_objects() == objects, "the plugin was compiled again")

    # The scene's integrator parameters are checked: a misspelt one is an error at its line.
    bad = os.path.join(WORK, "bad.xml")
    with open(FLAT) as f:
        text = f.read()
    with open(bad, "w") as f:
        f.write(text.replace('name="radiance" value', 'name="radiant" value'))
    out = os.path.join(WORK, "bad.pfm")
    expect_error(render("-o", out, scene=bad), "bad.xml:8: error:", [out])
    # A value the plugin refuses to render with.
    with open(bad, "w") as f:
        f.write(text.replace('value="0.75"', 'value="-1"'))
    expect_error(render("-o", out, scene=bad), "cannot render", [out])
    # An output directory that does not exist is reported before rendering.
    missing = os.path.join(WORK, "no-such-dir", "x.pfm")
    expect_error(render("-o", missing), "no directory", [missing])
    print("render_host.plugin_renders: ok")


main()
