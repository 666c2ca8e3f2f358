// Probe (not a technique): plain planar normal mapping of the dominant axis plane, written out
// directly in the face's frame rather than through sampleNormalBlend, as view=normals colours.
// Frame of the plane with axis a: u x v = a (x -> yz, y -> zx, z -> xy), so on the +a face the
// normal is t.x u + t.y v + t.z a, and on the -a face (mirrored texture, relief along -a)
// t.x u + t.y v - t.z a. With normals=udn the reference is UDN's own planar form (t.x, t.y, 1):
// UDN drops t.z by design, so only its projection and sign are checked against this.
// Compare only where the scene-axes probe marks the normal exactly aligned. Cost: 1 fetch.
#include "../lib/scene/footprint.glsl"
#include "../lib/sample/fetch.glsl"
#include "../lib/debug/scene-color.glsl"

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    SceneHit h = sceneTrace(fragCoord);
    Footprint f = sceneFootprint(h, fragCoord);
    vec3 p = h.pos * u_scale, dx = f.dpdx * u_scale, dy = f.dpdy * u_scale;
    vec3 a = abs(h.nor);
    vec3 t, n;
    if (a.x > a.y && a.x > a.z) {
        t = fetchGrad(iChannel1, p.yz, dx.yz, dy.yz).xyz * 2.0 - 1.0;
        if (u_normals == NORMALS_UDN) t.z = 1.0;
        n = vec3(sign(h.nor.x) * t.z, t.x, t.y);
    } else if (a.y > a.z) {
        t = fetchGrad(iChannel1, p.zx, dx.zx, dy.zx).xyz * 2.0 - 1.0;
        if (u_normals == NORMALS_UDN) t.z = 1.0;
        n = vec3(t.y, sign(h.nor.y) * t.z, t.x);
    } else {
        t = fetchGrad(iChannel1, p.xy, dx.xy, dy.xy).xyz * 2.0 - 1.0;
        if (u_normals == NORMALS_UDN) t.z = 1.0;
        n = vec3(t.x, t.y, sign(h.nor.z) * t.z);
    }
    fragColor = h.id == ID_SKY ? vec4(0.0, 0.0, 0.0, 1.0) : vec4(normalize(n) * 0.5 + 0.5, 1.0);
}
