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
