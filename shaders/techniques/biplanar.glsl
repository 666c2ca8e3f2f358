// Biplanar mapping: only the two planes that matter (the normal's major and median axis), blended
// with weights remapped so the switch between planes is continuous; optionally the stones normal
// map (iChannel1) on the same two planes, blended per plane with the surface normal.
// Sources: Inigo Quilez, https://iquilezles.org/articles/biplanar (Shadertoy ws3Bzf, MIT);
// normal maps: Ben Golus, https://bgolus.medium.com/normal-mapping-for-a-triplanar-shader-10bf39dca05a
// Parameters: k (blend sharpness; 8 looks like triplanar at k = 8), normals (none | naive | udn |
// whiteout | rnm), light (azimuth of the relief light), scale, derivatives, view.
// Cost: 2 textureGrad fetches per pixel (4 with a normal map; triplanar: 3 and 6).
#include "../lib/scene/footprint.glsl"
#include "../lib/sample/biplanar.glsl"
#include "../lib/sample/biplanar-normal.glsl"
#include "../lib/debug/scene-color-normal.glsl"

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    SceneHit h = sceneTrace(fragCoord);
    Footprint f = sceneFootprint(h, fragCoord);
    vec3 p = h.pos * u_scale, dx = f.dpdx * u_scale, dy = f.dpdy * u_scale;
    // no fetch for the sky, whose colour takes no albedo (explicit gradients: a per-pixel branch is safe)
    vec3 albedo = h.id == ID_SKY ? vec3(0.0) : sampleBiplanar(iChannel0, p, h.nor, dx, dy, u_k).rgb;
    vec3 nor = h.nor;
    if (u_normals != NORMALS_NONE && h.id != ID_SKY) nor = sampleBiplanarNormal(iChannel1, p, h.nor, dx, dy, u_k, u_normals);
    fragColor = sceneColorNormal(h, albedo, nor);
}
