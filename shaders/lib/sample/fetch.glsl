// fetchGrad / fetchTex: the ONLY way a technique reads a texture. Each call counts one fetch in
// g_fetches (in instrumented programs: common/globals.glsl), so the fetch-count view and
// lab.fetches() can never drift from what the code does.
//   vec4 fetchGrad(sampler2D s, vec2 uv, vec2 dx, vec2 dy)  textureGrad with explicit derivatives
//   vec4 fetchTex(sampler2D s, vec2 uv)                      texture() with implicit derivatives
//   vec4 fetchMean(sampler2D s)                              the coarsest mip level: the texture's mean colour
//   vec4 fetchTable(sampler2D t, vec2 uv)                    a lookup-table read (level 0), counted in g_tableFetches
// u_footprint (app uniform) scales the gradients: 1 normally; 1/N in the ground-truth reference,
// whose N x N sub-pixel rays each filter their own 1/N share of the pixel; 0 in the brute-force
// reference (quality=brute), where every fetch reads the finest mip level.
// fetchMean reads the 1x1 level (textureLod clamps the level to the last one), so it is the mean only
// with a mipmapped sampler (filter=mipmap); u_footprint does not touch it: the mean is the mean.
// Cost: 1 fetch each (fetchTable: 1 table read, which lab.fetches() reports apart as `table`).
#ifndef SAMPLE_FETCH
#define SAMPLE_FETCH
#include "../common/globals.glsl"

vec4 fetchGrad(sampler2D s, vec2 uv, vec2 dx, vec2 dy) {
#ifdef LAB_INSTRUMENT
    g_fetches++;
#endif
    return textureGrad(s, uv, dx * u_footprint, dy * u_footprint);
}

vec4 fetchTex(sampler2D s, vec2 uv) {
#ifdef LAB_INSTRUMENT
    g_fetches++;
#endif
    // u_footprint is a uniform: both branches are uniform control flow for the implicit derivatives.
    // In a reference, dFdx(uv) spans one pixel (neighbouring fragments run the same sub-pixel ray),
    // so scaling it gives the sub-ray's share, as for fetchGrad.
    if (u_footprint == 1.0) return texture(s, uv);
    return textureGrad(s, uv, dFdx(uv) * u_footprint, dFdy(uv) * u_footprint);
}

vec4 fetchMean(sampler2D s) {
#ifdef LAB_INSTRUMENT
    g_fetches++;
#endif
    return textureLod(s, vec2(0.5), 16.0); // 16: past the last level of any texture up to 65536 texels
}

vec4 fetchTable(sampler2D t, vec2 uv) {
#ifdef LAB_INSTRUMENT
    g_tableFetches++;
#endif
    return textureLod(t, uv, 0.0);
}

#endif
