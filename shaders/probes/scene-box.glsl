// Probe (not a technique; the tests render it through lab.probe): the objects' bounding box of
// scene/trace.glsl holds every object. The image is 6 x 3 cells: a face of the box (-x, +x, -y,
// +y, -z, +z) across, a margin m (0.002, 0.05, the trace's SCENE_HIT_MARGIN = 0.17) up; each pixel
// is a point on the plane m outside its face, over the face grown by m on each side, so its
// distance to the box is m or more. r = 255 where sceneObjects there is at least m (what the
// marches' early end needs), g = the distance beyond m in hundredths of a unit (0..255), b = the
// cell's margin index (0..2).
#include "../lib/scene/trace.glsl"

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 cell = fragCoord / iResolution.xy * vec2(6.0, 3.0);
    int face = int(cell.x), level = int(cell.y);
    vec2 st = fract(cell);
    float m = level == 0 ? 0.002 : level == 1 ? 0.05 : SCENE_HIT_MARGIN;
    int axis = face / 2;
    vec3 lo = SCENE_BOX_MIN - m, hi = SCENE_BOX_MAX + m;
    // the face's two in-plane axes span the grown box; the third sits on the grown face
    vec3 p;
    if (axis == 0) p = vec3(face == 0 ? lo.x : hi.x, mix(lo.y, hi.y, st.x), mix(lo.z, hi.z, st.y));
    else if (axis == 1) p = vec3(mix(lo.x, hi.x, st.x), face == 2 ? lo.y : hi.y, mix(lo.z, hi.z, st.y));
    else p = vec3(mix(lo.x, hi.x, st.x), mix(lo.y, hi.y, st.y), face == 4 ? lo.z : hi.z);
    float d = sceneObjects(p).x;
    fragColor = vec4(d >= m * (1.0 - 1e-4) ? 1.0 : 0.0, clamp((d - m) * 100.0, 0.0, 255.0) / 255.0, float(level) / 255.0, 1.0);
}
