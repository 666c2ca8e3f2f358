// fetchGrad / fetchTex: the ONLY way a technique reads a texture. Each call counts one fetch in
// g_fetches, so the fetch-count view and lab.fetches() can never drift from what the code does.
//   vec4 fetchGrad(sampler2D s, vec2 uv, vec2 dx, vec2 dy)  textureGrad with explicit derivatives
//   vec4 fetchTex(sampler2D s, vec2 uv)                      texture() with implicit derivatives
// Cost: 1 fetch each.
#ifndef SAMPLE_FETCH
#define SAMPLE_FETCH
#include "../common/globals.glsl"

vec4 fetchGrad(sampler2D s, vec2 uv, vec2 dx, vec2 dy) {
    g_fetches++;
    return textureGrad(s, uv, dx, dy);
}

vec4 fetchTex(sampler2D s, vec2 uv) {
    g_fetches++;
    return texture(s, uv);
}

#endif
