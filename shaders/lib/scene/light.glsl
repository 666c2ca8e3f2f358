// sceneLight: simple outdoor lighting of a textured albedo: sun with soft shadows, sky ambient,
// distance fog into the sky colour. sceneSky: the sky gradient.
//   vec3 sceneSky(vec3 rd)
//   vec3 sceneLight(vec3 albedo, SceneHit h)     albedo in display (sRGB-ish) space, result linear
//   vec3 sceneLightNormal(vec3 albedo, SceneHit h, vec3 nor, vec3 sun)   the same with a shading
//        normal (a normal map's) and a given light direction; sceneLight is it with h.nor and the sun
// Helpers used only here: sceneSunDir (the drifting sun direction), sceneShadow (soft shadow ray).
// Soft shadows after Inigo Quilez, https://iquilezles.org/articles/rmshadows
#ifndef SCENE_LIGHT
#define SCENE_LIGHT
#include "trace.glsl"

vec3 sceneSunDir() {
    float a = 0.9 + 0.05 * iTime; // the sun drifts slowly, so time visibly matters
    return normalize(vec3(cos(a), 0.9, sin(a)));
}

vec3 sceneSky(vec3 rd) {
    float y = max(rd.y, 0.0);
    return mix(vec3(0.62, 0.70, 0.80), vec3(0.25, 0.42, 0.70), sqrt(y));
}

float sceneShadow(vec3 ro, vec3 rd) {
    vec2 slab = sceneSlab(ro, rd);
    // every step has t < slab.y: outside the objects' box grown by a tenth of that, 10 d / t > 1
    // and leaves res at 1, so the march ends there with the same result (none if it misses)
    vec2 box = sceneBox(ro, rd, 0.1 * slab.y + 0.01);
    float res = 1.0, t = max(slab.x, 0.02), tEnd = box.x <= box.y ? min(slab.y, box.y) : 0.0;
    for (int i = 0; i < 32 && t < tEnd; i++) {
        float d = sceneObjects(ro + rd * t).x;
        res = min(res, 10.0 * d / t);
        if (res < 0.01) break;
        t += clamp(d, 0.03, 0.5);
    }
    return clamp(res, 0.0, 1.0);
}

vec3 sceneLightNormal(vec3 albedo, SceneHit h, vec3 nor, vec3 sun) {
    vec3 alb = pow(albedo, vec3(2.2)); // texture colours are display-encoded
    float dif = clamp(dot(nor, sun), 0.0, 1.0);
    // the shadow ray leaves along the geometric normal: a mapped normal must not lift it off
    if (dif > 0.0) dif *= sceneShadow(h.pos + h.nor * 0.002, sun);
    float amb = 0.55 + 0.45 * nor.y;
    vec3 col = alb * (vec3(1.0, 0.93, 0.82) * 2.2 * dif + vec3(0.30, 0.38, 0.50) * amb);
    float fog = 1.0 - exp(-0.00012 * h.t * h.t);
    return mix(col, pow(sceneSky(h.rd), vec3(2.2)), fog);
}

vec3 sceneLight(vec3 albedo, SceneHit h) {
    return sceneLightNormal(albedo, h, h.nor, sceneSunDir());
}

#endif
