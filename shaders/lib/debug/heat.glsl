// heatColor: piecewise-linear colour ramp over the HEAT_STOPS the app's prelude defines (the same
// table draws the page's legend, so the two cannot disagree).
//   vec3 heatColor(float x)   x in 0..1, clamped
#ifndef DEBUG_HEAT
#define DEBUG_HEAT

vec3 heatColor(float x) {
    float s = clamp(x, 0.0, 1.0) * float(HEAT_STOPS.length() - 1);
    int i = min(int(s), HEAT_STOPS.length() - 2);
    return mix(HEAT_STOPS[i], HEAT_STOPS[i + 1], s - float(i));
}

#endif
