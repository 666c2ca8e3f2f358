// tilingGrid: coverage of the lines of the unit tile grid, about one pixel wide at any distance,
// drawn over the cells / index views so the repetition period the methods hide stays visible.
//   float tilingGrid(vec2 uv, vec2 dx, vec2 dy)
//   "uv" texture coordinate (one tile per unit), "dx"/"dy" its screen-space derivatives;
//   returns 1 on a line, 0 away from it
// Cost: ALU only (no fetch).
#ifndef TILING_GRID
#define TILING_GRID

float tilingGrid(vec2 uv, vec2 dx, vec2 dy) {
    vec2 w = abs(dx) + abs(dy);               // uv change per pixel, per axis (like fwidth)
    vec2 d = abs(uv - floor(uv + 0.5));       // distance to the nearest grid line, per axis
    vec2 px = d / max(w, vec2(1e-6));         // ... in pixels
    float l = 1.0 - smoothstep(0.5, 1.5, min(px.x, px.y));
    return l * (1.0 - smoothstep(0.15, 0.3, max(w.x, w.y))); // fade where tiles shrink to a few pixels
}

#endif
