// rayTangentFootprint: how far the hit point moves when the ray moves to the neighbouring pixel,
// found by intersecting the neighbour ray with the tangent plane at the hit.
// Source: Inigo Quilez, https://iquilezles.org/articles/filteringrm (ray differentials)
//   vec3 rayTangentFootprint(vec3 pos, vec3 nor, vec3 ron, vec3 rdn)
//   "pos" hit point, "nor" unit normal there, "ron"/"rdn" origin and direction of the neighbour ray
// General form (valid for per-pixel origins, i.e. orthographic cameras too):
//   dpos = ron + rdn * dot(pos - ron, nor) / dot(rdn, nor) - pos
// For a shared origin this is the article's t * (rdn * dot(rd,nor)/dot(rdn,nor) - rd).
#ifndef RAY_TANGENT_FOOTPRINT
#define RAY_TANGENT_FOOTPRINT

vec3 rayTangentFootprint(vec3 pos, vec3 nor, vec3 ron, vec3 rdn) {
    float den = dot(rdn, nor);
    // grazing neighbour ray: keep the sign, bound the magnitude so the footprint stays finite
    // (it then just selects the coarsest mip, which is what a grazing footprint should do)
    den = sign(den + 1e-30) * max(abs(den), 1e-4);
    vec3 d = ron + rdn * (dot(pos - ron, nor) / den) - pos;
    float len = length(d);
    return len > 1e3 ? d * (1e3 / len) : d;
}

#endif
