// tilingSurface: the albedo of a scene hit for a texture-repetition technique. The ground (normal
// +y) gets the method on uv = p.xz; an object gets it on its axis planes, chosen by tilingBlend
// (planar.glsl): the dominant plane only, or the two planes biplanar mapping picks, blended.
// Mapping after Inigo Quilez, https://iquilezles.org/articles/biplanar ; the methods per
// https://iquilezles.org/articles/texturerepetition
//   vec3 tilingSurface(SceneHit h, Footprint f, float scale, bool biplanar)
//   "h" the hit, "f" its pixel footprint, "scale" tiles per world unit, "biplanar" false = the
//   dominant axis plane only (the method's own fetch count everywhere, a content seam where the
//   axis switches), true = the biplanar blend (no seam; the method runs twice in the blend bands)
// The method is the one function each technique file defines itself, after including this file
// (declared here by a GLSL prototype, so the surface code is written once for every method):
//   (technique file) vec4 tilingMethod(vec2 uv, vec2 dx, vec2 dy)
//   "uv" a planar texture coordinate (one tile per unit), "dx"/"dy" its screen-space derivatives
// and, from the method's library (tiling/fetch.glsl, or repeat.glsl for the plain repeat):
//   (method library) bool tilingImplicitLookups()
//   true where the method's lookups take implicit derivatives (grads=implicit), which want all
//   four pixels of a 2x2 quad running them: the sky samples too; otherwise the sky, whose colour
//   takes no albedo, samples none
// Cost: the method's fetches, twice in the blend bands of biplanar = true; ALU otherwise.
#ifndef TILING_SURFACE
#define TILING_SURFACE
#include "../scene/footprint.glsl"
#include "planar.glsl"

vec4 tilingMethod(vec2 uv, vec2 dx, vec2 dy);
bool tilingImplicitLookups();

vec3 tilingSurface(SceneHit h, Footprint f, float scale, bool biplanar) {
    if (h.id == ID_SKY && !tilingImplicitLookups()) return vec3(0.0);
    vec3 p = h.pos * scale, px = f.dpdx * scale, py = f.dpdy * scale;
    TilingBlend b = tilingBlend(h.nor, biplanar);
    TilingPlane t = tilingAxisPlane(p, px, py, b.axis.x);
    vec3 albedo = b.w.x * tilingMethod(t.uv, t.dx, t.dy).rgb;
    if (b.w.y > 0.0) { // only in an object's blend bands: the second plane, built only here
        t = tilingAxisPlane(p, px, py, b.axis.y);
        albedo += b.w.y * tilingMethod(t.uv, t.dx, t.dy).rgb;
    }
    return albedo;
}

#endif
