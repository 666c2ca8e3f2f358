// tilingRepeat: plain REPEAT, the tiling every other method tries to hide: the baseline.
// Source: Inigo Quilez, https://iquilezles.org/articles/texturerepetition (the problem statement)
//   vec4 tilingRepeat(sampler2D s, vec2 uv, vec2 dx, vec2 dy)
//   "s" texture, "uv" texture coordinate (one tile per unit), "dx"/"dy" its screen-space derivatives
//   bool tilingImplicitLookups()   false: its lookup takes explicit derivatives (tiling/surface.glsl)
// Cost: 1 fetch.
#ifndef TILING_REPEAT
#define TILING_REPEAT
#include "../sample/fetch.glsl"

vec4 tilingRepeat(sampler2D s, vec2 uv, vec2 dx, vec2 dy) {
    return fetchGrad(s, uv, dx, dy);
}

bool tilingImplicitLookups() { return false; }

#endif
