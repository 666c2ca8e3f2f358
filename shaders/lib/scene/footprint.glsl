// sceneFootprint: the world-space pixel footprint (dpdx, dpdy) at the hit, by the method chosen in
// u_derivatives:
//   hardware  dFdx/dFdy of the hit position: wrong wherever a 2x2 quad straddles a silhouette
//   quad      per-quad neighbour rays rd + dFdx(rd), intersected with the tangent plane
//   analytic  neighbour rays from the camera for pixel (x+1, y) and (x, y+1), tangent plane
//   cone      the pixel's ray cone (spread angle from the camera's pixel angle) projected on the
//             tangent plane (ray/cone-footprint.glsl)
// Sources: Inigo Quilez, https://iquilezles.org/articles/filteringrm; ray cones: Akenine-Moller et
// al., JCGT 10(1), 2021, https://jcgt.org/published/0010/01/01/
// Helper used only here: sceneConeWidth (the cone's diameter at the hit).
//   Footprint sceneFootprint(SceneHit h, vec2 fragCoord)
// Call it for EVERY pixel, before any branch: the screen-space derivatives need uniform control flow.
// The ground-truth reference (LAB_REFERENCE) always takes the analytic footprint: it is the pixel's
// own surface whatever the method under test.
#ifndef SCENE_FOOTPRINT
#define SCENE_FOOTPRINT
#include "trace.glsl"
#include "../ray/tangent-footprint.glsl"
#include "../ray/cone-footprint.glsl"

struct Footprint { vec3 dpdx, dpdy; };

float sceneConeWidth(SceneHit h) {
    // orthographic top view: every ray is one pixel wide (sceneCamera spans u_dist over the height)
    if (u_camera == CAMERA_TOP) return u_dist / iResolution.y;
    // spread angle of the centre pixel: tan(fov/2) = 1/CAM_FOCAL over iResolution.y/2 pixels, so
    // alpha = atan(2 / (CAM_FOCAL * iResolution.y)) (the paper's constant). A pixel theta off the
    // view axis subtends alpha cos(theta) across and alpha cos^2(theta) along theta; the constant
    // alone overestimates the footprint by up to ~1.2 mip levels in this camera's corners, so the
    // spread is scaled by cos(theta) (exact across, half the error along)
    vec3 ro0, fwd;
    sceneCamera(0.5 * iResolution.xy, ro0, fwd);
    float alpha = atan(2.0 / (CAM_FOCAL * iResolution.y)) * max(dot(h.rd, fwd), 0.0);
    // the cone starts at the eye with width 0
    return 2.0 * h.t * tan(0.5 * alpha);
}

Footprint sceneFootprint(SceneHit h, vec2 fragCoord) {
    vec3 hwx = dFdx(h.pos), hwy = dFdy(h.pos);
    vec3 rox = h.ro + dFdx(h.ro), rdx = h.rd + dFdx(h.rd);
    vec3 roy = h.ro + dFdy(h.ro), rdy = h.rd + dFdy(h.rd);
    Footprint f;
#ifdef LAB_REFERENCE
    // the ground truth takes the analytic footprint whatever the method under test, for the
    // sub-pixel ray's own share: neighbour rays g_footprint (its share of the pixel, 1/N of it or
    // the grid's columns and rows) away, scaled back to one pixel for the fetch's own scaling (a
    // one-pixel step would overstate the share wherever the footprint grows fast across the pixel,
    // towards the horizon)
    vec2 step = mix(vec2(1.0), g_footprint, greaterThan(g_footprint, vec2(0.0)));
    sceneCamera(fragCoord + vec2(step.x, 0.0), rox, rdx);
    sceneCamera(fragCoord + vec2(0.0, step.y), roy, rdy);
    f.dpdx = rayTangentFootprint(h.pos, h.nor, rox, rdx) / step.x;
    f.dpdy = rayTangentFootprint(h.pos, h.nor, roy, rdy) / step.y;
    // the pilot's read-out (MAIN_REFERENCE); none for the sky, which has no texture to filter
    g_refAniso = h.id == ID_SKY ? 0.0 : length(f.dpdx) / max(length(f.dpdy), 1e-20);
    return f;
#else
    if (u_derivatives == DERIVATIVES_HARDWARE) { f.dpdx = hwx; f.dpdy = hwy; return f; }
    if (u_derivatives == DERIVATIVES_CONE) { rayConeFootprint(h.rd, h.nor, sceneConeWidth(h), f.dpdx, f.dpdy); return f; }
    if (u_derivatives == DERIVATIVES_ANALYTIC) {
        sceneCamera(fragCoord + vec2(1.0, 0.0), rox, rdx);
        sceneCamera(fragCoord + vec2(0.0, 1.0), roy, rdy);
    }
    f.dpdx = rayTangentFootprint(h.pos, h.nor, rox, rdx);
    f.dpdy = rayTangentFootprint(h.pos, h.nor, roy, rdy);
    return f;
#endif
}

#endif
