// fetchGrad / fetchTex: the ONLY way a technique reads a texture. Each call counts one fetch in
// g_fetches (in instrumented programs: common/globals.glsl), so the fetch-count view and
// lab.fetches() can never drift from what the code does.
//   vec4 fetchGrad(sampler2D s, vec2 uv, vec2 dx, vec2 dy)  textureGrad with explicit derivatives
//   vec4 fetchGradWeighted(sampler2D s, vec2 uv, vec2 dx, vec2 dy, float w)
//                                                            w times fetchGrad: a term of a blend
//   vec4 fetchTex(sampler2D s, vec2 uv)                      texture() with implicit derivatives
//   vec4 fetchMean(sampler2D s)                              the coarsest mip level: the texture's mean colour
//   vec4 fetchTable(sampler2D t, vec2 uv)                    a lookup-table read (level 0), counted in g_tableFetches
//   vec4 fetchEncoded(vec4 t)                                what the three colour reads return: t, or in a
//                                                            reference, a linear-light copy's texel encoded again
// g_footprint (app global, per screen axis) scales the gradients: 1 normally; in the ground-truth
// reference one over its grid's columns and rows (MAIN_REFERENCE in src/shaders/prelude.ts), so each
// of its sub-pixel rays filters its own share of the pixel; 0 in the brute-force reference
// (quality=brute), where every fetch reads the finest mip level. u_footprint (app uniform) is the mode:
// 1 in a normal draw, where fetchTex is a plain texture().
// fetchMean reads the 1x1 level (textureLod clamps the level to the last one), so it is the mean only
// with a mipmapped sampler (filter=mipmap); g_footprint does not touch it: the mean is the mean.
// Cost: 1 fetch each (fetchTable: 1 table read, which lab.fetches() reports apart as `table`).
#ifndef SAMPLE_FETCH
#define SAMPLE_FETCH
#include "../common/globals.glsl"

// A ground truth with reflight=linear binds the material as a linear-light copy (src/linear-light.ts:
// texels decoded with pow 2.2, mips averaged in linear light, alpha + 2 as its mark); what the filter
// returns is encoded again, so the technique's code sees display-encoded colour as everywhere else.
vec4 fetchEncoded(vec4 t) {
#ifdef LAB_REFERENCE
    if (t.a >= 1.5) return vec4(pow(max(t.rgb, 0.0), vec3(1.0 / 2.2)), t.a - 2.0);
#endif
    return t;
}

vec4 fetchGrad(sampler2D s, vec2 uv, vec2 dx, vec2 dy) {
#ifdef LAB_INSTRUMENT
    g_fetches++;
#endif
    return fetchEncoded(textureGrad(s, uv, dx * g_footprint.x, dy * g_footprint.y));
}

// A term of weight 0 is 0 whatever the texel is (every texture read here holds finite values), so a
// ground-truth reference that does not count fetches reads nothing for it: the same image (bit for
// bit on SwiftShader; a GPU that fuses the blend's multiply-adds where no branch stands between them
// may differ in the last bit of a float level), and fewer reads where a blend gives whole planes no
// weight: triplanar's and biplanar's on the ground and the cube's faces (two of triplanar's three
// planes), biplanar's second plane wherever the normal's median component is below 0.5773 (much of
// the sphere and torus); through sampleTriplanar / sampleBiplanar also gradients, ray-differentials
// and the probes, and tiling-offset's lattice points outside its smoothstep's band (tilingFetchWeighted).
// Everywhere else, and wherever the instrumentation is compiled in (the views fetches, weights,
// cells and index, lab.fetches(), and their references), every term is read as the technique reads it.
vec4 fetchGradWeighted(sampler2D s, vec2 uv, vec2 dx, vec2 dy, float w) {
#if defined(LAB_REFERENCE) && !defined(LAB_INSTRUMENT)
    if (w == 0.0 && !u_refEveryFetch) return vec4(0.0); // u_refEveryFetch: lab.reference({ everyFetch: true }), to time it
#endif
    return fetchGrad(s, uv, dx, dy) * w;
}

vec4 fetchTex(sampler2D s, vec2 uv) {
#ifdef LAB_INSTRUMENT
    g_fetches++;
#endif
    // u_footprint is a uniform: both branches are uniform control flow for the implicit derivatives.
    // In a reference, dFdx(uv) spans one pixel (neighbouring fragments run the same sub-pixel ray),
    // so scaling it gives the sub-ray's share, as for fetchGrad.
    if (u_footprint == 1.0) return fetchEncoded(texture(s, uv));
    return fetchEncoded(textureGrad(s, uv, dFdx(uv) * g_footprint.x, dFdy(uv) * g_footprint.y));
}

vec4 fetchMean(sampler2D s) {
#ifdef LAB_INSTRUMENT
    g_fetches++;
#endif
    return fetchEncoded(textureLod(s, vec2(0.5), 16.0)); // 16: past the last level of any texture up to 65536 texels
}

vec4 fetchTable(sampler2D t, vec2 uv) {
#ifdef LAB_INSTRUMENT
    g_tableFetches++;
#endif
    return textureLod(t, uv, 0.0);
}

#endif
