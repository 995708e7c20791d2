"""Cryptomatte (issue 13), as Cycles writes it: each object's, material's and asset's name
hashed to a float id, and per pixel the ids its AA samples saw, with the share of the samples
(the coverage) each had, in ranks of falling coverage; two ranks a pass (id, coverage, id,
coverage), `pass_cryptomatte_depth` ranks a kind. Pure Python and NumPy; the GPU side is
surface/cryptomatte_pass.py.

The specification (Friedman and Jones, "Fully automatic ID mattes with support for motion
blur and transparency", 2015; github.com/Psyop/Cryptomatte): MurmurHash3_x86_32 of the UTF-8
name with seed 0, its bits read as a float32 with the exponent clamped to 1 ... 254 so that no
id is a denormal, an infinity or a NaN (Blender's BKE_cryptomatte_hash_to_float)."""

import json
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from .limits import FRAMEBUFFER_COLORS_MAX
from .surface.cryptomatte_plan import crypto_ranks

# Cryptomatte's kinds: the view layer flag, the pass name's prefix, the layer's name suffix.
CRYPTO_KINDS = (
    ("object", "use_pass_cryptomatte_object", "CryptoObject"),
    ("material", "use_pass_cryptomatte_material", "CryptoMaterial"),
    ("asset", "use_pass_cryptomatte_asset", "CryptoAsset"),
)
# The ids' channels in the id buffer (surface_frag.glsl LUCENT_CRYPTO_BUFFER): object,
# material, asset, and w 1 where a surface is hit.
CRYPTO_CHANNEL = {kind: channel for channel, (kind, _f, _p) in enumerate(CRYPTO_KINDS)}
# Levels Lucent writes: a kind's ranks are sorted in one draw into at most
# FRAMEBUFFER_COLORS_MAX textures of two (Blender's Levels go up to 16).
CRYPTO_DEPTH_MAX = 2 * FRAMEBUFFER_COLORS_MAX


@dataclass(frozen=True)
class CryptoOptions:
    kinds: tuple  # the kinds asked for, in CRYPTO_KINDS order
    depth: int  # ranks per kind written (view_layer.pass_cryptomatte_depth, at most the max)
    asked_depth: int = 0  # the Levels asked for, where more than written (0: as written)

    @property
    def textures(self) -> int:
        """RGBA textures (passes) per kind, two ranks each: Levels 5 writes six ranks, as
        Cycles (blender/sync.cpp divide_up(depth, 2))."""
        return (self.depth + 1) // 2


def requested_cryptomatte(view_layer) -> CryptoOptions | None:
    kinds = tuple(kind for kind, flag, _p in CRYPTO_KINDS if getattr(view_layer, flag, False))
    if not kinds:
        return None
    depth = int(getattr(view_layer, "pass_cryptomatte_depth", 6))
    written = min(max(depth, 1), CRYPTO_DEPTH_MAX)
    return CryptoOptions(kinds, written, depth if depth > written else 0)


def pass_names(kind: str, options: CryptoOptions) -> list:
    """Blender's pass names of `kind`: CryptoObject00, CryptoObject01, ..."""
    prefix = dict((k, p) for k, _f, p in CRYPTO_KINDS)[kind]
    return [f"{prefix}{index:02d}" for index in range(options.textures)]


def _fmix32(h: int) -> int:
    h ^= h >> 16
    h = (h * 0x85EBCA6B) & 0xFFFFFFFF
    h ^= h >> 13
    h = (h * 0xC2B2AE35) & 0xFFFFFFFF
    return h ^ (h >> 16)


def _mix_k(k: int) -> int:
    """A block's (or the tail's) 32 bits, scrambled before they enter the hash."""
    k = (k * 0xCC9E2D51) & 0xFFFFFFFF
    k = ((k << 15) | (k >> 17)) & 0xFFFFFFFF
    return (k * 0x1B873593) & 0xFFFFFFFF


def murmur3_32(data: bytes, seed: int = 0) -> int:
    """MurmurHash3_x86_32 (Austin Appleby's reference, public domain)."""
    h = seed & 0xFFFFFFFF
    blocks = len(data) // 4
    for i in range(blocks):
        h ^= _mix_k(int.from_bytes(data[4 * i : 4 * i + 4], "little"))
        h = ((h << 13) | (h >> 19)) & 0xFFFFFFFF
        h = (h * 5 + 0xE6546B64) & 0xFFFFFFFF
    tail = data[4 * blocks :]
    if tail:
        h ^= _mix_k(int.from_bytes(tail, "little"))
    return _fmix32(h ^ len(data))


def hash_to_float(hash_value: int) -> float:
    """The hash's bits as a float32, its exponent clamped to 1 ... 254 (the specification's
    hash_to_float)."""
    exponent = min(max((hash_value >> 23) & 255, 1), 254)
    bits = (hash_value & 0x807FFFFF) | (exponent << 23)
    return float(np.array([bits], np.uint32).view(np.float32)[0])


@lru_cache(maxsize=4096)
def name_id(name: str) -> float:
    """The Cryptomatte id of `name` (an object's, a material's or an asset's)."""
    return hash_to_float(murmur3_32(name.encode("utf-8")))


# Cycles' name for the material of a surface that has none (its default surface shader);
# EEVEE hashes 0 there instead. Lucent follows Cycles, the reference.
NO_MATERIAL_NAME = "default_surface"


def draw_ids(instance, material) -> tuple:
    """(object, material, asset) ids of a draw: the names Blender hashes (an ID's name without
    its library)."""
    return (
        name_id(instance.name),
        name_id(material.name or NO_MATERIAL_NAME),
        name_id(instance.asset_name or instance.name),
    )


