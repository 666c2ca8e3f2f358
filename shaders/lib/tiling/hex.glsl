// tilingHex: hex-tiling. The uv plane is covered by a grid of triangles whose vertices are the centres
// of hexagons; each vertex gets a random offset and a random rotation about its centre, and the
// three copies of the pixel's triangle are blended by sharpened barycentric weights that favour the
// brighter copy, so the blend keeps the texture's contrast.
// Source: Morten S. Mikkelsen, "Practical Real-Time Hex-Tiling", JCGT 11(2), 2022,
// https://jcgt.org/published/0011/03/05/ (written here from the paper's math)
//   vec4 tilingHex(sampler2D s, vec2 uv, vec2 dx, vec2 dy, float v, float r, float k, float g, bool vb)
//   "s" texture, "uv" continuous texture coordinate (one tile per unit), "dx"/"dy" its screen-space
//   derivatives, "v" variation (scales offsets and rotations: 0 = exactly plain repeat), "r" rotation
//   strength (0 = offsets only, 1 = any angle), "k" blend sharpness (the weight exponent; the paper
//   uses 7), "g" contrast gain on the weights (0.5 = none, larger pushes them apart; Mikkelsen's
//   demo uses 0.7 for colour, 0.5 for normal maps), "vb" true = the variance-preserving blend
//   (tilingVariance) instead of the plain weighted sum
// Helper used only here: tilingHexGain (the gain curve); the grid is tilingTriangleGrid.
//   float tilingHexGain(float x, float g)
// Each fetch's derivatives are rotated like its uv (a rotation keeps their length, so the mip level
// is the plain repeat's everywhere: no seam at triangle edges).
// Writes g_weights (view=weights): the final weight of each vertex in the channel of its lattice class
// (x + 2y mod 3; the three vertices of every triangle have three different classes), and g_debug
// (view=cells): each vertex id as its own colour, blended by the barycentric weights, triangle edges
// dark, hexagon centres white, the tile grid darker.
// Cost: 3 fetches (+1, the mean, with vb).
#ifndef TILING_HEX
#define TILING_HEX
#include "hash.glsl"
#include "triangle-grid.glsl"
#include "fetch.glsl"
#include "grid.glsl"
#include "variance.glsl"
#include "../common/globals.glsl"

float tilingHexGain(float x, float g) {
    // a symmetric S-curve through (0.5, 0.5): exponent 1 at g = 0.5 (identity), steeper above
    float e = log(1.0 - clamp(g, 0.05, 0.95)) / log(0.5);
    float h = 0.5 * pow(2.0 * min(x, 1.0 - x), e);
    return x < 0.5 ? h : 1.0 - h;
}

vec4 tilingHex(sampler2D s, vec2 uv, vec2 dx, vec2 dy, float v, float r, float k, float g, bool vb) {
    TilingTriangle t = tilingTriangleGrid(uv);
    vec4 c[3];
    vec3 wt, ids = vec3(0.0);
    for (int i = 0; i < 3; i++) {
        // per vertex: offset and rotation about the hexagon's centre, the derivatives rotated alike
        vec4 h = tilingHash(t.v[i]);
        float a = v * r * 3.1415927 * (2.0 * h.z - 1.0);
        mat2 R = mat2(cos(a), sin(a), -sin(a), cos(a));
        vec2 o = t.c[i];
        c[i] = tilingFetch(s, R * (uv - o) + o + v * h.xy, R * dx, R * dy);
        // weight: the sharpened barycentric weight, times a factor that lets the brighter copy win
        // (the paper's 0.6 falloff: 1 for white, 0.4 for black)
        float lum = dot(c[i].rgb, vec3(0.2126, 0.7152, 0.0722));
        wt[i] = pow(t.w[i], k) * mix(1.0, lum, 0.6);
        ids[i] = h.w;
    }
    wt /= max(wt.x + wt.y + wt.z, 1e-30);
    if (g != 0.5) {
        wt = vec3(tilingHexGain(wt.x, g), tilingHexGain(wt.y, g), tilingHexGain(wt.z, g));
        wt /= max(wt.x + wt.y + wt.z, 1e-30);
    }
    vec4 col = wt.x * c[0] + wt.y * c[1] + wt.z * c[2];
    if (vb) col = tilingVariance(s, col, dot(wt, wt), v);
    // debug: weights by lattice class, vertex ids, triangle edges, hexagon centres, tile grid
    g_weights = vec3(0.0);
    vec3 dbg = vec3(0.0);
    for (int i = 0; i < 3; i++) {
        g_weights[t.cls[i]] = wt[i];
        dbg += t.w[i] * (0.5 + 0.5 * cos(6.2831853 * (ids[i] + vec3(0.0, 0.33, 0.67))));
    }
    float edge = 1.0 - smoothstep(0.0, 0.04, min(t.w.x, min(t.w.y, t.w.z)));
    float centre = smoothstep(0.9, 0.93, max(t.w.x, max(t.w.y, t.w.z)));
    g_debug = mix(dbg * (1.0 - 0.6 * edge), vec3(1.0), centre) * (1.0 - 0.7 * tilingGrid(uv, dx, dy));
    return col;
}

#endif
