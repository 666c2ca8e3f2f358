// Triplanar mapping: three planar projections (yz, zx, xy) blended by pow(|n|, k).
// Source: Inigo Quilez, https://iquilezles.org/articles/biplanar (Shadertoy MtsGWH, "boxmap")
// Parameters: k (blend sharpness), scale (texture repeats per world unit), derivatives, view.
// Cost: 3 textureGrad fetches per pixel, gradients from the shared pixel footprint.
#include "../lib/scene/footprint.glsl"
#include "../lib/sample/triplanar.glsl"
#include "../lib/debug/scene-color.glsl"

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    SceneHit h = sceneTrace(fragCoord);
    Footprint f = sceneFootprint(h, fragCoord);
    vec3 albedo = sampleTriplanar(iChannel0, h.pos * u_scale, h.nor,
                                  f.dpdx * u_scale, f.dpdy * u_scale, u_k).rgb;
    fragColor = sceneColor(h, albedo);
}
