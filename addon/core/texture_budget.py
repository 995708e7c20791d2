"""How much of each image's mip chain goes to the GPU (pure Python).

Every image is one mip atlas (core/mip_chain.py, 1.5x its level 0). When the atlases of a
frame's images pass the scene's texture budget, the largest image loses its top level (a
quarter of its memory) until they fit, and the frame says so: a big scene renders with
smaller textures rather than failing to allocate them."""

from .mip_chain import atlas_shape, level_count


def atlas_bytes(texture, drop: int = 0) -> int:
    height, width = texture.shape
    drop = min(drop, level_count(width, height) - 1)
    rows, columns = atlas_shape(width >> drop, height >> drop)
    return rows * columns * texture.texel_bytes


def plan_texture_levels(textures, budget_bytes: int):
    """({texture key: levels dropped}, GPU bytes, warnings) for `textures` (TextureData)."""
    drops = {t.key: 0 for t in textures}
    total = sum(atlas_bytes(t) for t in textures)
    warnings = []
    if total <= budget_bytes:
        return drops, total, warnings
    before = total
    while total > budget_bytes:
        candidates = [t for t in textures if drops[t.key] < level_count(t.shape[1], t.shape[0]) - 1]
        if not candidates:
            break
        largest = max(candidates, key=lambda t: (atlas_bytes(t, drops[t.key]), t.key))
        total -= atlas_bytes(largest, drops[largest.key])
        drops[largest.key] += 1
        total += atlas_bytes(largest, drops[largest.key])
    reduced = sorted(key for key, drop in drops.items() if drop)
    warnings.append(
        f"textures need {before / 2**20:.1f} MiB, over the budget of {budget_bytes / 2**20:.0f}"
        f" MiB: {len(reduced)} image(s) drawn at lower resolution ({total / 2**20:.1f} MiB)"
    )
    return drops, total, warnings
