// Hex-tiling: a triangle grid of hexagon centres, a random offset and rotation per centre, the three
// copies of the pixel's triangle blended by sharpened, luminance-weighted barycentric weights.
// Source: Morten S. Mikkelsen, "Practical Real-Time Hex-Tiling", JCGT 11(2), 2022,
// https://jcgt.org/published/0011/03/05/
// Parameters: variation, rotation (strength: 0 = offsets only), sharpness (the weight exponent),
// contrastgain (on the weights: 0.5 = none; default 0.7, Mikkelsen's demo's for colour), blend
// (linear | variance: the variance-preserving blend around the texture's mean,
// lib/tiling/variance.glsl), grads (continuous | implicit: the
// implicit-derivative lookup of the jumped uv), scale, objects (biplanar | dominant,
// lib/tiling/surface.glsl), derivatives, view (shaded | mip | fetches | weights | cells).
// Cost: 3 fetches per pixel (4 with blend=variance: the mean; twice that in the blend bands of
// objects=biplanar).
#include "../lib/tiling/surface.glsl"
#include "../lib/debug/scene-color.glsl"
#include "../lib/tiling/hex.glsl"

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    SceneHit h = sceneTrace(fragCoord);
    vec3 albedo = tilingSurface(h, sceneFootprint(h, fragCoord), u_scale, u_objects == OBJECTS_BIPLANAR);
    fragColor = sceneColor(h, albedo);
}

// the method: three rotated, offset copies on a hexagon grid, blended by contrast-keeping weights
vec4 tilingMethod(vec2 uv, vec2 dx, vec2 dy) {
    return tilingHex(iChannel0, uv, dx, dy, u_variation, u_rotation, u_sharpness, u_contrastgain,
                     u_blend == BLEND_VARIANCE);
}
