"""The LUCENT RenderEngine: Blender's entry points, each a thin call into the renderer."""

import traceback

import bpy

from .core.aovs import requested_aovs, written_aovs
from .core.cryptomatte import pass_names, requested_cryptomatte
from .core.errors import LucentError
from .core.light_groups import group_pass_name, requested_light_groups
from .core.passes import (
    MATERIAL_PASS_KEYS,
    RENDER_PASSES,
    requested_passes,
    written_material_passes,
)
from .final_render import free_final_renderer, render_frame
from .viewport import ViewportSession, blit, free_viewport_sessions


class LucentRenderEngine(bpy.types.RenderEngine):
    bl_idname = "LUCENT"
    bl_label = "Lucent"
    bl_use_gpu_context = True
    bl_use_preview = True

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.viewport = None

    def _fail(self, exc):
        message = (
            f"Lucent: {exc}"
            if isinstance(exc, LucentError)
            else (f"Lucent: internal error: {type(exc).__name__}: {exc}")
        )
        if not isinstance(exc, LucentError):
            traceback.print_exc()
        self.error_set(message)
        self.report({"ERROR"}, message)

    def render(self, depsgraph):
        try:
            render_frame(self, depsgraph)
        except Exception as exc:  # never let an exception escape into Blender's render loop
            free_final_renderer()
            self._fail(exc)

    def update_render_passes(self, scene=None, renderlayer=None):
        self.register_pass(scene, renderlayer, "Combined", 4, "RGBA", "COLOR")
        passes = requested_passes(renderlayer)
        left_out = MATERIAL_PASS_KEYS.difference(written_material_passes(passes))
        for render_pass in RENDER_PASSES:  # those the view layer asks for (core/passes.py)
            if render_pass.key in passes and render_pass.key not in left_out:
                name = render_pass.blender_name(bpy.app.version)
                self.register_pass(
                    scene,
                    renderlayer,
                    name,
                    render_pass.channels,
                    render_pass.chan_id,
                    render_pass.kind,
                )
        crypto = requested_cryptomatte(renderlayer)  # as Cycles registers them: rgba
        for kind in crypto.kinds if crypto is not None else ():
            for name in pass_names(kind, crypto):
                self.register_pass(scene, renderlayer, name, 4, "rgba", "COLOR")
        for group in requested_light_groups(renderlayer):  # as Cycles registers them
            self.register_pass(scene, renderlayer, group_pass_name(group), 3, "RGB", "COLOR")
        # The AOVs Lucent writes (core/aovs.py), as Cycles registers them.
        for aov in written_aovs(requested_aovs(renderlayer), passes):
            if aov.is_color:
                self.register_pass(scene, renderlayer, aov.name, 4, "RGBA", "COLOR")
            else:
                self.register_pass(scene, renderlayer, aov.name, 1, "X", "VALUE")

    def view_update(self, context, depsgraph):
        try:
            if self.viewport is None:
                self.viewport = ViewportSession()
            self.viewport.update(depsgraph)
        except Exception as exc:
            self._viewport_failed(exc)

    def view_draw(self, context, depsgraph):
        try:
            if self.viewport is None:
                self.viewport = ViewportSession()
            frame = self.viewport.render_view(depsgraph, context.region, context.region_data)
            blit(self, depsgraph.scene, frame.color_texture)
            if not frame.finished:  # the next sample in the next redraw
                self.tag_redraw()
        except Exception as exc:
            self._viewport_failed(exc)

    def _viewport_failed(self, exc):
        if not isinstance(exc, LucentError):
            traceback.print_exc()
        self.update_stats("", f"Lucent error: {exc}")
        if self.viewport is not None:
            self.viewport.free()
        self.viewport = None


def register():
    bpy.utils.register_class(LucentRenderEngine)


def unregister():
    # Free the final renderer's GPU objects here, while Blender's GPU backend still exists.
    # At exit Blender disables enabled add-ons (the bpy module from an atexit hook) before it
    # shuts the GPU down; a GPU object still referenced after that is freed by Python's
    # shutdown garbage collection once the backend is gone, which segfaults (exit status 139;
    # backtrace: GLShader::~GLShader appending to a freed orphan list).
    free_final_renderer()
    free_viewport_sessions()
    bpy.utils.unregister_class(LucentRenderEngine)
