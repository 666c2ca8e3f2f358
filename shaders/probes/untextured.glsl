// The scene with no texturing at all: the same trace, footprint and lighting as every technique,
// a constant albedo, zero fetches. Its GPU time is the floor the texturing cost sits on.
#include "../lib/scene/footprint.glsl"
#include "../lib/debug/scene-color.glsl"

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    SceneHit h = sceneTrace(fragCoord);
    Footprint f = sceneFootprint(h, fragCoord);
    // keep the footprint live so the untextured cost includes computing it, as the techniques do
    vec3 albedo = vec3(0.55) + 0.0 * (f.dpdx + f.dpdy);
    fragColor = sceneColor(h, albedo);
}
