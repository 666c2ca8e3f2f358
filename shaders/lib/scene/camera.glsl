// sceneCamera: the ray through a pixel, for the orbit camera, the orthographic top view or the
// seam close-up.
//   void sceneCamera(vec2 fragCoord, out vec3 ro, out vec3 rd)
//   "fragCoord" pixel position (any sub-pixel offset allowed: the analytic ray differentials call
//   it for fragCoord + (1,0) and + (0,1))
// Uses u_camera (orbit | top | seam), u_yaw and u_pitch in degrees, u_dist (orbit distance, or the
// top view's height in world units). seam is a fixed preset like top: the sphere seen near the
// cube diagonal (1,1,1), where the axis-switch lines of tri/biplanar mapping meet in a "Y".
#ifndef SCENE_CAMERA
#define SCENE_CAMERA

const vec3  CAM_TARGET = vec3(0.0, 0.8, 0.0);
const vec3  TOP_CENTER = vec3(0.0, 0.0, 24.0); // away from the objects: the top view sees only ground
const float CAM_FOCAL  = 1.8;                  // focal length in half-heights: ~58 degrees vertical fov
const vec3  SEAM_TARGET = vec3(-2.4, 1.0, 0.4); // the sphere's centre (scene/sdf.glsl)
// a little off the exact diagonal (1,1,1): seen exactly along it, the x = z arm of the "Y" runs down
// the screen's centre column, a 2x2-quad boundary, and no quad straddles it
const vec3  SEAM_EYE    = SEAM_TARGET + 2.6 * normalize(vec3(1.0, 1.0, 0.8));

void sceneCamera(vec2 fragCoord, out vec3 ro, out vec3 rd) {
    vec2 p = (2.0 * fragCoord - iResolution.xy) / iResolution.y;
    if (u_camera == CAMERA_TOP) {
        // orthographic, straight down; screen up is world -z, one pixel is u_dist/iResolution.y
        ro = TOP_CENTER + vec3(p.x, 0.0, -p.y) * (0.5 * u_dist) + vec3(0.0, 50.0, 0.0);
        rd = vec3(0.0, -1.0, 0.0);
        return;
    }
    float yaw = radians(u_yaw), pitch = radians(u_pitch);
#ifdef LAB_MOUSE_ORBIT
    // only in a Shadertoy export, where the app cannot drive the camera: the mouse orbits around
    // the exported view (centre of the screen = that view; iMouse all zero changes nothing)
    if (iMouse.x > 0.0 || iMouse.y > 0.0) {
        yaw += radians(360.0) * (0.5 - iMouse.x / iResolution.x);
        pitch = clamp(pitch + radians(90.0) * (iMouse.y / iResolution.y - 0.5), radians(2.0), radians(89.0));
    }
#endif
    vec3 ta = CAM_TARGET;
    ro = CAM_TARGET + u_dist * vec3(cos(pitch) * sin(yaw), sin(pitch), cos(pitch) * cos(yaw));
    if (u_camera == CAMERA_SEAM) { ta = SEAM_TARGET; ro = SEAM_EYE; }
    vec3 ww = normalize(ta - ro);
    vec3 uu = normalize(cross(ww, vec3(0.0, 1.0, 0.0)));
    vec3 vv = cross(uu, ww);
    rd = normalize(p.x * uu + p.y * vv + CAM_FOCAL * ww);
}

#endif
