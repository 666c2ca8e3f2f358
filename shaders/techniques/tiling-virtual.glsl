// Virtual pattern: a low-frequency index (noise texture on iChannel1) picks two of n offset
// variations and blends them with a contrast term (iq's technique 3, the seed's "Method B").
// Source: Inigo Quilez, https://iquilezles.org/articles/texturerepetition (Shadertoy Xtl3zf)
// Ground: uv = pos.xz * scale; objects: the plane of the normal's dominant axis (lib/tiling/planar).
// Parameters: variation, variations (n), frequency (index periods per tile), contrast, grads
// (continuous | implicit: the seed's implicit-derivative fetch), scale, derivatives, view (shaded |
// mip | fetches | index).
// Cost: 3 fetches per pixel: 1 index + 2 texture.
#include "../lib/scene/footprint.glsl"
#include "../lib/tiling/planar.glsl"
#include "../lib/tiling/virtual.glsl"
#include "../lib/debug/scene-color.glsl"

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    SceneHit h = sceneTrace(fragCoord);
    Footprint f = sceneFootprint(h, fragCoord);
    vec2 dx, dy;
    vec2 uv = tilingPlanar(h.pos * u_scale, h.nor, f.dpdx * u_scale, f.dpdy * u_scale, dx, dy);
    vec3 albedo = tilingVirtual(iChannel0, iChannel1, uv, dx, dy,
                                u_variation, u_variations, u_frequency, u_contrast).rgb;
    fragColor = sceneColor(h, albedo);
}
