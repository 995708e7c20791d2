"""A material's colour graphs (core/material_ir.py) as GLSL functions of the surface shader:
`vec3 material_base_color()` and `vec3 material_emission_color()`, each a sequence of
assignments over the library in shaders/surface/nodes.glsl. Pure Python."""

from ..material_ir import BLENDS, MATH_OPS, Channel, Const, Gamma, ImageSample, Invert, MathOp, Mix


def texture_sampler(slot: int) -> str:
    return f"material_texture_{slot}"


def _float(value) -> str:
    return repr(float(value))


class _Writer:
    def __init__(self):
        self.lines = []
        self.count = 0

    def let(self, glsl_type, expression) -> str:
        name = f"n{self.count}"
        self.count += 1
        self.lines.append(f"  {glsl_type} {name} = {expression};")
        return name

    def scalar(self, expr) -> str:
        if isinstance(expr, Const):
            return _float(expr.value[0])
        if isinstance(expr, ImageSample):
            return f"{self._sample(expr)}.a" if expr.alpha else f"{self._sample(expr)}.r"
        if isinstance(expr, Channel):
            return self.let("float", f"{self.color(expr.color)}[{expr.index}]")
        if isinstance(expr, MathOp):
            a, b = self.scalar(expr.a), self.scalar(expr.b)
            out = self.let("float", f"node_math({MATH_OPS.index(expr.op)}, {a}, {b})")
            return self.let("float", f"clamp({out}, 0.0, 1.0)") if expr.clamp else out
        raise ValueError(f"no scalar form for {type(expr).__name__}")

    def _sample(self, expr: ImageSample) -> str:
        function = "texture_srgb_linear_repeat" if expr.srgb else "texture_linear_repeat"
        return f"{function}({texture_sampler(expr.slot)}, v_uv)"

    def color(self, expr) -> str:
        if isinstance(expr, Const):
            r, g, b = (list(expr.value) * 3)[:3] if len(expr.value) == 1 else expr.value[:3]
            return f"vec3({_float(r)}, {_float(g)}, {_float(b)})"
        if isinstance(expr, ImageSample):
            swizzle = ".aaa" if expr.alpha else ".rgb"
            return self.let("vec3", self._sample(expr) + swizzle)
        if isinstance(expr, Mix):
            t = self.let("float", self.scalar(expr.factor))
            if expr.clamp_factor:
                t = self.let("float", f"clamp({t}, 0.0, 1.0)")
            a, b = self.color(expr.a), self.color(expr.b)
            out = self.let("vec3", f"node_mix_blend({BLENDS.index(expr.blend)}, {t}, {a}, {b})")
            return self.let("vec3", f"clamp({out}, 0.0, 1.0)") if expr.clamp_result else out
        if isinstance(expr, Invert):
            t = self.scalar(expr.factor)
            return self.let("vec3", f"node_invert({t}, {self.color(expr.color)})")
        if isinstance(expr, Gamma):
            g = self.scalar(expr.gamma)
            return self.let("vec3", f"node_gamma({self.color(expr.color)}, {g})")
        raise ValueError(f"no GLSL for {type(expr).__name__}")


def color_function(name: str, expr) -> str:
    writer = _Writer()
    result = writer.color(expr)
    body = "\n".join(writer.lines)
    return f"vec3 {name}()\n{{\n{body}\n  return {result};\n}}\n"


def scalar_function(name: str, expr) -> str:
    writer = _Writer()
    result = writer.scalar(expr)
    body = "\n".join(writer.lines)
    return f"float {name}()\n{{\n{body}\n  return {result};\n}}\n"