def cryptomatte_metadata(layer_name: str, snapshot, options: CryptoOptions) -> dict:
    """The render result's Cryptomatte metadata, as Cycles stamps it (the keys the
    compositor's Cryptomatte node and other readers look up): per kind the layer's name, its
    hash and conversion, and a manifest of the names the frame's surfaces have."""
    names = {
        "object": [instance.name for instance in snapshot.instances],
        "material": [m.name for m in snapshot.materials.values() if m is not None and m.name]
        + [NO_MATERIAL_NAME] * any(not all(i.materials) for i in snapshot.instances),
        "asset": [instance.asset_name or instance.name for instance in snapshot.instances],
    }
    metadata = {}
    for kind, _flag, prefix in CRYPTO_KINDS:
        if kind in options.kinds:
            layer = f"{layer_name}.{prefix}"
            key = f"cryptomatte/{layer_key(layer)}/"
            metadata[key + "name"] = layer
            metadata[key + "hash"] = "MurmurHash3_32"
            metadata[key + "conversion"] = "uint32_to_float32"
            metadata[key + "manifest"] = manifest(names[kind])
    return metadata


def manifest(names) -> str:
    """The layer's manifest: {name: its hash as 8 hex digits}, as JSON."""
    entries = {name: f"{murmur3_32(name.encode('utf-8')):08x}" for name in sorted(set(names))}
    return json.dumps(entries, separators=(",", ":"))


def layer_key(layer_name: str) -> str:
    """The metadata key of a Cryptomatte layer: the first 7 hex digits of its name's hash."""
    return f"{murmur3_32(layer_name.encode('utf-8')):08x}"[:7]


def rank_targets(kind: str, options: CryptoOptions) -> list:
    """The frame's final ranks' targets of `kind`, one a pass (surface/cryptomatte_plan.py)."""
    return [crypto_ranks(kind, 0, index) for index in range(options.textures)]


def cryptomatte_images(targets, options: CryptoOptions, rect) -> dict:
    """{Blender's pass name: (h, w, 4) image} of every kind asked for, from the frame's final
    ranks' targets ({target: image}: id, coverage, id, coverage, sorted by falling coverage
    on the GPU; surface/cryptomatte_plan.py); zeros where the frame drew no surface (and so
    planned no ranks)."""
    empty = np.zeros((rect[3], rect[2], 4), np.float32)
    images = {}
    for kind in options.kinds:
        for name, target in zip(
            pass_names(kind, options), rank_targets(kind, options), strict=True
        ):
            images[name] = np.ascontiguousarray(targets.get(target, empty), np.float32)
    return images


def merge_steps(steps, options: CryptoOptions) -> dict:
    """The passes of a frame drawn in time steps (motion blur) from each step's
    ([(weight, {pass name: image})], the weights the steps' shares of the samples): each id's
    coverage summed over the steps, weighted, in ranks of falling coverage, as Cycles sums it
    over samples at every time of the shutter. A step keeps only its first ranks, as a
    sample of Cycles' keeps its slots."""
    merged = {}
    for kind in options.kinds:
        names = pass_names(kind, options)
        ids, coverage = [], []
        for weight, images in steps:
            ranks = np.concatenate([images[name] for name in names], axis=-1)
            ids.append(ranks[..., 0::2])
            coverage.append(np.float32(weight) * ranks[..., 1::2])
        ranks = _summed_ranks(np.concatenate(ids, -1), np.concatenate(coverage, -1), 2 * len(names))
        for index, name in enumerate(names):
            merged[name] = np.ascontiguousarray(ranks[..., 4 * index : 4 * index + 4])
    return merged


def _summed_ranks(ids, coverage, count) -> np.ndarray:
    """Per pixel, each id's summed coverage, the `count` largest in falling order as (..., 2
    count) id, coverage pairs; unused ranks 0, 0."""
    shape = ids.shape[:-1]
    ids = ids.reshape(-1, ids.shape[-1])
    coverage = coverage.reshape(ids.shape).astype(np.float64)
    order = np.argsort(ids, axis=1, kind="stable")
    ids = np.take_along_axis(ids, order, axis=1)
    coverage = np.take_along_axis(coverage, order, axis=1)
    # Each run of one id: its total at its last entry, 0 at the others.
    changes = ids[:, 1:] != ids[:, :-1]
    last = np.ones(ids.shape, bool)
    last[:, :-1] = changes
    first = np.ones(ids.shape, bool)
    first[:, 1:] = changes
    summed = np.cumsum(coverage, axis=1)
    columns = np.arange(ids.shape[1])
    start = np.maximum.accumulate(np.where(first, columns, 0), axis=1)
    before = np.where(start > 0, np.take_along_axis(summed, np.maximum(start - 1, 0), 1), 0.0)
    totals = np.where(last, summed - before, 0.0)
    totals[ids == 0.0] = 0.0  # an unused rank (id 0) covers nothing
    top = np.argsort(-totals, axis=1, kind="stable")[:, :count]
    out = np.zeros((ids.shape[0], 2 * count), np.float32)
    best = np.take_along_axis(totals, top, axis=1)
    out[:, 0::2] = np.where(best > 0.0, np.take_along_axis(ids, top, axis=1), 0.0)
    out[:, 1::2] = best
    return out.reshape(*shape, 2 * count)


def matte(passes, name: str) -> np.ndarray:
    """The coverage of `name`'s id in a kind's passes ((h, w) float32): what the compositor's
    Cryptomatte node keys out for it."""
    target = np.float32(name_id(name))
    coverage = np.zeros(passes[0].shape[:2], np.float32)
    for image in passes:
        for rank in (0, 2):
            coverage += np.where(image[..., rank] == target, image[..., rank + 1], 0.0)
    return coverage
