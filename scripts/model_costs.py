"""Cost per megapixel of each lighting model on this machine, and its error against the exact
form. Prints Markdown tables and saves a plot to docs/model_costs.png.

Cost: inside Blender's render GPU context (blend_tests/gpu_probe.run_on_gpu), a full-screen
pass of WIDTHxHEIGHT fragments evaluates the model EVALS times per fragment on procedural
(N, L, V) that differ per fragment and per evaluation, and sums the results (so nothing is
optimised away). Each run draws DRAWS times and then reads the target back (the read
synchronises); the best of REPEATS runs is kept. The same pass with the model replaced by a
plain sum of the inputs ("baseline") is subtracted, so the figure is the model's own cost:
ns per evaluation-megapixel = (t_model - t_baseline) / (DRAWS * EVALS * megapixels).

Errors, from the float64 twins (lucent.reference): Phong vs Blinn-Phong (the half-maximum
angular width of the highlight, in the plane of incidence, with Blinn-Phong at n and at 4n),
Schlick vs pow (max abs difference of the lobe and the half-maximum width ratio), Ward exact
vs the thesis's exponent (exponent ratio and value ratio at theta_h = 10, 30, 60 deg).

    blender-python scripts/model_costs.py [--size 1920x540] [--evals 64] [--draws 6]
                                          [--repeats 3] [--png docs/model_costs.png]
"""

import argparse
import math
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path[:0] = [str(ROOT), str(ROOT / "scripts")]

import bpy  # noqa: E402,F401  (the gpu module and the render context come with it)
import numpy as np  # noqa: E402

from devkit.load import load_lucent  # noqa: E402

LIB = ("guards.glsl", "diffuse.glsl", "specular.glsl")

# name -> GLSL expression of (N, L, V, T, B, H) evaluated per iteration.
MODELS = {
    "baseline (inputs only)": "0.0",
    "lambert": "diffuse_lambert(dot(N, L))",
    "oren_nayar": "diffuse_oren_nayar(N, L, V, 0.8, 0.3)",
    "minnaert": "diffuse_minnaert(dot(N, L), dot(N, V), 0.7)",
    "phong": "specular_phong(N, L, V, 40.0)",
    "blinn_phong (H per pixel)": "specular_blinn_phong(N, half_vector(L, V), 40.0)",
    "blinn_phong (H given)": "specular_blinn_phong(N, H, 40.0)",
    "schlick": "specular_schlick(N, L, V, 40.0)",
    "phong_normalized": "specular_phong_normalized(N, L, V, 40.0)",
    "blinn_phong_normalized": "specular_blinn_phong_normalized(N, half_vector(L, V), L, 40.0)",
    "ward_iso": "specular_ward_iso(N, L, V, 0.2)",
    "ward_aniso (exact)": "specular_ward_aniso(N, L, V, T, B, 0.1, 0.4)",
    "ward_aniso_fast (thesis)": "specular_ward_aniso_fast(N, L, V, T, B, 0.1, 0.4)",
}


def fragment_source(expression, evals):
    from lucent.core.shader_sources import join_sources

    main = f"""
void main()
{{
  vec2 p = gl_FragCoord.xy * vec2(0.0013, 0.0021);
  vec3 N = normalize(vec3(0.3 * sin(p.x), 0.3 * cos(p.y), 1.0));
  vec3 T, B;
  anisotropy_frame(N, vec3(1.0, 0.2, 0.0), T, B);
  float sum = 0.0;
  for (int i = 0; i < {evals}; i++) {{
    float a = p.x + 0.37 * float(i);
    vec3 L = normalize(vec3(cos(a), sin(p.y + float(i)), 1.2));
    vec3 V = normalize(vec3(-0.4 * sin(a), 0.3, 1.0));
    vec3 H = normalize(L + V);
    sum += ({expression}) + 1e-20 * (dot(N, L) + dot(N, V) + H.x + T.y + B.z);
  }}
  out_value = vec4(sum);
}}
"""
    return join_sources(LIB) + main


