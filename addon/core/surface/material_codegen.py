"""A material's colour graphs (core/material_ir.py) as GLSL functions of the surface shader:
`vec3 material_base_color()` and `vec3 material_emission_color()`, each a sequence of
assignments over the library in shaders/surface/nodes.glsl. Pure Python."""

from dataclasses import replace

from ..material_ir import (
    BLENDS,
    ENVIRONMENT_PROJECTIONS,
    EXTENSIONS,
    MAPPING_TYPES,
    MATH_OPS,
    VECTOR_MATH_OPS,
    VECTOR_MATH_VALUE_OPS,
    BrightContrast,
    Channel,
    ClampValue,
    ColorRamp,
    CombineRGB,
    Const,
    FloatCurve,
    Fresnel,
    Gamma,
    HueSatVal,
    ImageSample,
    Invert,
    LayerWeight,
    Luminance,
    Mapping,
    MapRange,
    MathOp,
    Mix,
    MixValue,
    RGBCurves,
    TexCoord,
    VectorAverage,
    VectorMath,
    VertexColor,
)

# The Texture Coordinate outputs: the object position comes from the vertex stage
# (variant.py), the normal is the shading normal the graphs see (graph_N) in object space.
TEX_COORDS = {
    "UV": "vec3(v_uv, 0.0)",
    "OBJECT": "v_object_position",
    "NORMAL": "safe_normalize(transpose(mat3(model_matrix)) * graph_N)",
    "GENERATED": "v_generated",  # a vertex input, from the mesh's texture space
    # Cycles' camera space looks along +z (Blender's view space along -z).
    "CAMERA": "(vec3(1.0, 1.0, -1.0) * (frame_block.view_matrix * vec4(v_world_position, 1.0)).xyz)",
    "REFLECTION": "reflect(-graph_V, graph_N)",  # Cycles: 2 (N.I) N - I, world space
}


def takes_implicit_derivatives(image) -> bool:
    """Whether an ImageSample's lookup takes its uv's own derivatives (_sample and _texel
    below: trilinear of a vector's x, y or of the Box projection; the mesh's uv, or an affine
    map of it, takes explicit ones, texture_uv_mip_linear; Closest, Cubic, Sphere, Tube and
    the environment projections none). Parallax marches may stop early only without them."""
    if image.interpolation in ("Closest", "Cubic") or image.projection != "FLAT":
        return image.projection == "BOX" and image.interpolation not in ("Closest", "Cubic")
    return image.vector is not None


def texture_sampler(slot: int) -> str:
    return f"material_texture_{slot}"


def _float(value) -> str:
    return repr(float(value))


