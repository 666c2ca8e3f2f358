// Probe (not a technique): the six axis-aligned face directions drawn without the scene, so every
// one of them is tested (the scene has no -y face: the box stands on the ground). Six columns, one
// per face normal +x, -x, +y, -y, +z, -z; three bands of rows over the same face points: the bottom
// band sampleTriplanarNormal, the middle one sampleBiplanarNormal, the top one plain planar normal
// mapping of that face written out in the face's frame (as probes/planar-normal-reference.glsl; for
// UDN its own planar form (t.x, t.y, 1)). Each face point is a world position on the face, one
// cell height = 2 world units before u_scale, footprint one pixel. Output: view=normals colours.
// Cost: 3 + 2 + 1 fetches of iChannel1 (the normal map).
#include "../lib/sample/triplanar-normal.glsl"
#include "../lib/sample/biplanar-normal.glsl"

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 cell = iResolution.xy / vec2(6.0, 3.0);
    int face = min(int(fragCoord.x / cell.x), 5);
    int band = min(int(fragCoord.y / cell.y), 2);
    int a = face / 2, u = (a + 1) % 3, v = (a + 2) % 3;
    float s = face % 2 == 0 ? 1.0 : -1.0;
    vec2 q = (fragCoord - cell * vec2(face, band)) / cell.y * 2.0;
    vec3 n = vec3(0.0), p = vec3(0.0), dx = vec3(0.0), dy = vec3(0.0);
    n[a] = s;
    p[a] = 0.5 * s;
    p[u] = q.x;
    p[v] = q.y;
    dx[u] = 2.0 / cell.y;
    dy[v] = 2.0 / cell.y;
    p *= u_scale;
    dx *= u_scale;
    dy *= u_scale;
    vec3 r;
    if (band == 0) r = sampleTriplanarNormal(iChannel1, p, n, dx, dy, u_k, u_normals);
    else if (band == 1) r = sampleBiplanarNormal(iChannel1, p, n, dx, dy, u_k, u_normals);
    else {
        // the plane of axis a projects (p[u], p[v]); its frame (u, v, a) is right-handed
        vec3 t = fetchGrad(iChannel1, vec2(p[u], p[v]), vec2(dx[u], dx[v]), vec2(dy[u], dy[v])).xyz * 2.0 - 1.0;
        if (u_normals == NORMALS_UDN) t.z = 1.0;
        r[u] = t.x;
        r[v] = t.y;
        r[a] = s * t.z;
        r = normalize(r);
    }
    fragColor = vec4(r * 0.5 + 0.5, 1.0);
}
