// Plain REPEAT: one textureGrad fetch of a planar uv, the tiling the other tiling-* methods hide.
// Source: Inigo Quilez, https://iquilezles.org/articles/texturerepetition (the problem they solve)
// Ground: uv = pos.xz * scale; objects: the plane of the normal's dominant axis (lib/tiling/planar).
// Parameters: scale (texture repeats per world unit), derivatives, view (shaded | mip | fetches).
// Cost: 1 fetch per pixel.
#include "../lib/scene/footprint.glsl"
#include "../lib/tiling/planar.glsl"
#include "../lib/tiling/repeat.glsl"
#include "../lib/debug/scene-color.glsl"

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    SceneHit h = sceneTrace(fragCoord);
    Footprint f = sceneFootprint(h, fragCoord);
    vec2 dx, dy;
    vec2 uv = tilingPlanar(h.pos * u_scale, h.nor, f.dpdx * u_scale, f.dpdy * u_scale, dx, dy);
    vec3 albedo = tilingRepeat(iChannel0, uv, dx, dy).rgb;
    fragColor = sceneColor(h, albedo);
}
