// Probe (not a technique; the tests render it through lab.probe): what each pixel hit and which
// planes biplanar mapping projects it on, for the masks the tests measure in.
//   r = 3 * major + median axis (0..8) of sampleBiplanarPlanes, g = object id (ID_*),
//   b = 255 where the normal is axis-aligned (max |n| > 0.9999: the box's flat faces, the ground)
// Exact integers /255, so an RGBA8 read-back returns them unchanged.
#include "../lib/scene/trace.glsl"
#include "../lib/sample/biplanar-planes.glsl"

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    SceneHit h = sceneTrace(fragCoord);
    BiplanarPlanes b = sampleBiplanarPlanes(h.nor, u_k);
    vec3 a = abs(h.nor);
    bool aligned = h.id != ID_SKY && max(a.x, max(a.y, a.z)) > 0.9999;
    fragColor = vec4(float(3 * b.ma.x + b.me.x) / 255.0, h.id / 255.0, aligned ? 1.0 : 0.0, 1.0);
}