def time_models(width, height, evals, draws, repeats):
    import gpu
    from gpu_extras.batch import batch_for_shader

    from lucent.core.shader_sources import join_sources

    target = gpu.types.GPUTexture((width, height), format="RGBA32F")
    framebuffer = gpu.types.GPUFrameBuffer(color_slots=(target,))
    times = {}
    for name, expression in MODELS.items():
        info = gpu.types.GPUShaderCreateInfo()
        info.vertex_in(0, "VEC2", "corner")
        info.fragment_out(0, "VEC4", "out_value")
        info.vertex_source(join_sources(["fullscreen_vert.glsl"]))
        info.fragment_source(fragment_source(expression, evals))
        shader = gpu.shader.create_from_info(info)
        batch = batch_for_shader(
            shader, "TRIS", {"corner": [(-1.0, -1.0), (3.0, -1.0), (-1.0, 3.0)]}
        )
        best = math.inf
        for run in range(repeats + 1):  # run 0 warms up (JIT, allocation)
            with framebuffer.bind():
                gpu.state.viewport_set(0, 0, width, height)
                shader.bind()
                start = time.perf_counter()
                for _ in range(draws):
                    batch.draw(shader)
                target.read()  # synchronises
                elapsed = time.perf_counter() - start
            if run:
                best = min(best, elapsed)
        times[name] = best
    return times


def _in_plane(theta):
    return np.stack([np.sin(theta), np.zeros_like(theta), np.cos(theta)], axis=-1)


def half_max_width(values, angles):
    """Full width (deg) of the region where values >= max/2 (values sampled on `angles`)."""
    above = angles[values >= 0.5 * values.max()]
    return math.degrees(above.max() - above.min())


def errors():
    from lucent.reference import specular as spe

    up = np.array([0.0, 0.0, 1.0])
    rows = {"phong_blinn": [], "schlick": [], "ward": []}
    theta_l = np.linspace(-math.pi / 2 + 1e-6, math.pi / 2 - 1e-6, 200001)
    L = _in_plane(theta_l)
    for n in (10.0, 100.0):
        for deg in (0.0, 45.0, 75.0):
            V = _in_plane(np.full(1, -math.radians(deg)))[0]
            phong = spe.specular_phong(up, L, V, n)
            H = spe.half_vector(L, V)
            blinn = spe.specular_blinn_phong(up, H, n)
            blinn4 = spe.specular_blinn_phong(up, H, 4 * n)
            peak = math.degrees(theta_l[np.argmax(blinn)])
            rows["phong_blinn"].append(
                (
                    n,
                    deg,
                    half_max_width(phong, theta_l),
                    half_max_width(blinn, theta_l),
                    half_max_width(blinn4, theta_l),
                    peak,
                )
            )
    t = np.linspace(0.0, 1.0, 200001)
    th = np.arccos(t)
    for n in (5.0, 20.0, 100.0, 1000.0):
        V = _in_plane(th)
        s = spe.specular_schlick(up, up, V, n)
        p = spe.specular_phong(up, up, V, n)
        ratio = th[np.argmin(np.abs(s - 0.5))] / th[np.argmin(np.abs(p - 0.5))]
        rows["schlick"].append((n, np.abs(s - p).max(), ratio))
    T, B = np.array([1.0, 0.0, 0.0]), np.array([0.0, 1.0, 0.0])
    for deg in (10.0, 30.0, 60.0):
        h = math.radians(deg)
        # H at theta_h in the x-z plane: L and V at theta_h +- 10 deg, its bisector.
        Lw = _in_plane(np.array(h + math.radians(10.0)))
        Vw = _in_plane(np.array(h - math.radians(10.0)))
        for sigma in (0.1, 0.3):
            exact = spe.specular_ward_aniso(up, Lw, Vw, T, B, sigma, sigma)
            fast = spe.specular_ward_aniso_fast(up, Lw, Vw, T, B, sigma, sigma)
            norm = spe.ward_normalization(Lw[2], Vw[2], sigma, sigma)
            e_exact, e_fast = -math.log(exact / norm), -math.log(fast / norm)
            rows["ward"].append((deg, sigma, e_fast / e_exact, float(fast / exact)))
    return rows


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--size", default="1920x540")
    parser.add_argument("--evals", type=int, default=64)
    parser.add_argument("--draws", type=int, default=6)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--png", default=str(ROOT / "docs" / "model_costs.png"))
    args = parser.parse_args(argv)
    width, height = (int(v) for v in args.size.lower().split("x"))

    load_lucent()
    from devkit.gpu_probe import run_on_gpu

    times = run_on_gpu(lambda: time_models(width, height, args.evals, args.draws, args.repeats))
    megapixels = width * height / 1e6
    base = times["baseline (inputs only)"]
    work = args.draws * args.evals * megapixels
    print(
        f"\n### Cost ({width}x{height} fragments, {args.evals} evaluations each, "
        f"{args.draws} draws, best of {args.repeats}; baseline subtracted)\n"
    )
    print("| model | ms per pass | ms per megapixel-evaluation (model only) | vs Phong |")
    print("|---|---|---|---|")
    reference = (times["phong"] - base) / work
    costs = {}
    for name, t in times.items():
        per_pass = 1000.0 * t / args.draws
        own = (t - base) / work
        costs[name] = 1000.0 * own
        if name.startswith("baseline"):
            print(f"| {name} | {per_pass:.1f} | (subtracted) | |")
        else:
            rel = own / reference if reference > 0 else float("nan")
            print(f"| {name} | {per_pass:.1f} | {1000.0 * own:.3f} | {rel:.2f}x |")

    rows = errors()
    print("\n### Phong vs Blinn-Phong: in-plane half-maximum width of the highlight (deg)\n")
    print("| n | theta_v | Phong n | Blinn-Phong n | Blinn-Phong 4n | Blinn peak at theta_l |")
    print("|---|---|---|---|---|---|")
    for n, deg, wp, wb, wb4, peak in rows["phong_blinn"]:
        print(f"| {n:g} | {deg:g} | {wp:.2f} | {wb:.2f} | {wb4:.2f} | {peak:.2f} |")
    print("\n### Schlick vs pow ((R.V)^n)\n")
    print("| n | max abs difference | half-max width ratio (Schlick / pow) |")
    print("|---|---|---|")
    for n, err, ratio in rows["schlick"]:
        print(f"| {n:g} | {err:.4f} | {ratio:.3f} |")
    print("\n### Ward: thesis exponent vs exact exponent\n")
    print("| theta_h | sigma | exponent ratio fast/exact | value ratio fast/exact |")
    print("|---|---|---|---|")
    for deg, sigma, e_ratio, v_ratio in rows["ward"]:
        print(f"| {deg:g} | {sigma:g} | {e_ratio:.4f} | {v_ratio:.4g} |")

    plot(costs, args.png)
    print(f"\nplot: {args.png}")


