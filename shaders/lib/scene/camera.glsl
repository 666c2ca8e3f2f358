// sceneCamera: the ray through a pixel, for the orbit camera or the orthographic top view.
//   void sceneCamera(vec2 fragCoord, out vec3 ro, out vec3 rd)
//   "fragCoord" pixel position (any sub-pixel offset allowed: the analytic ray differentials call
//   it for fragCoord + (1,0) and + (0,1))
// Uses u_camera (orbit | top), u_yaw and u_pitch in degrees, u_dist (orbit distance, or the top
// view's height in world units).
#ifndef SCENE_CAMERA
#define SCENE_CAMERA

const vec3  CAM_TARGET = vec3(0.0, 0.8, 0.0);
const vec3  TOP_CENTER = vec3(0.0, 0.0, 24.0); // away from the objects: the top view sees only ground
const float CAM_FOCAL  = 1.8;                  // focal length in half-heights: ~58 degrees vertical fov

void sceneCamera(vec2 fragCoord, out vec3 ro, out vec3 rd) {
    vec2 p = (2.0 * fragCoord - iResolution.xy) / iResolution.y;
    if (u_camera == CAMERA_TOP) {
        // orthographic, straight down; screen up is world -z, one pixel is u_dist/iResolution.y
        ro = TOP_CENTER + vec3(p.x, 0.0, -p.y) * (0.5 * u_dist) + vec3(0.0, 50.0, 0.0);
        rd = vec3(0.0, -1.0, 0.0);
        return;
    }
    float yaw = radians(u_yaw), pitch = radians(u_pitch);
    ro = CAM_TARGET + u_dist * vec3(cos(pitch) * sin(yaw), sin(pitch), cos(pitch) * cos(yaw));
    vec3 ww = normalize(CAM_TARGET - ro);
    vec3 uu = normalize(cross(ww, vec3(0.0, 1.0, 0.0)));
    vec3 vv = cross(uu, ww);
    rd = normalize(p.x * uu + p.y * vv + CAM_FOCAL * ww);
}

#endif
