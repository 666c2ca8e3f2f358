// Adaptive biplanar mapping: biplanar's two planes everywhere except within `zone` degrees of a cube
// diagonal, where the third plane is fetched too and the blend moves continuously into triplanar's,
// so the weights no longer turn within a pixel near the diagonal.
// Source: Inigo Quilez, https://iquilezles.org/articles/biplanar (biplanar, triplanar); the zone is
// this lab's design (see lib/sample/biplanar-adaptive.glsl).
// Parameters: k (blend sharpness), zone (three-plane zone, degrees), scale, derivatives, view.
// Cost: 3 textureGrad fetches at most (inside the zone), 2 elsewhere; view=fetches shows where.
#include "../lib/scene/footprint.glsl"
#include "../lib/sample/biplanar-adaptive.glsl"
#include "../lib/debug/scene-color.glsl"

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    SceneHit h = sceneTrace(fragCoord);
    Footprint f = sceneFootprint(h, fragCoord);
    // the sky's colour takes no albedo: it samples none (explicit gradients, so a per-pixel branch)
    vec3 albedo = h.id == ID_SKY ? vec3(0.0) : sampleBiplanarAdaptive(iChannel0, h.pos * u_scale, h.nor,
                                               f.dpdx * u_scale, f.dpdy * u_scale, u_k, u_zone).rgb;
    fragColor = sceneColor(h, albedo);
}
