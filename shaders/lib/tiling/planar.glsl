// tilingPlanar: the planar uv the texture-repetition techniques tile, with its derivatives.
// The ground (normal +y) gets p.xz; an object gets the plane of its normal's dominant axis
// (x: p.zy, y: p.xz, z: p.xy, so walls show the texture upright). One plane per pixel keeps every
// technique at its own fetch count (1, 4, 9, 3) on the objects too; the price is a visible content
// seam where the dominant axis switches on curved objects (the derivatives are swizzled like the
// coordinates, so it is not a mip seam). Blending the three planes would triple the cost.
// Mapping after Inigo Quilez, https://iquilezles.org/articles/biplanar ; tiling per
// https://iquilezles.org/articles/texturerepetition
//   vec2 tilingPlanar(vec3 p, vec3 n, vec3 dpdx, vec3 dpdy, out vec2 dx, out vec2 dy)
//   "p" point being textured (already scaled to tiles), "n" unit normal, "dpdx"/"dpdy" world-space
//   pixel footprint of p (scaled alike); returns uv, writes its derivatives dx, dy
// Cost: ALU only (no fetch).
#ifndef TILING_PLANAR
#define TILING_PLANAR

vec2 tilingPlanar(vec3 p, vec3 n, vec3 dpdx, vec3 dpdy, out vec2 dx, out vec2 dy) {
    vec3 a = abs(n);
    if (a.y >= a.x && a.y >= a.z) { dx = dpdx.xz; dy = dpdy.xz; return p.xz; } // ground first: exact p.xz
    if (a.x >= a.z)               { dx = dpdx.zy; dy = dpdy.zy; return p.zy; }
    dx = dpdx.xy; dy = dpdy.xy; return p.xy;
}

#endif
