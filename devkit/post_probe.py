"""Running the post passes on an image (for the twin tests of bloom and exposure): each
image goes through Renderer.post_process (the path of a frame drawn in motion steps; a
frame's own post passes are the same nodes, core/plan.py POST_RULES) and the named targets are
read back."""

import numpy as np

from .gpu_probe import run_on_gpu

TOL = 1e-5  # of the image's peak: float32 sums of a few hundred terms


def hdr_image(height=37, width=53, seed=1):
    """Noise under 0.5, a patch up to 30, a firefly of 200 and light at a corner: float32."""
    rng = np.random.default_rng(seed)
    color = np.ones((height, width, 4))
    color[..., :3] = rng.uniform(0.0, 0.5, (height, width, 3))
    color[10:14, 20:25, :3] = rng.uniform(1.0, 30.0, (4, 5, 3))
    color[30, 5, :3] = 200.0
    color[0, width - 1, :3] = 50.0
    return color.astype(np.float32)


def post(color, settings_list, targets=()):
    """[(colour, {target: array}, pass names, exposure EV)] for each RenderSettings."""
    from lucent.core.gpu.readback import read_texture
    from lucent.core.renderer import Renderer

    def job():
        renderer = Renderer()
        try:
            out = []
            for settings in settings_list:
                image, timings, ev = renderer.post_process(color, settings)
                pool = renderer.post_targets  # a post graph's own (Renderer.post_process)
                held = pool.allocated()
                read = {t: read_texture(pool.texture(t), 4) for t in targets if t in held}
                out.append((image, read, [t["name"] for t in timings], ev))
            return out
        finally:
            renderer.free()

    return run_on_gpu(job)


def assert_close(gpu, reference, label, tol=TOL):
    error = float(np.abs(gpu - reference).max() / np.abs(reference).max())
    print(f"{label}: {error:.2e} of the peak")
    assert error < tol, label