def plot(costs, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from lucent.reference import specular as spe

    fig, (ax0, ax1) = plt.subplots(1, 2, figsize=(13, 4.8))
    names = [n for n in costs if not n.startswith("baseline")]
    ax0.barh(names, [costs[n] for n in names], color="tab:blue")
    ax0.invert_yaxis()
    ax0.set_xlabel("ms per megapixel-evaluation (baseline subtracted)")
    ax0.set_title("Model cost on this machine")
    theta = np.linspace(0.0, math.radians(60.0), 1000)
    up = np.array([0.0, 0.0, 1.0])
    V = _in_plane(theta)
    n = 20.0
    ax1.plot(np.degrees(theta), spe.specular_phong(up, up, V, n), label="(R.V)^n (Phong), n=20")
    ax1.plot(np.degrees(theta), spe.specular_schlick(up, up, V, n), "--", label="Schlick, n=20")
    ax1.plot(
        np.degrees(theta),
        spe.specular_blinn_phong(up, spe.half_vector(up, V), n),
        label="(N.H)^n (Blinn-Phong), n=20",
    )
    h = theta / 2  # theta_h for L = N and V at theta
    ax1.plot(np.degrees(theta), np.exp(-(np.tan(h) ** 2) / 0.3**2), label="Ward exact exp, s=0.3")
    ax1.plot(
        np.degrees(theta),
        np.exp(-2 * np.sin(h) ** 2 / (0.3**2 * (1 + np.cos(h)))),
        ":",
        label="Ward thesis exp, s=0.3",
    )
    ax1.set_xlabel("angle between V and the mirror direction (deg), L = N")
    ax1.set_ylabel("lobe value")
    ax1.set_title("Lobes compared")
    ax1.legend(fontsize=8)
    fig.tight_layout()
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)


if __name__ == "__main__":
    main(sys.argv[sys.argv.index("--") + 1 :] if "--" in sys.argv else sys.argv[1:])
