// tilingFetch: one fetch of a per-tile transformed uv, for the texture-repetition techniques.
// Source: Inigo Quilez, https://iquilezles.org/articles/texturerepetition
//   vec4 tilingFetch(sampler2D s, vec2 uv, vec2 dx, vec2 dy)
//   vec4 tilingFetchWeighted(sampler2D s, vec2 uv, vec2 dx, vec2 dy, float w)   w times tilingFetch
//   bool tilingImplicitLookups()   whether tilingFetch takes implicit derivatives (grads=implicit
//   outside a reference): tilingSurface (surface.glsl) then samples the sky too
//   "s" texture, "uv" the tile's transformed coordinate (it jumps at tile borders), "dx"/"dy" the
//   screen-space derivatives of the CONTINUOUS uv, transformed like uv (a mirror flips their sign)
// textureGrad with those derivatives selects the same mip on both sides of a tile border: no seam.
// Every technique that includes this file declares the choice grads = continuous | implicit (a unit
// test checks it): implicit shows the common error instead, texture(), whose implicit derivatives are
// those of the JUMPED uv, so a 2x2 pixel quad straddling a border sees a derivative of a whole tile,
// picks a far too coarse mip and draws a seam line along every border (texture-mapping-advanced.md
// writes the methods that way).
// The ground-truth reference (LAB_REFERENCE) always takes the continuous derivatives.
// Cost: 1 fetch.
#ifndef TILING_FETCH
#define TILING_FETCH
#include "../sample/fetch.glsl"

vec4 tilingFetch(sampler2D s, vec2 uv, vec2 dx, vec2 dy) {
#ifndef LAB_REFERENCE
    if (u_grads == GRADS_IMPLICIT) return fetchTex(s, uv); // deliberately wrong, to show the seams
#endif
    return fetchGrad(s, uv, dx, dy);
}

bool tilingImplicitLookups() {
#ifdef LAB_REFERENCE
    return false;
#else
    return u_grads == GRADS_IMPLICIT;
#endif
}

// w times tilingFetch, a term of a blend: in a reference a term of weight 0 reads no texel
// (fetchGradWeighted in ../sample/fetch.glsl: the same image)
vec4 tilingFetchWeighted(sampler2D s, vec2 uv, vec2 dx, vec2 dy, float w) {
#ifdef LAB_REFERENCE
    return fetchGradWeighted(s, uv, dx, dy, w);
#else
    return tilingFetch(s, uv, dx, dy) * w;
#endif
}

#endif
