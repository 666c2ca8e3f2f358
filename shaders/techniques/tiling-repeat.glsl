// Plain REPEAT: one textureGrad fetch of a planar uv, the tiling the other tiling-* methods hide.
// Source: Inigo Quilez, https://iquilezles.org/articles/texturerepetition (the problem they solve)
// Ground: uv = pos.xz * scale; objects (parameter objects): the biplanar blend of two axis planes,
// or the dominant axis plane only (lib/tiling/planar.glsl).
// Parameters: objects (biplanar | dominant: how objects are mapped),
// scale (texture repeats per world unit), derivatives, view (shaded | mip | fetches).
// Cost: 1 fetch per pixel (twice that in the blend bands of objects=biplanar).
#include "../lib/scene/footprint.glsl"
#include "../lib/tiling/planar.glsl"
#include "../lib/tiling/repeat.glsl"
#include "../lib/debug/scene-color.glsl"

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    SceneHit h = sceneTrace(fragCoord);
    Footprint f = sceneFootprint(h, fragCoord);
    vec3 p = h.pos * u_scale, px = f.dpdx * u_scale, py = f.dpdy * u_scale;
    TilingBlend b = tilingBlend(h.nor, u_objects == OBJECTS_BIPLANAR);
    TilingPlane t = tilingAxisPlane(p, px, py, b.axis.x);
    vec3 albedo = b.w.x * tilingRepeat(iChannel0, t.uv, t.dx, t.dy).rgb;
    if (b.w.y > 0.0) { // only in an object's blend bands: 1 more fetch
        t = tilingAxisPlane(p, px, py, b.axis.y);
        albedo += b.w.y * tilingRepeat(iChannel0, t.uv, t.dx, t.dy).rgb;
    }
    fragColor = sceneColor(h, albedo);
}
