// tilingHistogram: histogram-preserving tiling and blending. Three randomly offset copies of the
// Gaussianised texture (each decorrelated colour channel mapped to a Gaussian of mean 0.5) are
// blended on the hex-tiling triangle grid with the variance-preserving operator, which keeps a
// Gaussian the same Gaussian; the inverse table maps the result back to the texture's own histogram.
// Sources: Heitz & Neyret, "High-Performance By-Example Noise using a Histogram-Preserving Blending
// Operator", HPG 2018, https://hal.inria.fr/hal-01824773 ; Deliot & Heitz, "Procedural Stochastic
// Textures by Tiling and Blending", GPU Zen 2, 2019 (colour space, table per mip level); Burley,
// JCGT vol. 8 no. 4, 2019, http://jcgt.org/published/0008/04/02/ (the weight exponent against ghosting).
// The tables are computed by the app (src/tiling/histogram.ts) from the image in iChannel0.
//   vec4 tilingHistogram(sampler2D g, sampler2D t, vec2 uv, vec2 dx, vec2 dy, float v, float k)
//   "g" the Gaussianised texture (rgb = the three decorrelated channels), "t" the inverse table
//   (256 entries wide; row c * L + l holds channel c's colour contribution at mip level l, L levels),
//   "uv" continuous texture coordinate (one tile per unit), "dx"/"dy" its screen-space derivatives,
//   "v" variation (scales the offsets, and fades the variance correction in: 0 = three identical
//   copies, the plain repeat through the table), "k" weight exponent (Burley: 2..8; 1 = Heitz-Neyret)
// Helper used only here: tilingHistogramLod (the mip level the fetches read, for the table row).
//   float tilingHistogramLod(vec2 size, vec2 dx, vec2 dy)
// The level follows the sampler's anisotropic rule for 8x anisotropy (the default aniso): the
// footprint's minor axis, or its major one over 8 where the ellipse is longer than 8:1.
// Writes g_weights (view=weights): each vertex's weight in the channel of its lattice class.
// view=mip returns the linear blend of the three reads (the app binds the mip stand-in as "g").
// Cost: 3 fetches and 3 table reads.
#ifndef TILING_HISTOGRAM
#define TILING_HISTOGRAM
#include "hash.glsl"
#include "triangle-grid.glsl"
#include "fetch.glsl"
#include "../common/globals.glsl"

float tilingHistogramLod(vec2 size, vec2 dx, vec2 dy) {
    vec2 a = dx * size * g_footprint.x, b = dy * size * g_footprint.y;
    float ma = max(dot(a, a), dot(b, b)), mi = min(dot(a, a), dot(b, b));
    return 0.5 * log2(max(max(mi, ma / 64.0), 1e-12)); // 64 = 8^2: the anisotropy limit, squared
}

vec4 tilingHistogram(sampler2D g, sampler2D t, vec2 uv, vec2 dx, vec2 dy, float v, float k) {
    TilingTriangle tri = tilingTriangleGrid(uv);
    // blend weights: sharpened barycentric, normalised (the operator needs sum w = 1)
    vec3 w = pow(tri.w, vec3(k));
    w /= max(w.x + w.y + w.z, 1e-30);
    vec3 G = vec3(0.0);
    for (int i = 0; i < 3; i++) {
        vec4 h = tilingHash(tri.v[i]);
        G += w[i] * tilingFetch(g, uv + v * h.xy, dx, dy).rgb;
    }
    g_weights = vec3(0.0);
    for (int i = 0; i < 3; i++) g_weights[tri.cls[i]] = w[i];
    if (u_view == VIEW_MIP) return vec4(G, 1.0); // three reads of one flat level colour: that colour
    // the variance-preserving blend around the Gaussian's mean 0.5
    G = 0.5 + (G - 0.5) * mix(1.0, inversesqrt(max(dot(w, w), 1e-6)), clamp(v, 0.0, 1.0));
    // inverse table: the row of each channel at the level the fetches read, between two levels
    vec2 ts = vec2(textureSize(t, 0));
    float levels = ts.y / 3.0;
    float lod = clamp(tilingHistogramLod(vec2(textureSize(g, 0)), dx, dy), 0.0, levels - 1.0);
    vec3 col = vec3(0.0);
    for (int c = 0; c < 3; c++) {
        float x = (clamp(G[c], 0.0, 1.0) * (ts.x - 1.0) + 0.5) / ts.x;
        float y = (float(c) * levels + lod + 0.5) / ts.y;
        col += fetchTable(t, vec2(x, y)).rgb;
    }
    return vec4(clamp(col, 0.0, 1.0), 1.0);
}

#endif
