// Biplanar mapping: only the two planes that matter (the normal's major and median axis), blended
// with weights remapped so the switch between planes is continuous.
// Source: Inigo Quilez, https://iquilezles.org/articles/biplanar (Shadertoy ws3Bzf, MIT)
// Parameters: k (blend sharpness; 8 looks like triplanar at k = 8), scale, derivatives, view.
// Cost: 2 textureGrad fetches per pixel (triplanar: 3), gradients from the shared pixel footprint.
#include "../lib/scene/footprint.glsl"
#include "../lib/sample/biplanar.glsl"
#include "../lib/debug/scene-color.glsl"

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    SceneHit h = sceneTrace(fragCoord);
    Footprint f = sceneFootprint(h, fragCoord);
    vec3 albedo = sampleBiplanar(iChannel0, h.pos * u_scale, h.nor,
                                 f.dpdx * u_scale, f.dpdy * u_scale, u_k).rgb;
    fragColor = sceneColor(h, albedo);
}
