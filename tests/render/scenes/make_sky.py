"""make_sky.py — writes sky.exr, the environment map of envmap.xml: a latitude-longitude image
(64 x 32) of a blue-to-white gradient sky, a dark ground and a small bright sun, so that
importance sampling of environment maps has a peak to find. Run with the project venv's
python (it uses Mitsuba's Bitmap to write the file); the output is deterministic."""
import os

import mitsuba as mi
import numpy as np

mi.set_variant("scalar_rgb")
W, H = 64, 32
img = np.zeros((H, W, 3), dtype=np.float32)
for y in range(H):
    theta = (y + 0.5) / H * np.pi  # from +y (up)
    for x in range(W):
        phi = (x + 0.5) / W * 2 * np.pi
        if theta < np.pi / 2:
            t = theta / (np.pi / 2)
            img[y, x] = (0.3 + 0.7 * t) * np.array([0.6, 0.7, 1.0]) + t * np.array([0.3, 0.2, 0.0])
        else:
            img[y, x] = [0.05, 0.04, 0.03]
# The sun: 2 x 2 texels, 50 times brighter than the sky.
img[8:10, 20:22] = [60.0, 55.0, 45.0]
mi.Bitmap(img).write(os.path.join(os.path.dirname(os.path.abspath(__file__)), "sky.exr"))
