// Random offset + mirror per tile, 4 tiles blended (iq's technique 1, the seed's "Method A").
// Source: Inigo Quilez, https://iquilezles.org/articles/texturerepetition (Shadertoy lt2GDd)
// Ground: uv = pos.xz * scale; objects: the plane of the normal's dominant axis (lib/tiling/planar).
// Parameters: variation, blend (width in tiles), grads (continuous: explicit derivatives of the
// continuous uv; implicit: the seed's implicit-derivative fetch, with seams), scale, derivatives,
// view (shaded | mip | fetches | cells).
// Cost: 4 fetches per pixel.
#include "../lib/scene/footprint.glsl"
#include "../lib/tiling/planar.glsl"
#include "../lib/tiling/offset.glsl"
#include "../lib/debug/scene-color.glsl"

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    SceneHit h = sceneTrace(fragCoord);
    Footprint f = sceneFootprint(h, fragCoord);
    vec2 dx, dy;
    vec2 uv = tilingPlanar(h.pos * u_scale, h.nor, f.dpdx * u_scale, f.dpdy * u_scale, dx, dy);
    vec3 albedo = tilingOffset(iChannel0, uv, dx, dy, u_variation, u_blend).rgb;
    fragColor = sceneColor(h, albedo);
}
