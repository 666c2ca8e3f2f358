// Smooth Voronoi bombing: 3x3 cells, random point and offset each, Gaussian weights renormalised
// (iq's technique 2).
// Source: Inigo Quilez, https://iquilezles.org/articles/texturerepetition (Shadertoy 4tsGzf)
// Ground: uv = pos.xz * scale; objects (parameter objects): the biplanar blend of two axis planes,
// or the dominant axis plane only (lib/tiling/planar.glsl).
// Parameters: objects (biplanar | dominant: how objects are mapped),
// variation, falloff (k of exp(-k d^2)), grads (continuous | implicit: the seed's
// implicit-derivative fetch), scale, derivatives, view (shaded | mip | fetches | cells).
// Cost: 9 fetches per pixel (twice that in the blend bands of objects=biplanar).
#include "../lib/scene/footprint.glsl"
#include "../lib/tiling/planar.glsl"
#include "../lib/tiling/voronoi.glsl"
#include "../lib/debug/scene-color.glsl"

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    SceneHit h = sceneTrace(fragCoord);
    Footprint f = sceneFootprint(h, fragCoord);
    vec3 p = h.pos * u_scale, px = f.dpdx * u_scale, py = f.dpdy * u_scale;
    TilingBlend b = tilingBlend(h.nor, u_objects == OBJECTS_BIPLANAR);
    TilingPlane t = tilingAxisPlane(p, px, py, b.axis.x);
    vec3 albedo = b.w.x * tilingVoronoi(iChannel0, t.uv, t.dx, t.dy, u_variation,
                                        u_falloff).rgb;
    if (b.w.y > 0.0) { // only in an object's blend bands: 9 more fetches
        t = tilingAxisPlane(p, px, py, b.axis.y);
        albedo += b.w.y * tilingVoronoi(iChannel0, t.uv, t.dx, t.dy, u_variation,
                                        u_falloff).rgb;
    }
    fragColor = sceneColor(h, albedo);
}