class _Writer:
    def __init__(self, prefix):
        self.lines = []
        self.globals = []  # constant tables (Color Ramps), declared before the function
        self.count = 0
        self.prefix = prefix
        # A height read by parallax marches (height_function): its image lookups of the
        # mesh's uv, (sampler, jacobian) each, read at a level fixed once a pixel.
        self.height_sites = None
        self._done = {}  # (kind, expression) -> its GLSL: a node feeding two sockets runs once

    def scalar(self, expr) -> str:
        return self._once("float", expr, self._scalar)

    def color(self, expr) -> str:
        return self._once("vec3", expr, self._color)

    def _once(self, kind, expr, write) -> str:
        key = (kind, expr)
        if key not in self._done:
            self._done[key] = write(expr)
        return self._done[key]

    def let(self, glsl_type, expression) -> str:
        name = f"n{self.count}"
        self.count += 1
        self.lines.append(f"  {glsl_type} {name} = {expression};")
        return name

    def _scalar(self, expr) -> str:
        if isinstance(expr, Const):
            return _float(expr.value[0])
        if isinstance(expr, ImageSample):
            if not expr.alpha:
                raise ValueError("an image's Color in a float socket is a Luminance")
            return f"{self._sample(expr)}.a"
        if isinstance(expr, Channel):
            return self.let("float", f"{self.color(expr.color)}[{expr.index}]")
        if isinstance(expr, MathOp):
            a, b = self.scalar(expr.a), self.scalar(expr.b)
            out = self.let("float", f"node_math({MATH_OPS.index(expr.op)}, {a}, {b})")
            return self.let("float", f"clamp({out}, 0.0, 1.0)") if expr.clamp else out
        if isinstance(expr, ClampValue):
            args = ", ".join(self.scalar(x) for x in (expr.value, expr.low, expr.high))
            mode = "true" if expr.range_mode else "false"
            return self.let("float", f"node_clamp({args}, {mode})")
        if isinstance(expr, MapRange):
            values = (expr.value, expr.from_min, expr.from_max, expr.to_min, expr.to_max)
            args = ", ".join(self.scalar(x) for x in values)
            clamp = "true" if expr.clamp else "false"
            return self.let("float", f"node_map_range({args}, {clamp})")
        if isinstance(expr, Fresnel):
            ior = self.scalar(expr.ior)
            return self.let("float", f"node_fresnel({ior}, graph_N, graph_V, graph_backfacing)")
        if isinstance(expr, LayerWeight):
            blend, facing = self.scalar(expr.blend), "true" if expr.facing else "false"
            return self.let(
                "float",
                f"node_layer_weight({blend}, graph_N, graph_V, graph_backfacing, {facing})",
            )
        if isinstance(expr, ColorRamp) and expr.alpha:
            return self.let("float", f"{self._ramp(expr)}.a")
        if isinstance(expr, Luminance):
            return self.let("float", f"rgb_to_gray({self.color(expr.color)})")
        if isinstance(expr, VertexColor) and expr.alpha:
            return self.let("float", "v_color.a")
        if isinstance(expr, VectorAverage):
            return self.let("float", f"dot({self.color(expr.vector)}, vec3(1.0 / 3.0))")
        if isinstance(expr, VectorMath) and expr.op in VECTOR_MATH_VALUE_OPS:
            a, b = self.color(expr.a), self.color(expr.b)
            op = VECTOR_MATH_OPS.index(expr.op)
            return self.let("float", f"node_vector_math_value({op}, {a}, {b})")
        if isinstance(expr, MixValue):
            t = self.let("float", self.scalar(expr.factor))
            if expr.clamp_factor:
                t = self.let("float", f"clamp({t}, 0.0, 1.0)")
            a, b = self.scalar(expr.a), self.scalar(expr.b)
            return self.let("float", f"{a} * (1.0 - {t}) + {b} * {t}")  # svm_node_mix_float
        if isinstance(expr, FloatCurve):
            table = self._table("float", expr.table)
            value = self.let("float", self.scalar(expr.value))
            curved = self._curve_read("float", table, expr, value)
            t = self.scalar(expr.factor)
            return self.let("float", f"(1.0 - {t}) * {value} + {t} * {curved}")
        raise ValueError(f"no scalar form for {type(expr).__name__}")

    def _sample(self, expr: ImageSample) -> str:
        """The texel lookup (vec4), once per image and UV whichever of its outputs is read."""
        return self._once("vec4", replace(expr, alpha=False), self._write_sample)

    def _write_sample(self, expr: ImageSample) -> str:
        """Cycles' svm_image_texture: filtered (trilinear where minified: Cycles' many samples
        a pixel average the texels it covers), unassociated, then sRGB-decoded; for the Box
        projection, three such lookups weighed (svm_node_tex_image_box)."""
        if expr.projection == "BOX":
            co = self.color(expr.vector)
            normal = self.let("vec3", TEX_COORDS["NORMAL"])  # object space, as Cycles
            weights = self.let("vec3", f"node_box_weights({normal}, {_float(expr.box_blend)})")
            # Every lookup, whatever its weight: their derivatives need uniform control flow.
            lookups = [
                self._texel(expr, self.let("vec2", f"node_box_uv({k}, {co}, {normal})"))
                for k in range(3)
            ]
            terms = " + ".join(f"{weights}.{c} * {t}" for c, t in zip("xyz", lookups, strict=True))
            return self.let("vec4", terms)
        uv, jacobian = "v_uv", "mat2(1.0)"  # the lookup's uv and its d uv / d v_uv
        if expr.vector is not None and expr.projection == "FLAT":  # the vector's x and y
            uv, jacobian = self.let("vec2", f"{self.color(expr.vector)}.xy"), None
        elif expr.uv_rows is not None:
            rows = [f"vec4({', '.join(_float(v) for v in row)})" for row in expr.uv_rows]
            point = "vec4(v_uv, 0.0, 1.0)"
            uv = self.let("vec2", f"vec2(dot({rows[0]}, {point}), dot({rows[1]}, {point}))")
            (a, b, *_r0), (c, d, *_r1) = expr.uv_rows[:2]
            jacobian = f"mat2({_float(a)}, {_float(c)}, {_float(b)}, {_float(d)})"  # by columns
        if expr.projection in ENVIRONMENT_PROJECTIONS:
            # A direction: Cycles' direction_to_equirectangular / _mirrorball, at the level of
            # detail the world shader sets (ENVIRONMENT_LOD(image): the bake's texel size; 0 for
            # camera rays, as Cycles' unfiltered lookups, the AA samples averaging them).
            function = (
                "node_direction_to_equirectangular"
                if expr.projection == "EQUIRECTANGULAR"
                else "node_direction_to_mirror_ball"
            )
            uv = self.let("vec2", f"{function}({self.color(expr.vector)})")
        elif expr.projection in ("SPHERE", "TUBE"):
            # The seam of the angle would take the coarsest level: the full-size one, as Cycles
            # (which has no mipmaps) and EEVEE (which turns them off here) read it.
            function = "node_map_to_sphere" if expr.projection == "SPHERE" else "node_map_to_tube"
            uv = self.let("vec2", f"{function}({self.color(expr.vector)})")
        return self._texel(expr, uv, jacobian)

    def _texel(self, expr: ImageSample, uv: str, jacobian: str | None = None) -> str:
        """One decoded texel of `expr`'s image at `uv` (`jacobian`: d uv / d v_uv, a mat2, where
        uv is an affine map of the mesh's: its mips then follow the mesh's uv, which parallax
        mapping keeps smooth; texture_sampling.glsl texture_uv_mip_linear)."""
        sampler, extension = texture_sampler(expr.slot), EXTENSIONS.index(expr.extension)
        if expr.interpolation == "Closest":
            texel = f"texture_atlas_closest({sampler}, {uv}, {extension})"
        elif expr.interpolation == "Cubic":
            texel = f"texture_atlas_cubic({sampler}, {uv}, {extension})"
        elif expr.projection in ("SPHERE", "TUBE"):
            texel = f"texture_lod_linear({sampler}, {uv}, 0.0, {extension})"
        elif expr.projection in ENVIRONMENT_PROJECTIONS:
            texel = f"texture_lod_linear({sampler}, {uv}, ENVIRONMENT_LOD({sampler}), {extension})"
        elif jacobian is not None and self.height_sites is not None:
            site = len(self.height_sites)
            self.height_sites.append((sampler, jacobian))
            texel = f"PARALLAX_HEIGHT_LOOKUP({site}, {sampler}, {uv}, {extension})"
        elif jacobian is not None:
            texel = f"texture_uv_mip_linear({sampler}, {uv}, {jacobian}, MIP_LOD_BIAS, {extension})"
        else:
            texel = f"texture_mip_linear({sampler}, {uv}, MIP_LOD_BIAS, {extension})"
        if expr.unassociate:
            texel = f"unassociate_alpha({texel})"
        return self.let("vec4", f"srgb_to_linear({texel})" if expr.srgb else texel)

    def _color(self, expr) -> str:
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
        if isinstance(expr, RGBCurves):
            return self._curves(expr)
        if isinstance(expr, HueSatVal):
            color = self.color(expr.color)
            h, s, v, t = (
                self.scalar(x) for x in (expr.hue, expr.saturation, expr.value, expr.factor)
            )
            return self.let("vec3", f"node_hue_sat_val({color}, {h}, {s}, {v}, {t})")
        if isinstance(expr, TexCoord):
            if expr.uv_map > 0:
                return self.let("vec3", f"vec3(v_uv_{expr.uv_map}, 0.0)")
            if expr.output == "WINDOW":
                # Cycles' camera_world_to_ndc: 0 to 1 over the frame from the bottom left, at
                # this sample's (jittered) projection.
                clip = self.let(
                    "vec4", "frame_block.view_projection_matrix * vec4(v_world_position, 1.0)"
                )
                return self.let("vec3", f"vec3({clip}.xy / {clip}.w * 0.5 + 0.5, 0.0)")
            return self.let("vec3", TEX_COORDS[expr.output])
        if isinstance(expr, VertexColor):
            return self.let("vec3", "v_color.aaa" if expr.alpha else "v_color.rgb")
        if isinstance(expr, Mapping):
            args = ", ".join(
                self.color(x) for x in (expr.vector, expr.location, expr.rotation, expr.scale)
            )
            kind = MAPPING_TYPES.index(expr.kind)
            return self.let("vec3", f"node_mapping({kind}, {args})")
        if isinstance(expr, VectorMath) and expr.op not in VECTOR_MATH_VALUE_OPS:
            a, b, scale = self.color(expr.a), self.color(expr.b), self.scalar(expr.scale)
            op = VECTOR_MATH_OPS.index(expr.op)
            return self.let("vec3", f"node_vector_math({op}, {a}, {b}, {scale})")
        if isinstance(expr, CombineRGB):
            r, g, b = (self.scalar(x) for x in (expr.r, expr.g, expr.b))
            return self.let("vec3", f"vec3({r}, {g}, {b})")
        if isinstance(expr, BrightContrast):
            color, bright, contrast = (
                self.color(expr.color),
                self.scalar(expr.bright),
                self.scalar(expr.contrast),
            )
            return self.let("vec3", f"node_bright_contrast({color}, {bright}, {contrast})")
        if isinstance(expr, ColorRamp):
            ramp = self._ramp(expr)
            return self.let("vec3", f"{ramp}.aaa" if expr.alpha else f"{ramp}.rgb")
        if isinstance(
            expr,
            Channel
            | MathOp
            | ClampValue
            | MapRange
            | Fresnel
            | LayerWeight
            | FloatCurve
            | MixValue
            | Luminance
            | VectorAverage
            | VectorMath,
        ):
            value = self.scalar(expr)
            return self.let("vec3", f"vec3({value})")
        raise ValueError(f"no GLSL for {type(expr).__name__}")

    def _table(self, glsl_type, rows) -> str:
        """A global constant array of `rows` (tuples), named after this function; one per
        distinct table (a ramp's Color and Alpha share it)."""
        return self._once(glsl_type + "[]", rows, lambda r: self._write_table(glsl_type, r))

    def _write_table(self, glsl_type, rows) -> str:
        table = f"{self.prefix}_table{len(self.globals)}"
        entries = ", ".join(f"{glsl_type}({', '.join(_float(c) for c in row)})" for row in rows)
        self.globals.append(
            f"const {glsl_type} {table}[{len(rows)}] = {glsl_type}[{len(rows)}]({entries});"
        )
        return table

    def _lookup(self, glsl_type, table, last, factor, constant=False) -> str:
        """Cycles' rgb_ramp_lookup: a table read linearly (or nearest) at `factor` in [0, 1]."""
        f = self.let("float", f"clamp({factor}, 0.0, 1.0) * {float(last)}")
        i = self.let("int", f"clamp(int({f}), 0, {last})")
        t = self.let("float", f"{f} - float({i})")
        if constant:
            return self.let(glsl_type, f"{table}[{i}]")
        return self.let(
            glsl_type,
            f"({t} > 0.0) ? mix({table}[{i}], {table}[min({i} + 1, {last})], {t}) : {table}[{i}]",
        )

    def _ramp(self, expr: ColorRamp) -> str:
        """Cycles' rgb_ramp_lookup over the ramp's table, a global constant array."""
        table = self._table("vec4", expr.table)
        last = len(expr.table) - 1
        return self._lookup("vec4", table, last, self.scalar(expr.factor), expr.constant)

    def _curve_read(self, glsl_type, table, expr, value) -> str:
        """Cycles' svm_node_curve(s) read: `value` placed in the curves' x range, looked up in
        `table`; past the ends, when extrapolating, the end segments' slopes carry on."""
        last = len(expr.table) - 1
        span = (expr.max_x - expr.min_x) or 1.0  # all curves at one x: no NaN
        f = self.let("float", f"({value} - {_float(expr.min_x)}) / {_float(span)}")
        inside = self._lookup(glsl_type, table, last, f)
        if not expr.extrapolate:
            return inside
        low = f"{table}[0] + ({table}[0] - {table}[1]) * (-{f}) * {float(last)}"
        high = (
            f"{table}[{last}] + ({table}[{last}] - {table}[{last - 1}])"
            f" * ({f} - 1.0) * {float(last)}"
        )
        return self.let(glsl_type, f"({f} < 0.0) ? {low} : (({f} > 1.0) ? {high} : {inside})")

    def _curves(self, expr: RGBCurves) -> str:
        """Cycles' svm_node_curves: channel k of the colour read from component k."""
        table = self._table("vec3", expr.table)
        color = self.color(expr.color)
        channels = [
            f"{self._curve_read('vec3', table, expr, f'{color}[{k}]')}[{k}]" for k in range(3)
        ]
        curved = self.let("vec3", f"vec3({', '.join(channels)})")
        t = self.scalar(expr.factor)
        return self.let("vec3", f"(1.0 - {t}) * {color} + {t} * {curved}")


