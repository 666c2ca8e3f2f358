// tilingHash: four independent random numbers per integer lattice cell, for the per-tile and
// per-cell transforms of the texture-repetition techniques
// (Inigo Quilez, https://iquilezles.org/articles/texturerepetition).
//   vec4 tilingHash(vec2 c)
//   "c" cell coordinate (integer-valued: floor of the uv); returns 4 numbers in [0, 1)
// pcg4d after Jarzynski & Olano, "Hash Functions for GPU Rendering" (JCGT 2020): an integer hash,
// so a cell gets the same numbers on every GPU (the sin()-based hashes of the Shadertoys depend on
// how the GPU reduces large sin() arguments, and a changed offset is a visible change).
// Cost: ALU only (no fetch).
#ifndef TILING_HASH
#define TILING_HASH

vec4 tilingHash(vec2 c) {
    // bias into the positive range: int -> uint of a negative value is not portable in GLSL ES
    uvec4 v = uvec4(uvec2(ivec2(c) + (1 << 20)), 0x9e3779b9u, 0x85ebca6bu); // two seeds: golden ratio, murmur3
    v = v * 1664525u + 1013904223u; // LCG step (Numerical Recipes constants)
    v.x += v.y * v.w; v.y += v.z * v.x; v.z += v.x * v.y; v.w += v.y * v.z;
    v ^= v >> 16u;
    v.x += v.y * v.w; v.y += v.z * v.x; v.z += v.x * v.y; v.w += v.y * v.z;
    return vec4(v >> 8u) * (1.0 / 16777216.0); // top 24 bits: exact in fp32, so strictly below 1
}

#endif
