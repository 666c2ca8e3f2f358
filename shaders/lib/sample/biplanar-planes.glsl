// sampleBiplanarPlanes: which two axis planes biplanar mapping projects on (the major and the median
// axis of the normal) and their blend weights. Shared by sampleBiplanar (textureGrad) and
// sampleBiplanarTexture (texture()), so the two differ only in the lookup.
// Source: Inigo Quilez, https://iquilezles.org/articles/biplanar (Shadertoy ws3Bzf)
//   BiplanarPlanes sampleBiplanarPlanes(vec3 n, float k)
//   "n" surface normal (any length > 0), "k" blend sharpness (1 = soft, 128 = hard)
// Returns ma, me: the major and median axis as rotations x->(0,1,2), y->(1,2,0), z->(2,0,1), so a
// plane's coordinates are (p[ma.y], p[ma.z]); w: their weights, w.x + w.y == 1, always finite.
// Cost: no fetches.
#ifndef SAMPLE_BIPLANAR_PLANES
#define SAMPLE_BIPLANAR_PLANES

struct BiplanarPlanes { ivec3 ma, me; vec2 w; };

BiplanarPlanes sampleBiplanarPlanes(vec3 n, float k) {
    n = abs(n);
    BiplanarPlanes b;
    // major and minor axis; ties go to the later axis for ma and the earlier one for mi, so the two
    // differ even at the exact cube diagonal (with strict < for both, ma == mi there and the
    // median 3 - ma - mi indexes out of range)
    b.ma = (n.x > n.y && n.x > n.z) ? ivec3(0, 1, 2) : (n.y > n.z) ? ivec3(1, 2, 0) : ivec3(2, 0, 1);
    ivec3 mi = (n.x <= n.y && n.x <= n.z) ? ivec3(0, 1, 2) : (n.y <= n.z) ? ivec3(1, 2, 0) : ivec3(2, 0, 1);
    b.me = clamp(ivec3(3) - mi - b.ma, 0, 2); // clamp: only a NaN normal gets here with ma == mi

    // remap: 0.5773 = 1/sqrt(3) is the smallest a major component can be and the largest a median one
    // can be where median and minor swap, so the median weight is 0 exactly at that swap and the
    // axis switch is continuous; an axis-aligned normal gives (1, 0)
    vec2 w = clamp((vec2(n[b.ma.x], n[b.me.x]) - 0.5773) / (1.0 - 0.5773), 0.0, 1.0);

    // shape with pow(w, k/8) and normalise, written as pow(w.y/w.x, k/8): the same ratio, but the
    // major weight stays exactly 1. The naive pow(w, k/8) / (w.x + w.y) is 0/0 = NaN at the cube
    // diagonal, where w ~ 1.2e-4 and pow() underflows in fp32 for k > ~77. Guarded division:
    // w.x == 0 (a normal a hair short of unit length) leaves r = 0, i.e. the major projection only.
    float r = pow(w.y / max(w.x, 1e-6), k / 8.0); // w.y <= w.x, so r is in 0..1
    b.w = vec2(1.0, r) / (1.0 + r);
    return b;
}

#endif
