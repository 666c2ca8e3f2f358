// tilingOffset: repetition broken by a random offset and mirror per tile; the four tiles around
// the pixel are blended bilinearly (iq's technique 1; "Method A" of texture-mapping-advanced.md).
// Source: Inigo Quilez, https://iquilezles.org/articles/texturerepetition (Shadertoy lt2GDd)
//   vec4 tilingOffset(sampler2D s, vec2 uv, vec2 dx, vec2 dy, float v, float w, bool vb)
//   "s" texture, "uv" continuous texture coordinate (one tile per unit), "dx"/"dy" its screen-space
//   derivatives, "v" variation (0 = exactly plain repeat, 1 = random offset in the whole tile and a
//   mirror per axis with probability 1/2), "w" blend width in tiles, 0 < w <= 1 (0.5 = iq's
//   smoothstep(0.25, 0.75): each lattice point's tile owns a (1-w)-wide square around it), "vb" true =
//   the variance-preserving blend (tilingVariance) instead of the plain weighted sum
// Every fetch gets the derivatives of the continuous uv, mirrored like its uv, so the mip level is
// the same on both sides of a tile border (texture() with implicit derivatives has seams there).
// Writes g_debug (view=cells): each tile's applied offset as red/green, mirror as blue, grid dark.
// Cost: 4 fetches (+1, the mean, with vb).
#ifndef TILING_OFFSET
#define TILING_OFFSET
#include "hash.glsl"
#include "fetch.glsl"
#include "grid.glsl"
#include "variance.glsl"
#include "../common/globals.glsl"

vec4 tilingOffset(sampler2D s, vec2 uv, vec2 dx, vec2 dy, float v, float w, bool vb) {
    vec2 i = floor(uv), f = fract(uv);
    // bilinear blend weights between the lattice points i and i+1, smoothed; smoothstep needs
    // edge0 < edge1, hence the floor on w
    w = clamp(w, 0.01, 1.0);
    vec2 b = smoothstep(0.5 - 0.5 * w, 0.5 + 0.5 * w, f);
    vec4 col = vec4(0.0);
    vec3 dbg = vec3(0.0);
    float w2 = 0.0;
    for (int k = 0; k < 4; k++) {
        vec2 g = vec2(k & 1, k >> 1);
        // per-tile transform: mirror sign per axis (probability v/2, none at v = 0), offset v*h.xy
        vec4 h = tilingHash(i + g);
        vec2 m = mix(vec2(1.0), vec2(-1.0), vec2(lessThan(h.zw, vec2(0.5 * v))));
        vec2 o = v * h.xy;
        vec2 bw = mix(1.0 - b, b, g);
        float wk = bw.x * bw.y;
        w2 += wk * wk;
        // fetch: the uv and its derivatives transformed alike (outside the smoothstep's band, the
        // weight of two or three of the four points is exactly 0: a reference reads no texel for them)
        col += tilingFetchWeighted(s, uv * m + o, dx * m, dy * m, wk);
#ifdef LAB_INSTRUMENT
        dbg += wk * (0.15 + 0.85 * vec3(o, 0.5 * dot(step(m, vec2(0.0)), vec2(1.0))));
#endif
    }
#ifdef LAB_INSTRUMENT
    g_debug = dbg * (1.0 - 0.7 * tilingGrid(uv, dx, dy));
#endif
    return vb ? tilingVariance(s, col, w2, v) : col;
}

#endif
