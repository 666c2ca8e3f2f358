// Probe (not a technique): the mip reference for ray-differentials. The same frame and mappings,
// but each pixel's footprint is MEASURED instead of derived: the hit points of real rays half a
// pixel either side (in x, then in y), refined onto the surface and differenced where both land on
// the pixel's own surface; one-sided at an edge; an eighth of a pixel for a thin pole. A supersampled
// finite difference of the actual surface, independent of dFdx and of the tangent-plane formula.
// Parameters: those of ray-differentials (left ignored), plus out: image (use view=mip) | valid
// (white where both footprint axes could be measured).
// Cost: 9 to 17 ray marches per pixel; a probe, not for real time.
#include "../lib/scene/trace.glsl"
#include "../lib/sample/scene.glsl"
#include "../lib/debug/scene-color.glsl"

// sceneTrace stops within SCENE_HIT_EPS t of the surface: most of a sub-pixel step far away, so refine
SceneHit refinedHit(vec2 fc) {
    SceneHit h = sceneTrace(fc);
    if (h.id > ID_GROUND) {
        for (int i = 0; i < 12; i++) h.t += sceneObjects(h.ro + h.rd * h.t).x;
        h.pos = h.ro + h.rd * h.t;
    }
    return h;
}

// same object, and for objects no depth jump (the torus in front of itself)
bool sameSurface(SceneHit a, SceneHit c) {
    return a.id == c.id && (c.id == ID_GROUND || abs(a.t - c.t) < 0.1 * c.t);
}

// world-space footprint of one pixel step along e (a unit screen axis); false if no neighbour ray
// at 1/2 or 1/8 pixel lands on the same surface
bool measuredStep(SceneHit c, vec2 fc, vec2 e, out vec3 d) {
    for (int i = 0; i < 2; i++) {
        float s = i == 0 ? 0.5 : 0.125;
        SceneHit a = refinedHit(fc + s * e), b = refinedHit(fc - s * e);
        bool oa = sameSurface(a, c), ob = sameSurface(b, c);
        if (oa && ob) { d = (a.pos - b.pos) / (2.0 * s); return true; }
        if (oa) { d = (a.pos - c.pos) / s; return true; }
        if (ob) { d = (c.pos - b.pos) / s; return true; }
    }
    d = vec3(0.0);
    return false;
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    SceneHit h = refinedHit(fragCoord);
    vec3 dx, dy;
    bool valid = h.id != ID_SKY;
    valid = measuredStep(h, fragCoord, vec2(1.0, 0.0), dx) && valid;
    valid = measuredStep(h, fragCoord, vec2(0.0, 1.0), dy) && valid;
    vec3 albedo = sampleScene(iChannel0, h.id, h.pos * u_scale, h.nor, dx * u_scale, dy * u_scale,
                              u_k, u_mapping == MAPPING_TRIPLANAR).rgb;
    fragColor = u_out == OUT_VALID ? vec4(vec3(valid ? 1.0 : 0.0), 1.0) : sceneColor(h, albedo);
}
