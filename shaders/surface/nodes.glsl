/* Blender's colour nodes as Cycles evaluates them (kernel/svm/color_util.h, svm_mix.h,
 * svm_invert.h, svm_gamma.h). Float64 twin: addon/reference/nodes.py. */

vec3 node_mix_blend(int blend, float t, vec3 a, vec3 b)
{
  /* blend: the index in addon/core/material_ir.py BLENDS (a literal at every call). */
  if (blend == 1) { /* MULTIPLY */
    return mix(a, a * b, t);
  }
  if (blend == 2) { /* ADD */
    return a + t * b;
  }
  if (blend == 3) { /* SUBTRACT */
    return a - t * b;
  }
  if (blend == 4) { /* SCREEN */
    return vec3(1.0) - (vec3(1.0 - t) + t * (vec3(1.0) - b)) * (vec3(1.0) - a);
  }
  if (blend == 5) { /* DARKEN */
    return mix(a, min(a, b), t);
  }
  if (blend == 6) { /* LIGHTEN */
    return mix(a, max(a, b), t);
  }
  if (blend == 7) { /* DIFFERENCE */
    return mix(a, abs(a - b), t);
  }
  return mix(a, b, t); /* MIX */
}

vec3 node_invert(float t, vec3 color)
{
  return mix(color, vec3(1.0) - color, t);
}

/* Cycles' svm_math_gamma: negative bases stay as they are. */
vec3 node_gamma(vec3 color, float gamma)
{
  return vec3(color.r > 0.0 ? pow(color.r, gamma) : color.r,
              color.g > 0.0 ? pow(color.g, gamma) : color.g,
              color.b > 0.0 ? pow(color.b, gamma) : color.b);
}

/* The Math node (svm_math_util.h): op is the index in material_ir.py MATH_OPS. */
float node_math(int op, float a, float b)
{
  if (op == 0) {
    return a + b;
  }
  if (op == 1) {
    return a - b;
  }
  if (op == 2) {
    return a * b;
  }
  if (op == 3) {
    return (b != 0.0) ? a / b : 0.0; /* safe_divide */
  }
  if (op == 4) { /* safe_powf: negative bases only with integer exponents, else 0 */
    if (a < 0.0 && b != floor(b)) {
      return 0.0;
    }
    return (a < 0.0) ? pow(-a, b) * ((mod(b, 2.0) == 0.0) ? 1.0 : -1.0) : pow(a, b);
  }
  if (op == 5) {
    return min(a, b);
  }
  return max(a, b);
}
