"""Float64 twin of the reconstructed motion blur (shaders/post/motion_tiles_frag.glsl,
motion_reconstruct_frag.glsl; McGuire et al. 2012). Images are (height, width, ...) rows
bottom-up; the motion buffer holds (motion x, y over the shutter in pixels, camera depth)."""

import numpy as np

from .bloom import around_3x3
from .guards import load_defines

_DEFINES = load_defines("post/motion_reconstruct_frag.glsl")
SOFT_DEPTH = float(_DEFINES["LUCENT_MOTION_SOFT_DEPTH"])
MIN_BLUR = float(_DEFINES["LUCENT_MOTION_MIN_BLUR"])


def _longest(vectors, axis):
    """The vector of largest length along `axis` (the first of equal ones)."""
    lengths = np.sum(vectors * vectors, axis=-1)
    index = np.expand_dims(np.argmax(lengths, axis=axis), axis)
    return np.take_along_axis(vectors, index[..., None], axis=axis).squeeze(axis)


def tile_max(motion, tile):
    h, w = motion.shape[:2]
    th, tw = -(-h // tile), -(-w // tile)
    padded = np.zeros((th * tile, tw * tile, 2))
    padded[:h, :w] = motion[..., :2]
    blocks = padded.reshape(th, tile, tw, tile, 2).transpose(0, 2, 1, 3, 4).reshape(th, tw, -1, 2)
    return _longest(blocks, axis=2)


def neighbor_max(tiles):
    return _longest(np.stack(around_3x3(tiles), axis=2), axis=2)


def half_motion(m, max_blur):
    v = 0.5 * np.asarray(m, np.float64)
    length = np.linalg.norm(v, axis=-1, keepdims=True)
    return np.where(length > max_blur, v * (max_blur / np.maximum(length, 1e-30)), v)


def cone(d, v):
    return np.clip(1.0 - d / np.maximum(v, MIN_BLUR), 0.0, 1.0)


def smoothstep(e0, e1, x):
    t = np.clip((x - e0) / (e1 - e0), 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


def cylinder(d, v):
    v = np.maximum(v, MIN_BLUR)
    return 1.0 - smoothstep(0.95 * v, 1.05 * v, d)


def in_front(z_a, z_b, soft):
    return np.clip(1.0 - (z_a - z_b) / soft, 0.0, 1.0)


def reconstruct(color, motion, max_blur, samples):
    color, motion = np.asarray(color, np.float64), np.asarray(motion, np.float64)
    h, w = motion.shape[:2]
    tile = int(max_blur)
    neighbors = neighbor_max(tile_max(motion, tile))
    rows, cols = np.arange(h), np.arange(w)
    vN = half_motion(neighbors[(rows // tile)[:, None], (cols // tile)[None, :]], max_blur)
    vX = np.linalg.norm(half_motion(motion[..., :2], max_blur), axis=-1)
    zX = motion[..., 2]
    soft = SOFT_DEPTH * zX
    weight = 1.0 / np.maximum(vX, MIN_BLUR)
    total = color * weight[..., None]
    for i in range(samples):
        if 2 * i + 1 == samples:
            continue
        t = -1.0 + 2.0 * (i + 1.0) / (samples + 1.0)
        step = vN * t
        # GLSL's round() of an exact half may go either way; the twin rounds half away from 0.
        step = np.sign(step) * np.floor(np.abs(step) + 0.5)
        qr = np.clip(rows[:, None] + step[..., 1].astype(int), 0, h - 1)
        qc = np.clip(cols[None, :] + step[..., 0].astype(int), 0, w - 1)
        mY = motion[qr, qc]
        vY = np.linalg.norm(half_motion(mY[..., :2], max_blur), axis=-1)
        d = np.hypot(qr - rows[:, None], qc - cols[None, :])
        f = in_front(mY[..., 2], zX, soft)
        b = in_front(zX, mY[..., 2], soft)
        alpha = f * cone(d, vY) + b * cone(d, vX) + 2.0 * cylinder(d, vY) * cylinder(d, vX)
        weight = weight + alpha
        total = total + alpha[..., None] * color[qr, qc]
    out = total / weight[..., None]
    still = np.linalg.norm(vN, axis=-1) <= MIN_BLUR
    return np.where(still[..., None], color, out)
