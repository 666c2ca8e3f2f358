// debugNonFinite: true if any component is NaN or +-Inf, tested on the bits (exponent all ones), so
// a compiler that assumes finite math cannot fold the test away the way it may fold isnan().
//   bool debugNonFinite(vec4 v)
// Cost: no fetches.
#ifndef DEBUG_NON_FINITE
#define DEBUG_NON_FINITE

bool debugNonFinite(vec4 v) {
    uvec4 e = floatBitsToUint(v) & 0x7f800000u; // the 8 exponent bits of each component
    return any(equal(e, uvec4(0x7f800000u)));
}

#endif
