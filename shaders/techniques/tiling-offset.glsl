// Random offset + mirror per tile, 4 tiles blended (iq's technique 1, the seed's "Method A").
// Source: Inigo Quilez, https://iquilezles.org/articles/texturerepetition (Shadertoy lt2GDd)
// Ground: uv = pos.xz * scale; objects (parameter objects): the biplanar blend of two axis planes,
// or the dominant axis plane only (lib/tiling/planar.glsl).
// Parameters: objects (biplanar | dominant: how objects are mapped),
// variation, blend (width in tiles), grads (continuous: explicit derivatives of the
// continuous uv; implicit: the seed's implicit-derivative fetch, with seams), scale, derivatives,
// view (shaded | mip | fetches | cells).
// Cost: 4 fetches per pixel (twice that in the blend bands of objects=biplanar).
#include "../lib/scene/footprint.glsl"
#include "../lib/tiling/planar.glsl"
#include "../lib/tiling/offset.glsl"
#include "../lib/debug/scene-color.glsl"

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    SceneHit h = sceneTrace(fragCoord);
    Footprint f = sceneFootprint(h, fragCoord);
    TilingPlanes t = tilingPlanes(h.pos * u_scale, h.nor, f.dpdx * u_scale, f.dpdy * u_scale,
                                  u_objects == OBJECTS_BIPLANAR);
    vec3 albedo = t.w.x * tilingOffset(iChannel0, t.a.uv, t.a.dx, t.a.dy, u_variation, u_blend).rgb;
    if (t.w.y > 0.0) // only in an object's blend bands: 4 more fetches
        albedo += t.w.y * tilingOffset(iChannel0, t.b.uv, t.b.dx, t.b.dy, u_variation, u_blend).rgb;
    fragColor = sceneColor(h, albedo);
}
