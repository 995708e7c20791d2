"""Cryptomatte's ids, ranks and metadata (lucent/core/cryptomatte.py), without Blender."""

from types import SimpleNamespace

import numpy as np

from lucent.core.cryptomatte import (
    CryptoOptions,
    cryptomatte_images,
    cryptomatte_metadata,
    hash_to_float,
    layer_key,
    matte,
    merge_steps,
    murmur3_32,
    name_id,
    pass_names,
    requested_cryptomatte,
)
from lucent.core.surface.cryptomatte_plan import crypto_ranks


def test_murmur3_is_the_reference_hash():
    """MurmurHash3_x86_32, seed 0: the published vectors, every tail length, and the hashes
    Cycles wrote into its manifest for these names (read from its EXR)."""
    assert murmur3_32(b"") == 0
    assert murmur3_32(b"hello") == 0x248BFA47
    assert murmur3_32(b"Hello, world!") == 0xC0363E43
    assert murmur3_32(b"The quick brown fox jumps over the lazy dog") == 0x2E4FF723
    cycles_manifest = {"Plane": "4159b52a", "Ball": "74d3ebe9", "Box": "803b1009"}
    for name, digits in cycles_manifest.items():
        assert f"{murmur3_32(name.encode()):08x}" == digits
    assert layer_key("ViewLayer.CryptoObject") == "542cafa"  # Cycles' metadata key


def test_ids_are_finite_normal_floats():
    """The exponent is clamped to 1 ... 254: no id is zero, denormal, infinite or NaN, and a
    hash whose exponent is in range is its own bits."""
    for hash_value in (0, 0xFFFFFFFF, 0x7F800000, 0x007FFFFF, 0x80000000):
        value = np.float32(hash_to_float(hash_value))
        assert np.isfinite(value) and abs(value) >= np.finfo(np.float32).tiny
    bits = 0x3F812345
    assert np.float32(hash_to_float(bits)).view(np.uint32) == bits
    assert name_id("Cube") == hash_to_float(murmur3_32(b"Cube"))


def test_requested_cryptomatte_follows_the_view_layer():
    layer = SimpleNamespace(
        use_pass_cryptomatte_object=True,
        use_pass_cryptomatte_material=False,
        use_pass_cryptomatte_asset=True,
        pass_cryptomatte_depth=3,
    )
    options = requested_cryptomatte(layer)
    assert options == CryptoOptions(("object", "asset"), 3) and options.textures == 2
    assert pass_names("asset", options) == ["CryptoAsset00", "CryptoAsset01"]
    assert requested_cryptomatte(SimpleNamespace()) is None


def test_a_matte_sums_a_name_s_coverage_over_every_rank():
    a, b, c = name_id("a"), name_id("b"), name_id("c")
    passes = [
        np.array([[[b, 0.5, a, 0.25]], [[a, 1.0, 0.0, 0.0]]], np.float32),
        np.array([[[c, 0.25, 0.0, 0.0]], [[0.0, 0.0, 0.0, 0.0]]], np.float32),
    ]
    np.testing.assert_array_equal(matte(passes, "a")[:, 0], [0.25, 1.0])
    np.testing.assert_array_equal(matte(passes, "c")[:, 0], [0.25, 0.0])
    assert not matte(passes, "d").any()


def test_images_of_a_frame_without_surfaces_are_empty():
    options = CryptoOptions(("object", "material"), 6)
    images = cryptomatte_images({}, options, (0, 0, 5, 3))
    assert sorted(images) == [f"Crypto{k}0{i}" for k in ("Material", "Object") for i in range(3)]
    assert all(image.shape == (3, 5, 4) and not image.any() for image in images.values())
    ranks = {crypto_ranks("object", 0, 0): np.ones((3, 5, 4), np.float32)}
    assert cryptomatte_images(ranks, options, (0, 0, 5, 3))["CryptoObject00"].all()


def test_metadata_names_each_kind_as_cycles_does():
    snapshot = SimpleNamespace(
        instances=[
            SimpleNamespace(name="Box", asset_name="Ball", materials=("Blue",)),
            SimpleNamespace(name="Bare", asset_name="", materials=()),
        ],
        materials={"Blue": SimpleNamespace(name="Blue")},
    )
    metadata = cryptomatte_metadata("ViewLayer", snapshot, CryptoOptions(("object", "asset"), 6))
    assert metadata["cryptomatte/542cafa/name"] == "ViewLayer.CryptoObject"
    assert metadata["cryptomatte/542cafa/hash"] == "MurmurHash3_32"
    assert metadata["cryptomatte/542cafa/conversion"] == "uint32_to_float32"
    bare, box = murmur3_32(b"Bare"), murmur3_32(b"Box")
    assert metadata["cryptomatte/542cafa/manifest"] == f'{{"Bare":"{bare:08x}","Box":"{box:08x}"}}'
    asset_key = f"cryptomatte/{layer_key('ViewLayer.CryptoAsset')}/manifest"
    assert '"Ball"' in metadata[asset_key] and '"Box"' not in metadata[asset_key]
    assert not any("CryptoMaterial" in value for value in metadata.values())


def test_time_steps_merge_each_ids_coverage():
    """Two steps of half the samples each: an id seen in both sums its shares, ranks fall by
    coverage, unused ranks stay 0, 0; a pixel's total coverage is kept."""
    options = CryptoOptions(kinds=("object",), depth=4)
    a, b, c = (np.float32(v) for v in (0.25, -1.5, 3.0))
    first = np.array([[[a, 0.75, b, 0.25], [0.0, 0.0, 0.0, 0.0]]], np.float32)
    second = np.array([[[b, 1.0, 0.0, 0.0], [c, 0.5, a, 0.5]]], np.float32)
    empty = np.zeros_like(first)
    steps = [
        (0.5, {"CryptoObject00": first, "CryptoObject01": empty}),
        (0.5, {"CryptoObject00": second, "CryptoObject01": empty}),
    ]
    merged = merge_steps(steps, options)
    ranks = np.concatenate([merged["CryptoObject00"], merged["CryptoObject01"]], -1)[0, 0]
    # b: 0.125 + 0.5, a: 0.375; the rest unused.
    np.testing.assert_allclose(ranks, [b, 0.625, a, 0.375, 0, 0, 0, 0], atol=1e-7)
    pixel = merged["CryptoObject00"][0, 0 + 1]
    assert pixel[1] == pixel[3] == 0.25 and {pixel[0], pixel[2]} == {a, c}
    assert merged["CryptoObject00"].dtype == np.float32
