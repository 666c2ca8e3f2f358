// sceneObjects: signed distance to the scene's objects (the ground plane is intersected
// analytically in scene/trace.glsl), with the id of the closest one.
//   vec2 sceneObjects(vec3 p)   returns (distance, id)
// Objects: a sphere, an axis-aligned rounded box (flat faces), a tilted torus (continuously varying
// normals) and a row of thin poles in the back (silhouettes for the ray-differential views).
// Helpers used only here: the primitives sdSphere, sdRoundBox, sdTorus, sdPole and opNearest
// (the closer of two (distance, id) pairs).
// An object moved or added here must stay inside SCENE_BOX_MIN..MAX (scene/trace.glsl): the
// marches stop where a ray leaves that box.
// Distance functions after Inigo Quilez, https://iquilezles.org/articles/distfunctions
#ifndef SCENE_SDF
#define SCENE_SDF

const float ID_SKY = 0.0, ID_GROUND = 1.0, ID_SPHERE = 2.0, ID_BOX = 3.0, ID_TORUS = 4.0, ID_POLE = 5.0;
const float SCENE_TOP = 3.2; // no object reaches above SCENE_TOP (the poles' round ends dip under the ground): rays march only in 0 <= y <= SCENE_TOP

float sdSphere(vec3 p, float r) { return length(p) - r; }

float sdRoundBox(vec3 p, vec3 b, float r) {
    vec3 q = abs(p) - b + r;
    return length(max(q, 0.0)) + min(max(q.x, max(q.y, q.z)), 0.0) - r;
}

float sdTorus(vec3 p, vec2 t) { return length(vec2(length(p.xz) - t.x, p.y)) - t.y; }

// a vertical capsule of radius r from y=0 to y=h
float sdPole(vec3 p, float h, float r) { p.y -= clamp(p.y, 0.0, h); return length(p) - r; }

vec2 opNearest(vec2 a, vec2 b) { return a.x < b.x ? a : b; }

vec2 sceneObjects(vec3 p) {
    vec2 r = vec2(sdSphere(p - vec3(-2.4, 1.0, 0.4), 1.0), ID_SPHERE);
    r = opNearest(r, vec2(sdRoundBox(p - vec3(0.0, 0.8, -0.3), vec3(0.8), 0.06), ID_BOX));
    // torus tilted 60 degrees about x: normals sweep every direction
    vec3 q = p - vec3(2.4, 1.05, 0.3);
    const float c = 0.5, s = 0.8660254; // cos, sin of 60 degrees
    q = vec3(q.x, c * q.y - s * q.z, s * q.y + c * q.z);
    r = opNearest(r, vec2(sdTorus(q, vec2(0.75, 0.28)), ID_TORUS));
    // thin poles, repeated along x every 1.2 units in -4.2..4.2 (domain repetition, clamped)
    vec3 pp = p - vec3(0.0, 0.0, -4.5);
    pp.x -= 1.2 * clamp(floor(pp.x / 1.2 + 0.5), -3.0, 3.0);
    r = opNearest(r, vec2(sdPole(pp, 3.0, 0.045), ID_POLE));
    return r;
}

#endif
