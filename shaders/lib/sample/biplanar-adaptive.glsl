// sampleBiplanarAdaptive: biplanar mapping everywhere except near the eight cube diagonals, where the
// minor plane is fetched too and the weights move continuously into triplanar's. Biplanar alone turns
// its blend within a pixel there: both remapped weights approach 0 and their ratio flips.
// Sources: Inigo Quilez, https://iquilezles.org/articles/biplanar (biplanar and triplanar weights);
// the zone around the diagonal is this lab's design.
//   vec4 sampleBiplanarAdaptive(sampler2D s, vec3 p, vec3 n, vec3 dpdx, vec3 dpdy, float k, float zone)
//   "s" texture, "p" point being textured, "n" surface normal, "dpdx"/"dpdy" footprint of p (taken
//   by the caller before any branch), "k" blend sharpness, "zone" angular radius in degrees of the
//   three-plane zone around each diagonal (0 = plain biplanar)
// Criterion: the angle between |n| and the diagonal (1,1,1)/sqrt(3), a continuous function of n.
// t = 1 - smoothstep(zone/2, zone, angle) mixes biplanar's weights (t = 0) into triplanar's (t = 1):
// the mix is continuous because biplanar's weights only jump at the diagonal itself, where t = 1.
// Helper used only here: sampleAdaptiveMix (the zone's mix factor).
// Writes g_weights. Cost: 2 fetches, 3 inside the zone (the minor plane, textureGrad in a branch).
#ifndef SAMPLE_BIPLANAR_ADAPTIVE
#define SAMPLE_BIPLANAR_ADAPTIVE
#include "fetch.glsl"
#include "biplanar-planes.glsl"
#include "triplanar-weights.glsl"

float sampleAdaptiveMix(vec3 n, float zone) {
    vec3 a = abs(n);
    // 0.57735 = 1/sqrt(3): cos of the angle to the diagonal is dot(a, (1,1,1)) / (sqrt(3) |a|)
    float c = clamp((a.x + a.y + a.z) * 0.57735 / max(length(a), 1e-6), -1.0, 1.0);
    float deg = degrees(acos(c));
    return zone > 0.0 ? 1.0 - smoothstep(0.5 * zone, zone, deg) : 0.0;
}

vec4 sampleBiplanarAdaptive(sampler2D s, vec3 p, vec3 n, vec3 dpdx, vec3 dpdy, float k, float zone) {
    BiplanarPlanes b = sampleBiplanarPlanes(n, k);
    ivec3 ma = b.ma, me = b.me;
    ivec3 mi = ivec3(3 - ma.x - me.x, 0, 0);
    mi.yz = ivec2((mi.x + 1) % 3, (mi.x + 2) % 3);
    // biplanar weights as a per-axis vector (the minor plane at 0)
    vec3 wb = vec3(0.0);
    wb[ma.x] = b.w.x;
    wb[me.x] += b.w.y;
    vec3 wt = sampleTriplanarWeights(n, k);
    float t = sampleAdaptiveMix(n, zone);
    vec3 w = mix(wb, wt, t);
    // project + fetch the two biplanar planes, gradients swizzled like the coordinates
    vec4 c = fetchGradWeighted(s, vec2(p[ma.y], p[ma.z]), vec2(dpdx[ma.y], dpdx[ma.z]), vec2(dpdy[ma.y], dpdy[ma.z]), w[ma.x])
           + fetchGradWeighted(s, vec2(p[me.y], p[me.z]), vec2(dpdx[me.y], dpdx[me.z]), vec2(dpdy[me.y], dpdy[me.z]), w[me.x]);
    // the third plane only inside the zone: a per-pixel branch, so explicit gradients
    if (t > 0.0) c += fetchGradWeighted(s, vec2(p[mi.y], p[mi.z]), vec2(dpdx[mi.y], dpdx[mi.z]), vec2(dpdy[mi.y], dpdy[mi.z]), w[mi.x]);
#ifdef LAB_INSTRUMENT
    g_weights = w;
#endif
    return c;
}

#endif
