// Virtual pattern: a low-frequency index (noise texture on iChannel1) picks two of n offset
// variations and blends them with a contrast term (iq's technique 3, the seed's "Method B").
// Source: Inigo Quilez, https://iquilezles.org/articles/texturerepetition (Shadertoy Xtl3zf)
// Ground: uv = pos.xz * scale; objects (parameter objects): the biplanar blend of two axis planes,
// or the dominant axis plane only (lib/tiling/planar.glsl).
// Parameters: objects (biplanar | dominant: how objects are mapped),
// variation, variations (n), frequency (index periods per tile), contrast, grads
// (continuous | implicit: the seed's implicit-derivative fetch), scale, derivatives, view (shaded |
// mip | fetches | index).
// Cost: 3 fetches per pixel, 1 index + 2 texture; twice that in the blend bands of
// objects=biplanar.
#include "../lib/scene/footprint.glsl"
#include "../lib/tiling/planar.glsl"
#include "../lib/tiling/virtual.glsl"
#include "../lib/debug/scene-color.glsl"

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    SceneHit h = sceneTrace(fragCoord);
    Footprint f = sceneFootprint(h, fragCoord);
    vec3 p = h.pos * u_scale, px = f.dpdx * u_scale, py = f.dpdy * u_scale;
    TilingBlend b = tilingBlend(h.nor, u_objects == OBJECTS_BIPLANAR);
    TilingPlane t = tilingAxisPlane(p, px, py, b.axis.x);
    vec3 albedo = b.w.x * tilingVirtual(iChannel0, iChannel1, t.uv, t.dx, t.dy,
                                        u_variation, u_variations, u_frequency, u_contrast).rgb;
    if (b.w.y > 0.0) { // only in an object's blend bands: 3 more fetches
        t = tilingAxisPlane(p, px, py, b.axis.y);
        albedo += b.w.y * tilingVirtual(iChannel0, iChannel1, t.uv, t.dx, t.dy,
                                        u_variation, u_variations, u_frequency, u_contrast).rgb;
    }
    fragColor = sceneColor(h, albedo);
}
