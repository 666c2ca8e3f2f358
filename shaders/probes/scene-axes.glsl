// Probe (not a technique; the tests render it through lab.probe): what each pixel hit and which
// planes biplanar mapping projects it on, for the masks the tests measure in.
//   r = 3 * major + median axis (0..8) of sampleBiplanarPlanes, g = object id (ID_*),
//   b = 255 where the normal is exactly axis-aligned (max |n| > 0.999999: in-plane components below
//   0.0014, under a colour level of view=normals), 191 where it is aligned to 0.9999 (the box's flat
//   faces up to their rounded borders, the ground), 0 elsewhere
// Exact integers /255, so an RGBA8 read-back returns them unchanged.
#include "../lib/scene/trace.glsl"
#include "../lib/sample/biplanar-planes.glsl"

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    SceneHit h = sceneTrace(fragCoord);
    BiplanarPlanes b = sampleBiplanarPlanes(h.nor, u_k);
    vec3 a = abs(h.nor);
    float m = h.id == ID_SKY ? 0.0 : max(a.x, max(a.y, a.z));
    float aligned = m > 0.999999 ? 255.0 : m > 0.9999 ? 191.0 : 0.0;
    fragColor = vec4(float(3 * b.ma.x + b.me.x) / 255.0, h.id / 255.0, aligned / 255.0, 1.0);
}
