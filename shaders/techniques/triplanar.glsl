// Triplanar mapping: three planar projections (yz, zx, xy) blended by pow(|n|, k); optionally the
// stones normal map (iChannel1) projected the same way, blended per plane with the surface normal.
// Sources: Inigo Quilez, https://iquilezles.org/articles/biplanar (Shadertoy MtsGWH, "boxmap");
// normal maps: Ben Golus, https://bgolus.medium.com/normal-mapping-for-a-triplanar-shader-10bf39dca05a
// Parameters: k (blend sharpness), normals (none | naive | udn | whiteout | rnm), light (azimuth of
// the light that shows the relief), scale (texture repeats per world unit), derivatives, view.
// Cost: 3 textureGrad fetches per pixel (6 with a normal map), gradients from the shared footprint.
#include "../lib/scene/footprint.glsl"
#include "../lib/sample/triplanar.glsl"
#include "../lib/sample/triplanar-normal.glsl"
#include "../lib/debug/scene-color-normal.glsl"

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    SceneHit h = sceneTrace(fragCoord);
    Footprint f = sceneFootprint(h, fragCoord);
    vec3 p = h.pos * u_scale, dx = f.dpdx * u_scale, dy = f.dpdy * u_scale;
    // the sky's colour takes no albedo: it samples none (explicit gradients, so a per-pixel branch)
    vec3 albedo = h.id == ID_SKY ? vec3(0.0) : sampleTriplanar(iChannel0, p, h.nor, dx, dy, u_k).rgb;
    vec3 nor = h.nor;
    if (u_normals != NORMALS_NONE && h.id != ID_SKY) nor = sampleTriplanarNormal(iChannel1, p, h.nor, dx, dy, u_k, u_normals);
    fragColor = sceneColorNormal(h, albedo, nor);
}
