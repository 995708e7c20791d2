"""How many texels each shadow map gets and where it lies in the shadow atlas (pure NumPy).

A map is a square tile of a power-of-two size inside one layer (a page) of the R32F array.
With Resolution "By Screen Size" each spot, area-light map and cube face gets the texels its
receivers need, no more than Shadow Map Size: a texel no wider at the receiver than the
pixel that shows it. A cube face that sees no caster and a sun's empty cascade get no tile at
all (they read as lit). Tiles of powers of two packed largest first in Morton order fill
the pages without gaps, so a frame's pages are its maps' texels and no more.
"""

import math

import numpy as np

# The smallest tile: PCSS searches and filters in texels, and below 64 a cube face's penumbra
# kernel (up to 512 texels) would reach past the face on every lookup.
SHADOW_TILE_MIN = 64
# Texels per pixel across the receiver where "By Screen Size" fits a map: one texel a pixel
# (a coarser map softens and shifts hard edges by up to a pixel; 2 would double the texels
# in each direction for edges a pixel sharper).
SHADOW_TEXELS_PER_PIXEL = 1.0


def texels_needed(light_position, texel_scale_full, size, points, camera) -> int:
    """The tile a perspective map needs: over `points` (the seen receivers' region, world
    space), the largest ratio of a texel's world size at distance r from the light
    (r * texel_scale_full * size / N) to a pixel's at view depth z (2 z / (H P11), or
    2 / (H P11) for an orthographic camera), solved for N; `size` if a point is at or
    behind the camera's plane."""
    if not len(points):
        return SHADOW_TILE_MIN
    view = np.asarray(camera.view_matrix, dtype=np.float64)
    # 1 / a pixel's size at depth 1
    pixels_per_unit = 0.5 * camera.frame_height * abs(camera.whole_frame_projection[1, 1])
    r = np.linalg.norm(points - np.asarray(light_position, dtype=np.float64), axis=1)
    if camera.is_orthographic:
        ratio = float(r.max())
    else:
        z = -(points @ view[:3, :3].T + view[:3, 3])[:, 2]
        if np.any(z <= 1e-6):
            return size
        ratio = float((r / z).max())
    texels = SHADOW_TEXELS_PER_PIXEL * ratio * texel_scale_full * size * pixels_per_unit
    return tile_size_for(texels, size)


def tile_size_for(texels, size) -> int:
    """The power of two at or above `texels`, between SHADOW_TILE_MIN and `size`."""
    if not math.isfinite(texels) or texels >= size:
        return size
    return int(min(size, max(SHADOW_TILE_MIN, 2 ** math.ceil(math.log2(max(texels, 1.0))))))


def _morton_xy(index):
    """The (x, y) cell of the Morton (Z-order) index `index`."""
    x = y = 0
    bit = 0
    while index >> (2 * bit):
        x |= ((index >> (2 * bit)) & 1) << bit
        y |= ((index >> (2 * bit + 1)) & 1) << bit
        bit += 1
    return x, y


def pack_tiles(sizes, page, max_pages) -> tuple[list, int, bool]:
    """(tiles, pages, reduced): each size's (page, x, y, size) in the atlas, in input order
    (size 0: no tile, (-1, 0, 0, 0)), the pages they fill, and whether tiles were halved to
    fit `max_pages`: one at a time, the largest and, among those, the last (the later
    lights'), down to SHADOW_TILE_MIN; a graceful loss of texels rather than of shadows."""
    sizes = [int(s) for s in sizes]
    budget = max_pages * page * page
    area = sum(s * s for s in sizes)
    reduced = False
    # Power-of-two squares packed largest first fill the pages without gaps, so they fit
    # exactly when their area does.
    order = sorted((k for k, s in enumerate(sizes) if s > 0), key=lambda k: (-sizes[k], -k))
    while area > budget:
        k = order[0]
        if sizes[k] <= SHADOW_TILE_MIN:
            raise ValueError(f"{len(sizes)} shadow tiles do not fit {max_pages} pages")
        area -= 3 * (sizes[k] // 2) ** 2
        sizes[k] //= 2
        reduced = True
        order.sort(key=lambda j: (-sizes[j], -j))
    tiles, pages = _pack(sizes, page)
    return tiles, pages, reduced


def _pack(sizes, page):
    used = [s for s in sizes if s > 0]
    if not used:
        return [(-1, 0, 0, 0)] * len(sizes), 0
    cell = min(used)
    cells_per_page = (page // cell) ** 2
    order = sorted(range(len(sizes)), key=lambda k: -sizes[k])
    tiles = [(-1, 0, 0, 0)] * len(sizes)
    cursor = 0  # in cells; largest first keeps it aligned to every tile's span
    for k in order:
        size = sizes[k]
        if size <= 0:
            continue
        span = (size // cell) ** 2
        x, y = _morton_xy(cursor % cells_per_page)
        tiles[k] = (cursor // cells_per_page, x * cell, y * cell, size)
        cursor += span
    return tiles, -(-cursor // cells_per_page)
