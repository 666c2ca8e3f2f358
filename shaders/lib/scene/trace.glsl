// sceneTrace: cast the pixel's ray into the scene: analytic ground plane y=0 to the horizon,
// sphere tracing for the objects.
//   SceneHit sceneTrace(vec2 fragCoord)
// Helpers: sceneSlab (the ray's interval inside the objects' slab), sceneBox (the same for the
// objects' bounding box, grown by a margin; the soft shadow of scene/light.glsl uses both),
// sceneObjectNormal (the SDF gradient).
// A sky hit has id ID_SKY and pos placed at SCENE_FAR along the ray, so every pixel has a
// well-defined pos for screen-space derivatives.
#ifndef SCENE_TRACE
#define SCENE_TRACE
#include "camera.glsl"
#include "sdf.glsl"

const float SCENE_FAR = 400.0;
// the march hits where an object is nearer than SCENE_HIT_EPS t, so a point SCENE_HIT_MARGIN or
// more from every object is never a hit (t < SCENE_FAR, and 0.01 of slack: see sceneBox)
const float SCENE_HIT_EPS = 0.0004;
const float SCENE_HIT_MARGIN = SCENE_HIT_EPS * SCENE_FAR + 0.01;

struct SceneHit {
    vec3  ro, rd;  // the pixel's ray
    float t;       // distance along rd
    vec3  pos;     // hit point
    vec3  nor;     // unit normal at the hit
    float id;      // ID_* of what was hit
};

// the parameter range [t0, t1] where the ray is inside the slab 0 <= y <= SCENE_TOP
vec2 sceneSlab(vec3 ro, vec3 rd) {
    float inv = 1.0 / (abs(rd.y) > 1e-6 ? rd.y : 1e-6);
    float ta = (0.0 - ro.y) * inv, tb = (SCENE_TOP - ro.y) * inv;
    return vec2(max(min(ta, tb), 0.0), max(ta, tb));
}

// every object of scene/sdf.glsl lies in this box (the row of poles at the back and their round
// ends below the ground included); each primitive's distance is exact, so a point m outside the
// box has sceneObjects >= m (shaders/probes/scene-box.glsl checks it on the box's grown faces)
const vec3 SCENE_BOX_MIN = vec3(-3.65, -0.05, -4.55), SCENE_BOX_MAX = vec3(3.65, SCENE_TOP, 1.4);

// the parameter range [t0, t1] where the ray is inside the box grown by m on every side (t0 > t1:
// it misses). A ray that leaves a convex box never comes back, and outside the grown box every
// point is at least m from every object: a march can stop where this range ends. The callers' 0.01
// on top of m absorbs float error, the 1e-6 that stands for a zero direction component (the ray
// drifts at most 1e-6 t from the line the range is computed for) and any object poking out of the
// box by less than that
vec2 sceneBox(vec3 ro, vec3 rd, float m) {
    vec3 inv = 1.0 / mix(rd, vec3(1e-6), lessThan(abs(rd), vec3(1e-6)));
    vec3 a = (SCENE_BOX_MIN - m - ro) * inv, b = (SCENE_BOX_MAX + m - ro) * inv;
    vec3 lo = min(a, b), hi = max(a, b);
    return vec2(max(max(lo.x, lo.y), lo.z), min(min(hi.x, hi.y), hi.z));
}

vec3 sceneObjectNormal(vec3 p) {
    // tetrahedral central differences: 4 evaluations
    const vec2 e = vec2(1.0, -1.0) * 0.0007;
    return normalize(e.xyy * sceneObjects(p + e.xyy).x + e.yyx * sceneObjects(p + e.yyx).x +
                     e.yxy * sceneObjects(p + e.yxy).x + e.xxx * sceneObjects(p + e.xxx).x);
}

SceneHit sceneTrace(vec2 fragCoord) {
    SceneHit h;
    sceneCamera(fragCoord, h.ro, h.rd);
    h.t = SCENE_FAR;
    h.id = ID_SKY;
    h.nor = vec3(0.0, 1.0, 0.0);
    float tGround = h.rd.y < 0.0 ? -h.ro.y / h.rd.y : SCENE_FAR;
    if (tGround < SCENE_FAR) { h.t = tGround; h.id = ID_GROUND; }

    // the march stops where the ray leaves the objects' box grown by the largest hit distance
    // (SCENE_HIT_MARGIN): beyond it no step can hit, so the image is the same, bit for bit,
    // and a ray that misses the box (the sky, the ground beside and far beyond the objects) marches none
    vec2 slab = sceneSlab(h.ro, h.rd), box = sceneBox(h.ro, h.rd, SCENE_HIT_MARGIN);
    float t = slab.x, tEnd = box.x <= box.y ? min(min(slab.y, h.t), box.y) : 0.0;
    for (int i = 0; i < 160 && t < tEnd; i++) {
        vec2 d = sceneObjects(h.ro + h.rd * t);
        if (d.x < SCENE_HIT_EPS * t) { h.t = t; h.id = d.y; break; }
        t += d.x;
    }
    h.pos = h.ro + h.rd * h.t;
    if (h.id > ID_GROUND) h.nor = sceneObjectNormal(h.pos);
    return h;
}

#endif
