"""Lucent on every Blender version the manifest admits: a venv per bpy version, the demo scene
rendered to a 32-bit EXR, the smoke subset of the tests, and the pictures compared.

    .venv/bin/python scripts/check_versions.py                  # 4.2.23 4.5.17 5.0.1
    .venv/bin/python scripts/check_versions.py --versions 4.2.23 --tests blend_tests/unit

Venvs go to .venvs/bpy-<version> (made once, ~400 MB each, Python 3.11; pip needs the package
index). Each version must exit 0 with no unfreed memory blocks, pass the smoke tests, and
render the demo within --tolerance (mean |difference| / mean, default 0.5 %) of the last
version given. Exit status 1 when any of that fails.
"""

import argparse
import subprocess
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
VERSIONS = ("4.2.23", "4.5.17", "5.0.1")
PINNED = ("numpy==1.26.4", "pytest==9.2.0", "OpenEXR==3.5.3")
# The smoke subset: the bpy-free layer, the installed extension, output and errors, shadows
# of each method, materials and lighting models, the viewport path, the batch script, and the
# Principled BSDF, node graphs, normal maps, alpha, mipmaps, the world's light, its occlusion
# and area lights, the world's suns, parallax-mapped relief and its settings (the depth write
# Blender 4.2 lacks), depth of field and motion blur against that version's Cycles, many
# lights (the light table, its grid and far field) and instanced draws.
SMOKE_TESTS = (
    "blend_tests/unit",
    "blend_tests/render/test_extension_install.py",
    "blend_tests/render/test_engine_output.py",
    "blend_tests/render/test_errors_and_safety.py",
    "blend_tests/render/test_shadow_maps.py",
    "blend_tests/render/test_material_models.py",
    "blend_tests/render/test_materials.py",
    "blend_tests/render/test_viewport_path.py",
    "blend_tests/render/test_batch_render.py",
    "blend_tests/render/test_principled_cycles.py",
    "blend_tests/render/test_node_graphs.py",
    "blend_tests/render/test_normal_maps.py",
    "blend_tests/render/test_alpha.py",
    "blend_tests/render/test_mipmaps.py",
    "blend_tests/render/test_twin_texture_sampling.py",
    "blend_tests/render/test_world_light.py",
    "blend_tests/render/test_world_sun.py",
    "blend_tests/render/test_surface_detail.py",
    "blend_tests/render/test_twin_parallax.py",
    "blend_tests/render/test_surface_mapping_modes.py",
    "blend_tests/render/test_depth_of_field.py",
    "blend_tests/render/test_motion_blur.py",
    "blend_tests/render/test_twin_world_light.py",
    "blend_tests/render/test_cycles_agreement.py",
    "blend_tests/render/test_twin_area_lights.py",
    "blend_tests/render/test_twin_occlusion.py",
    "blend_tests/render/test_twin_environment_bump.py",
    "blend_tests/render/test_post_processing.py",
    "blend_tests/render/test_twin_bloom.py",
    "blend_tests/render/test_twin_exposure.py",
    "blend_tests/render/test_twin_outline.py",
    "blend_tests/render/test_twin_cel.py",
    "blend_tests/render/test_twin_dof_gather.py",
    "blend_tests/render/test_twin_motion.py",
    "blend_tests/render/test_twin_lights.py",
    "blend_tests/render/test_many_lights.py",
    "blend_tests/render/test_instancing.py",
    "blend_tests/render/test_viewport_progressive.py",
    "blend_tests/render/test_tiles.py",
    "blend_tests/render/test_passes.py",
    "blend_tests/render/test_view_layers.py",
    "blend_tests/render/test_cryptomatte.py",
    "blend_tests/render/test_shader_aovs.py",
    "blend_tests/render/test_occlusion_culling.py",
    "blend_tests/render/test_decoupled_shading.py",
    "blend_tests/render/test_light_groups.py",
    "blend_tests/render/test_shadow_pass.py",
    "blend_tests/render/test_twin_shadow_math.py",
    "blend_tests/render/test_shadow_once.py",
)


def venv_python(folder: Path, version: str) -> Path:
    venv = folder / f"bpy-{version}"
    python = venv / "bin" / "python"
    if not python.exists():
        subprocess.run(["python3.11", "-m", "venv", str(venv)], check=True)
        subprocess.run(
            [str(python), "-m", "pip", "install", "-q", f"bpy=={version}", *PINNED], check=True
        )
    return python


def read_exr(path: Path) -> np.ndarray:
    import OpenEXR

    exr = OpenEXR.File(str(path), separate_channels=True)
    channels = exr.parts[0].channels
    return np.stack([np.asarray(channels[c].pixels, np.float64) for c in "RGB"], axis=-1)


def _demo_image(folder: Path):
    """The demo EXR a version rendered, or None where it rendered none (or a broken one)."""
    try:
        return read_exr(folder / "demo_0001.exr")
    except Exception:  # noqa: BLE001 - a missing or unreadable file is a failed row
        return None


def check(python: Path, out: Path, tests) -> dict:
    result = {}
    render = subprocess.run(
        [str(python), str(ROOT / "scripts" / "render.py"), "--demo", "--format", "OPEN_EXR"]
        + ["--out", str(out)],
        capture_output=True,
        text=True,
    )
    log = render.stdout + render.stderr
    result["render_exit"] = render.returncode
    result["unfreed"] = "Not freed memory blocks" in log
    if render.returncode != 0:
        print(log[-3000:], file=sys.stderr)
    tested = subprocess.run(
        [str(python), "-m", "pytest", "-q", "-p", "no:cacheprovider", *tests],
        capture_output=True,
        text=True,
        cwd=ROOT,
    )
    summary = [ln for ln in tested.stdout.splitlines() if " passed" in ln or " failed" in ln]
    result["tests"] = summary[-1] if summary else tested.stdout[-500:]
    result["tests_exit"] = tested.returncode
    if tested.returncode != 0:
        print(tested.stdout[-4000:], file=sys.stderr)
    return result


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--versions", nargs="+", default=list(VERSIONS))
    parser.add_argument("--venvs", default=str(ROOT / ".venvs"))
    parser.add_argument("--out", default=str(ROOT / "out" / "versions"))
    parser.add_argument("--tests", nargs="+", default=list(SMOKE_TESTS))
    parser.add_argument("--tolerance", type=float, default=0.005)
    args = parser.parse_args(argv)
    results = {}
    for version in args.versions:
        python = venv_python(Path(args.venvs), version)
        out = Path(args.out) / version
        results[version] = check(python, out, args.tests)
        print(f"bpy {version}: {results[version]}", flush=True)
    reference_version = args.versions[-1]
    reference = _demo_image(Path(args.out) / reference_version)
    failed = False
    print(
        "\n| bpy | demo exit | unfreed blocks | smoke tests | demo vs " + reference_version + " |"
    )
    print("|---|---|---|---|---|")
    for version, r in results.items():
        image = _demo_image(Path(args.out) / version)
        if image is None or reference is None:  # a demo that did not render: a failed row
            difference, shown = float("inf"), "no demo image"
        else:
            difference = float(np.abs(image - reference).mean() / reference.mean())
            shown = f"{100 * difference:.4f} %"
        ok = r["render_exit"] == 0 and not r["unfreed"] and r["tests_exit"] == 0
        ok &= difference <= args.tolerance
        failed |= not ok
        print(
            f"| {version} | {r['render_exit']} | {'yes' if r['unfreed'] else 'none'} | "
            f"{r['tests']} | {shown} |"
        )
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
