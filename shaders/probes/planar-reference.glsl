// Probe (not a technique): the one-fetch reference for biplanar mapping on axis-aligned faces. A
// single planar textureGrad fetch of the plane the normal points along, with triplanar's and
// biplanar's coordinates (x -> yz, y -> zx, z -> xy) and the same footprint, lit the same way.
// Where the normal is axis-aligned, biplanar's median weight is exactly 0 and the two must agree.
// Cost: 1 fetch.
#include "../lib/scene/footprint.glsl"
#include "../lib/sample/fetch.glsl"
#include "../lib/debug/scene-color.glsl"

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    SceneHit h = sceneTrace(fragCoord);
    Footprint f = sceneFootprint(h, fragCoord);
    vec3 p = h.pos * u_scale, dx = f.dpdx * u_scale, dy = f.dpdy * u_scale;
    vec3 a = abs(h.nor);
    vec4 c = a.x > a.y && a.x > a.z ? fetchGrad(iChannel0, p.yz, dx.yz, dy.yz)
           : a.y > a.z              ? fetchGrad(iChannel0, p.zx, dx.zx, dy.zx)
                                    : fetchGrad(iChannel0, p.xy, dx.xy, dy.xy);
    fragColor = sceneColor(h, c.rgb);
}