def color_function(name: str, expr) -> str:
    writer = _Writer(name)
    result = writer.color(expr)
    return _function(writer, "vec3", name, result)


def _function(writer, glsl_type, name, result) -> str:
    body = "\n".join(writer.lines)
    tables = "".join(line + "\n" for line in writer.globals)
    return f"{tables}{glsl_type} {name}()\n{{\n{body}\n  return {result};\n}}\n"


def scalar_function(name: str, expr) -> str:
    writer = _Writer(name)
    result = writer.scalar(expr)
    return _function(writer, "float", name, result)


def fragment_function(glsl_type: str, name: str, expr) -> str:
    """`expr` as `glsl_type name()` ("vec3" or "float") in the fragment stage only: the graphs
    read fragment inputs (derivatives, the facing)."""
    write = color_function if glsl_type == "vec3" else scalar_function
    return f"#ifdef GPU_FRAGMENT_SHADER\n{write(name, expr)}#endif\n"


def height_function(name: str, expr) -> str:
    """`float name()` of a height the parallax marches read (surface/parallax.glsl) 30 to 50
    times a pixel, in the fragment stage. Its image lookups of the mesh's uv read, under
    LUCENT_PARALLAX, the level of detail of the mesh's footprint nearest to it, found once a
    pixel by `parallax_height_levels()` (parallax_frame calls it): the level-of-detail
    arithmetic of a lookup took most of its time on llvmpipe (docs/SURFACE_DETAIL.md).
    Elsewhere (a bump) they are the trilinear lookups of every graph."""
    writer = _Writer(name)
    writer.height_sites = []
    function = _function(writer, "float", name, writer.scalar(expr))
    sites = writer.height_sites
    levels = "".join(
        f"  parallax_level[{k}] = texture_level_rect({sampler}, ({jacobian}) * parallax_duv_dx, "
        f"({jacobian}) * parallax_duv_dy, MIP_LOD_BIAS);\n"
        for k, (sampler, jacobian) in enumerate(sites)
    )
    return (
        "#ifdef GPU_FRAGMENT_SHADER\n#ifdef LUCENT_PARALLAX\n"
        f"ivec4 parallax_level[{max(len(sites), 1)}]; /* (origin, size) of each lookup's level */\n"
        f"void parallax_height_levels()\n{{\n{levels}}}\n"
        "#  define PARALLAX_HEIGHT_LOOKUP(site, atlas, uv, extension) \\\n"
        "    texture_rect_linear(atlas, uv, parallax_level[site].xy, parallax_level[site].zw, extension)\n"
        "#else\n"
        "#  define PARALLAX_HEIGHT_LOOKUP(site, atlas, uv, extension) \\\n"
        "    texture_mip_linear(atlas, uv, MIP_LOD_BIAS, extension)\n"
        f"#endif\n{function}#undef PARALLAX_HEIGHT_LOOKUP\n#endif\n"
    )
