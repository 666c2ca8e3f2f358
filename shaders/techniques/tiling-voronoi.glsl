// Smooth Voronoi bombing: 3x3 cells, random point and offset each, Gaussian weights renormalised
// (iq's technique 2).
// Source: Inigo Quilez, https://iquilezles.org/articles/texturerepetition (Shadertoy 4tsGzf)
// Ground: uv = pos.xz * scale; objects: the plane of the normal's dominant axis (lib/tiling/planar).
// Parameters: variation, falloff (k of exp(-k d^2)), grads (continuous | implicit: the seed's
// implicit-derivative fetch), scale, derivatives, view (shaded | mip | fetches | cells).
// Cost: 9 fetches per pixel.
#include "../lib/scene/footprint.glsl"
#include "../lib/tiling/planar.glsl"
#include "../lib/tiling/voronoi.glsl"
#include "../lib/debug/scene-color.glsl"

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    SceneHit h = sceneTrace(fragCoord);
    Footprint f = sceneFootprint(h, fragCoord);
    vec2 dx, dy;
    vec2 uv = tilingPlanar(h.pos * u_scale, h.nor, f.dpdx * u_scale, f.dpdy * u_scale, dx, dy);
    vec3 albedo = tilingVoronoi(iChannel0, uv, dx, dy, u_variation, u_falloff).rgb;
    fragColor = sceneColor(h, albedo);
}
