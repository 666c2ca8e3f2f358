// Gradient propagation: biplanar mapping looked up with plain texture lookups, whose implicit
// derivatives are those of the plane coordinate, which jumps where the projection axis flips
// (one-pixel mip seams), or with textureGrad and the derivatives of the continuous position,
// swizzled per plane (no seam).
// Source: Inigo Quilez, https://iquilezles.org/articles/biplanar (the textureGrad note)
// Parameters: lookup (texture | grad), k, scale, derivatives (grad only), view; camera=seam frames
// the sphere where three axis-switch lines meet. view=mip shows the seam as a line of coarse levels.
// Cost: 2 fetches per pixel either way.
#include "../lib/scene/footprint.glsl"
#include "../lib/sample/biplanar.glsl"
#include "../lib/sample/biplanar-texture.glsl"
#include "../lib/debug/scene-color.glsl"

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    SceneHit h = sceneTrace(fragCoord);
    Footprint f = sceneFootprint(h, fragCoord);
    vec3 p = h.pos * u_scale;
    vec3 albedo = vec3(0.0);
    // u_lookup is a uniform, so the implicit lookup's branch is uniform control flow, as implicit
    // derivatives need; the ground truth (LAB_REFERENCE) is the seam-free lookup
    bool implicit = u_lookup == LOOKUP_TEXTURE;
#ifdef LAB_REFERENCE
    implicit = false;
#endif
    // implicit derivatives need the whole 2x2 quad to run the lookup, the sky too; the explicit
    // lookup samples no albedo where the sky's colour takes none
    if (implicit) albedo = sampleBiplanarTexture(iChannel0, p, h.nor, u_k).rgb;
    else if (h.id != ID_SKY) albedo = sampleBiplanar(iChannel0, p, h.nor, f.dpdx * u_scale, f.dpdy * u_scale, u_k).rgb;
    fragColor = sceneColor(h, albedo);
}
