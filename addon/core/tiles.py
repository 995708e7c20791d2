"""Big frames in tiles (issue 12, point 5): a frame wider or taller than the tile size (the
GPU's texture limit, or scene.lucent.tile_size if smaller) is drawn as a grid of tiles, each
a render of its part of the frame's frustum (snapshot/camera.py crop_projection), and put
together on the CPU.

A tile is the frame's pixels exactly: its shadow maps, the lights' discs and the occlusion
are planned from the whole frame (CameraData.frame_projection, core/plan.py), its pixel
hashes count from the frame's first pixel (CameraData.pixel_origin), and the passes that read
neighbouring pixels draw it with a margin of them around it (the world occlusion's GTAO:
limits.TILE_MARGIN_OCCLUSION), cut off afterwards. The post passes run once over the whole
frame where it fits one texture; past that, those that read the whole frame are left out
with a warning (final_render.py). Pure Python."""

from dataclasses import dataclass, replace

from .limits import TILE_MARGIN_OCCLUSION


@dataclass(frozen=True)
class Tile:
    """A tile: `rect` (x, y, w, h) of the frame's pixels it gives, `drawn` the larger rect it
    is drawn over (its margin), both in the frame's pixels, rows bottom-up."""

    rect: tuple
    drawn: tuple

    @property
    def inner(self) -> tuple:
        """(rows, columns) slices of `rect` within the drawn image."""
        x, y, w, h = self.rect
        dx, dy = x - self.drawn[0], y - self.drawn[1]
        return slice(dy, dy + h), slice(dx, dx + w)


def tile_limit(requested: int, texture_limit: int, margin: int = 0) -> int:
    """The widest a tile may be drawn: the setting within the GPU's texture limit, and at
    least four margins wide (a tile mostly of margin would draw its pixels many times over)."""
    limit = min(int(requested), int(texture_limit))
    return max(1, limit, min(int(texture_limit), 4 * margin))


def tiled_settings(settings, fits_one_texture: bool, texture_limit: int):
    """(settings, warnings) of a frame drawn in tiles: a gathered depth of field is drawn by
    lens sampling instead (each tile's samples through the lens: exact, slower), outlines
    are left out (they read the frame's neighbouring pixels after the samples), and where the
    whole frame does not fit one texture, so does what meters or blurs the whole frame (bloom,
    auto exposure); the colour grade, pixel by pixel, is kept."""
    changes, warnings = {}, []
    if settings.dof_gather is not None:
        changes["dof_gather"] = None
        warnings.append("a frame drawn in tiles draws its depth of field by lens sampling")
    if settings.outline is not None:
        changes["outline"] = None
        warnings.append("outlines are not drawn on a frame drawn in tiles")
    if not fits_one_texture and (settings.bloom is not None or settings.auto_exposure is not None):
        changes.update(bloom=None, auto_exposure=None)
        warnings.append(
            f"bloom and auto exposure are left out of a frame past the GPU's texture limit "
            f"({texture_limit} px)"
        )
    return (replace(settings, **changes) if changes else settings), warnings


def needs_tiles(width: int, height: int, limit: int) -> bool:
    return width > limit or height > limit


def frame_tiles(rect, limit: int, margin: int = 0) -> list:
    """The tiles covering `rect` (x, y, w, h: the frame, or its border), each drawn at most
    `limit` wide and tall with its margin: row by row from the bottom, of equal sizes."""
    x0, y0, width, height = rect
    step = limit - 2 * margin
    if step < 1:
        raise ValueError(f"a tile of {limit} px cannot hold a margin of {margin} px")
    columns, rows = -(-width // step), -(-height // step)
    tiles = []
    for row in range(rows):
        y, y_end = y0 + row * height // rows, y0 + (row + 1) * height // rows
        for column in range(columns):
            x, x_end = x0 + column * width // columns, x0 + (column + 1) * width // columns
            drawn_x, drawn_y = max(x - margin, x0), max(y - margin, y0)
            drawn_x_end = min(x_end + margin, x0 + width)
            drawn_y_end = min(y_end + margin, y0 + height)
            tiles.append(
                Tile(
                    rect=(x, y, x_end - x, y_end - y),
                    drawn=(drawn_x, drawn_y, drawn_x_end - drawn_x, drawn_y_end - drawn_y),
                )
            )
    return tiles


def tile_margin(settings) -> int:
    """The neighbouring pixels a tile is drawn with: the GTAO search's reach where the frame
    runs it (World > Ambient Occlusion by screen space, or the Ambient Occlusion pass without
    it: data_plan.py), else none (every other pass before the post passes reads its own
    pixel)."""
    screen = settings.world_occlusion and settings.world_occlusion_method == "SCREEN"
    pass_alone = "ambient_occlusion" in settings.data_passes and not settings.world_occlusion
    return TILE_MARGIN_OCCLUSION if screen or pass_alone else 0
