"""The architecture holds: planning never imports a pass or the gpu module, every planned
kind of node has a GPU pass, struct definitions and limits live in one home each, one naming
rule leads from a shader to its twin and its tests, and no script or helper imports a test."""

import ast
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
CORE = ROOT / "addon" / "core"
# The GPU side of core/: everything else there is planning, maths or data (pure Python).
GPU_MODULES = {
    "renderer.py",
    "graph/executor.py",
    "graph/targets.py",
    "surface/draws.py",
    "surface/sample_camera.py",
    "surface/surface_shader.py",
    "world/background.py",
    "world/world_bake.py",  # the renderer's bake before planning (its suns are lights)
    "world/world_shader.py",
    "post/post_shaders.py",
}
BLENDER = {"bpy", "gpu", "gpu_extras", "bmesh", "mathutils"}
# Shader libraries that compute light, and the post effects' stages (X_*.glsl), each with a
# float64 twin (addon/reference/X.py).
TWINNED = (
    "guards",
    "lights",
    "area_lights",
    "diffuse",
    "specular",
    "texture_sampling",
    "shadow_math",
    "principled",
    "normal_map",
    "nodes",
    "sheen",
    "world_light",
    "occlusion",
    "environment_bump",
    "parallax",
    "bloom",  # shaders/post/bloom_*.glsl: an effect's stages share its twin
    "exposure",
    "outline",
    "cel",
    "dof_gather",
    "motion",  # shaders/post/motion_*.glsl
)
# Twins' support modules, which have no shader of their own.
TWIN_SUPPORT = {"principled_tables"}


def core_modules():
    return sorted(p for p in CORE.rglob("*.py"))


def is_gpu_module(path) -> bool:
    rel = path.relative_to(CORE).as_posix()
    return rel in GPU_MODULES or rel.startswith("gpu/") or path.stem.endswith("_pass")


def imports(path):
    """(absolute module names, relative targets as paths) a module imports."""
    tree = ast.parse(path.read_text())
    absolute, relative = [], []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            absolute += [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level == 0:
                absolute.append(node.module)
                continue
            base = path.parent
            for _ in range(node.level - 1):
                base = base.parent
            parts = (node.module or "").split(".") if node.module else []
            target = base.joinpath(*parts)
            for alias in node.names:
                candidate = target / f"{alias.name}.py"
                relative.append(candidate if candidate.exists() else target.with_suffix(".py"))
    return absolute, relative


@pytest.mark.parametrize(
    "path",
    [p for p in core_modules() if not is_gpu_module(p)],
    ids=lambda p: p.relative_to(CORE).as_posix(),
)
def test_planning_and_maths_import_no_pass_and_no_gpu(path):
    absolute, relative = imports(path)
    assert not {a.split(".")[0] for a in absolute} & BLENDER
    for target in relative:
        assert not is_gpu_module(target) if target.is_relative_to(CORE) else True, target


def kinds(paths, base):
    found = {}
    for path in paths:
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ClassDef) and any(
                getattr(b, "id", getattr(b, "attr", None)) == base for b in node.bases
            ):
                for stmt in node.body:
                    if (
                        isinstance(stmt, ast.Assign)
                        and getattr(stmt.targets[0], "id", None) == "kind"
                        and isinstance(stmt.value, ast.Constant)
                    ):
                        found[stmt.value.value] = f"{path.name}:{node.name}"
    return found


def test_every_planned_node_kind_has_one_gpu_pass():
    planned = kinds([p for p in core_modules() if not is_gpu_module(p)], "PassNode")
    executed = kinds([p for p in core_modules() if p.stem.endswith("_pass")], "GpuPass")
    assert planned and set(planned) == set(executed), (planned, executed)


def test_struct_definitions_and_limits_have_one_home():
    for path in (ROOT / "addon").rglob("*.py"):
        text = path.read_text()
        if path.name != "blocks.py":
            assert not re.search(r"struct \w+Block", text), path
        if path.name != "limits.py" and path.is_relative_to(CORE):
            assert not re.search(r"^[A-Z_]*(_MAX|_MAX_\w+|MAX_\w+) = \d+$", text, re.M), path


def test_one_naming_rule_from_shader_to_twin_to_test():
    shaders = {p.stem: p for p in (ROOT / "shaders").rglob("*.glsl")}
    assert len(shaders) == len(list((ROOT / "shaders").rglob("*.glsl")))  # names are unique
    twins = {p.stem for p in (ROOT / "addon" / "reference").glob("*.py")} - {
        "__init__",
        *TWIN_SUPPORT,
    }
    assert twins == set(TWINNED)
    for name in TWINNED:
        assert name in shaders or any(s.startswith(f"{name}_") for s in shaders), name
        assert (ROOT / "blend_tests" / "render" / f"test_twin_{name}.py").is_file(), name


def test_no_script_or_helper_imports_a_test():
    for folder in ("scripts", "devkit"):
        for path in (ROOT / folder).glob("*.py"):
            absolute, _ = imports(path)
            for name in absolute:
                assert not name.split(".")[0].startswith(("test_", "blend_tests", "conftest")), (
                    path,
                    name,
                )
            assert "blend_tests" not in "".join(re.findall(r"sys\.path.*", path.read_text())), path
