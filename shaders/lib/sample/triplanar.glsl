// sampleTriplanar: triplanar ("box") mapping with explicit gradients.
// Source: Inigo Quilez, https://iquilezles.org/articles/biplanar (triplanar reference, Shadertoy MtsGWH)
//   vec4 sampleTriplanar(sampler2D s, vec3 p, vec3 n, vec3 dpdx, vec3 dpdy, float k)
//   "s" texture, "p" point being textured, "n" unit surface normal,
//   "dpdx"/"dpdy" screen-space derivatives of p, "k" blend sharpness (1 = soft, 128 = hard)
// Writes g_weights. Cost: 3 fetches.
#ifndef SAMPLE_TRIPLANAR
#define SAMPLE_TRIPLANAR
#include "fetch.glsl"
#include "triplanar-weights.glsl"

vec4 sampleTriplanar(sampler2D s, vec3 p, vec3 n, vec3 dpdx, vec3 dpdy, float k) {
    // blend weights (largest kept at 1 before pow(), so nothing underflows at high k)
    vec3 w = sampleTriplanarWeights(n, k);
#ifdef LAB_INSTRUMENT
    g_weights = w;
#endif
    // project + fetch, each times its weight: gradients are swizzled exactly like the coordinates
    return fetchGradWeighted(s, p.yz, dpdx.yz, dpdy.yz, w.x)
         + fetchGradWeighted(s, p.zx, dpdx.zx, dpdy.zx, w.y)
         + fetchGradWeighted(s, p.xy, dpdx.xy, dpdy.xy, w.z);
}

#endif
