// Ray differentials: mip selection for a ray-marched surface. Neighbouring pixels of a 2x2 quad can
// hit different objects, so dFdx(pos) ("hardware") is garbage at silhouettes and depth jumps: the
// thin poles and every object outline get far too coarse mips. Neighbour rays for pixel x+1 and
// y+1 from the camera, intersected with the tangent plane at the hit ("analytic"; "quad" is the
// per-quad rd + dFdx(rd) of texture-mapping-advanced.md), give the footprint of the pixel's own surface.
// Source: Inigo Quilez, https://iquilezles.org/articles/filteringrm
// Parameters: derivatives, left (hardware: the left half always hardware), mapping (objects), k,
// scale, view (mip shows the wrong levels as coloured outlines).
// Cost: 2 fetches per pixel on the objects with mapping=biplanar (3 with triplanar), 1 on the planar ground.
#include "../lib/scene/footprint.glsl"
#include "../lib/sample/scene.glsl"
#include "../lib/debug/scene-color.glsl"

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    SceneHit h = sceneTrace(fragCoord);
    Footprint f = sceneFootprint(h, fragCoord); // every pixel, before any branch
    vec3 hwx = dFdx(h.pos), hwy = dFdy(h.pos);
    // left=hardware: the left half shows what hardware derivatives do to the same frame (split at an
    // even column, so no 2x2 quad straddles it)
    bool halves = u_left == LEFT_HARDWARE;
    float split = 2.0 * floor(0.25 * iResolution.x);
    bool left = halves && fragCoord.x < split;
#ifdef LAB_REFERENCE
    left = false; // the ground truth of both halves: the pixel's own footprint
#endif
    vec3 dx = left ? hwx : f.dpdx, dy = left ? hwy : f.dpdy;
    vec3 albedo = sampleScene(iChannel0, h.id, h.pos * u_scale, h.nor, dx * u_scale, dy * u_scale,
                              u_k, u_mapping == MAPPING_TRIPLANAR).rgb;
    fragColor = sceneColor(h, albedo);
    if (halves && abs(fragCoord.x - split) < 1.0 && u_probe == 0) fragColor.rgb = vec3(1.0, 0.85, 0.1); // divider
}
