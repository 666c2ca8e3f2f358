// sampleBiplanar: biplanar mapping, two textureGrad fetches (the major and the median axis plane)
// instead of triplanar's three, with explicit gradients so the axis switch leaves no mip seam.
// Source: Inigo Quilez, https://iquilezles.org/articles/biplanar (Shadertoy ws3Bzf)
//   vec4 sampleBiplanar(sampler2D s, vec3 p, vec3 n, vec3 dpdx, vec3 dpdy, float k)
//   "s" texture, "p" point being textured, "n" surface normal,
//   "dpdx"/"dpdy" screen-space derivatives of p, taken by the caller before any branch (the pixel
//   footprint), "k" blend sharpness (1 = soft, 128 = hard; 8 is IQ's default)
// Planes and weights from sampleBiplanarPlanes: finite at every k, the cube diagonal included.
// Writes g_weights. Cost: 2 fetches.
#ifndef SAMPLE_BIPLANAR
#define SAMPLE_BIPLANAR
#include "fetch.glsl"
#include "biplanar-planes.glsl"

vec4 sampleBiplanar(sampler2D s, vec3 p, vec3 n, vec3 dpdx, vec3 dpdy, float k) {
    BiplanarPlanes b = sampleBiplanarPlanes(n, k);
    ivec3 ma = b.ma, me = b.me;
    // project + fetch: the gradients are swizzled exactly like the coordinates, so they stay the
    // derivatives of a continuous position even where the plane switches between pixels; each fetch
    // times its weight (they already sum to 1)
#ifdef LAB_INSTRUMENT
    g_weights = vec3(0.0);
    g_weights[ma.x] = b.w.x;
    g_weights[me.x] += b.w.y;
#endif
    return fetchGradWeighted(s, vec2(p[ma.y], p[ma.z]), vec2(dpdx[ma.y], dpdx[ma.z]), vec2(dpdy[ma.y], dpdy[ma.z]), b.w.x)
         + fetchGradWeighted(s, vec2(p[me.y], p[me.z]), vec2(dpdx[me.y], dpdx[me.z]), vec2(dpdy[me.y], dpdy[me.z]), b.w.y);
}

#endif
