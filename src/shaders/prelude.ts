// The app-owned prelude (Shadertoy's header plus the technique's parameter uniforms and choice
// defines) and the main() that calls mainImage. Pure string code.
import { type Param, choiceCode, choiceDefine, domainOf, isUniform, uniformName } from '../params';

/** Shadertoy's own header, exactly as the site puts it before the user's code. */
export const SHADERTOY_HEADER = `#version 300 es
precision highp float; precision highp int; precision mediump sampler3D;
#define HW_PERFORMANCE 1
uniform vec3  iResolution;
uniform float iTime;
uniform float iTimeDelta;
uniform float iFrameRate;
uniform int   iFrame;
uniform float iChannelTime[4];
uniform vec3  iChannelResolution[4];
uniform vec4  iMouse;
uniform vec4  iDate;
uniform float iSampleRate;
uniform sampler2D iChannel0;
uniform sampler2D iChannel1;
uniform sampler2D iChannel2;
uniform sampler2D iChannel3;`;

/** Colour stops of the fetch heatmap: the shader's ramp and the page's legend share them. */
export const HEAT_STOPS: readonly (readonly [number, number, number])[] = [
  [0.05, 0.05, 0.3],
  [0.1, 0.45, 0.95],
  [0.1, 0.85, 0.35],
  [0.98, 0.85, 0.1],
  [0.95, 0.15, 0.1],
];
/** Fetch count at the hot end of the heatmap: 10 keeps 1, 2, 3 and 4 fetches apart and 9 near the top. */
export const HEAT_MAX = 10;

const vec3 = (c: readonly number[]): string => `vec3(${c.map((v) => v.toFixed(3)).join(', ')})`;

/** Lines that declare the technique's parameters: defines for every choice option, then uniforms. */
export function paramDeclarations(params: readonly Param[]): string[] {
  const lines: string[] = [];
  for (const p of params) {
    if (!isUniform(p)) continue;
    if (p.kind === 'choice') {
      for (const o of domainOf(p)) lines.push(`#define ${choiceDefine(p, o)} ${choiceCode(p, o)}`);
      lines.push(`uniform int ${uniformName(p)};`);
    } else {
      lines.push(`uniform float ${uniformName(p)};`);
    }
  }
  return lines;
}

/** The app's own additions: debug read-out switch and the heatmap table. */
export function appDeclarations(): string[] {
  return [
    'uniform int u_probe; // 0 = normal image, 1 = exact fetch-count read-out for lab.fetches()',
    'uniform float u_footprint; // the mode: 1 = normal, 1/N = reference (MAIN_REFERENCE lays out its grid from it), 0 = brute force (finest level)',
    'vec2 g_footprint = vec2(1.0); // what scales every fetch\'s gradients along screen x and y: 1 normally; a reference ray\'s share of the pixel (MAIN_REFERENCE sets it)',
    `#define HEAT_MAX ${HEAT_MAX.toFixed(1)}`,
    `const vec3 HEAT_STOPS[${HEAT_STOPS.length}] = vec3[${HEAT_STOPS.length}](${HEAT_STOPS.map(vec3).join(', ')});`,
  ];
}

/**
 * Compiles the debug read-outs into a program (the fetch counter, the blend weights, the cells and
 * index colours: shaders/lib/common/globals.glsl). Only the views and probes that read them get it.
 */
export const INSTRUMENT_DEFINE = '#define LAB_INSTRUMENT 1';

/** The views that show what the instrumentation records; shaded and mip need none of it. */
export const INSTRUMENTED_VIEWS: readonly string[] = ['fetches', 'weights', 'cells', 'index'];
export const viewNeedsInstrument = (view: unknown): boolean => INSTRUMENTED_VIEWS.includes(String(view));

/**
 * Defined in the reference variant only: library code whose normal path is deliberately imperfect
 * (implicit texture() derivatives, hardware dFdx footprints) takes its correct path there, so the
 * ground truth is the same mapping, blend and shading, filtered right.
 */
export const REFERENCE_DEFINE = '#define LAB_REFERENCE 1';

/**
 * The reference's pilot read-out: the scene's footprint (shaders/lib/scene/footprint.glsl) records
 * how much longer a pixel's step along screen x is than along y on the surface, |dp/dx| / |dp/dy|;
 * 0 where no footprint was taken (the sky, a shader without the scene library). And the switch that
 * makes a reference read the texels of blend terms of weight 0 too (the same image, for timing it).
 */
export const REFERENCE_GLOBALS = [
  'float g_refAniso = 0.0;',
  'uniform bool u_refEveryFetch; // lab.reference({ everyFetch: true }): a blend term of weight 0 reads its texel too (fetchGradWeighted in lib/sample/fetch.glsl)',
].join('\n');

/**
 * `plain`: Shadertoy's header alone, for imported shaders that must see exactly what the site gives.
 * `instrument`: the debug read-outs compiled in (INSTRUMENT_DEFINE). `reference`: the ground-truth
 * variant (REFERENCE_DEFINE); it is instrumented only when its view reads the instrumentation, like
 * any other program.
 */
export function buildPrelude(params: readonly Param[], plain = false, instrument = false, reference = false): string {
  const app = plain ? [] : [...appDeclarations(), ...(instrument ? [INSTRUMENT_DEFINE] : []), ...(reference ? [REFERENCE_DEFINE, REFERENCE_GLOBALS] : [])];
  return [SHADERTOY_HEADER, ...app, ...paramDeclarations(params), ''].join('\n');
}

/**
 * Where this draw's pixels sit in the whole image: (0, 0) on the canvas; a tile of a large
 * screenshot is drawn with its own corner here and iResolution of the whole image, so its pixels
 * get the fragCoord they have in the untiled image and tiles join without a seam.
 */
const TILE_OFFSET = 'uniform vec2 u_tileOffset;';

/** Shadertoy's Image-pass main(): alpha forced to 1. */
export const MAIN = `
${TILE_OFFSET}
out vec4 shadertoy_out_color;
void main() {
    vec4 color = vec4(0.0, 0.0, 0.0, 1.0);
    mainImage(color, gl_FragCoord.xy + u_tileOffset);
    shadertoy_out_color = vec4(color.rgb, 1.0);
}
`;

/**
 * main() of the ground-truth reference: the average of about N x N stratified sub-pixel rays
 * (u_refN), each a full mainImage call. The app sets u_footprint = 1/N: each ray filters the texture
 * over its own share of the pixel (the pixel's derivatives divided by the grid, anisotropic
 * sampler), so the shares tile the pixel's footprint; or 0 (quality=brute): every fetch at the
 * finest level, which converges only as fast as N x N point samples of a minified texture do.
 * The grid (reference only, lab techniques): N*a columns by N/a rows, a a power of two up to
 * u_refAspect either way, chosen per 2x2 quad from one pilot ray through the quad's centre so
 * that a share is about as long as it is wide on the surface (a = sqrt(|dp/dx| / |dp/dy|)). At the
 * horizon a pixel's footprint is tens of times longer than wide: an N x N share is as thin, beyond
 * the sampler's 16x anisotropy (which then blurs across it) and costs 16 taps a fetch; the grid
 * that cuts it along its length makes it filter right and cheaper, for the same rays.
 */
export const MAIN_REFERENCE = `
${TILE_OFFSET}
uniform int u_refN;
uniform bool u_refMasked; // a refinement pass: only the pixels set in u_refMask are drawn again
uniform bool u_refLinear; // reflight=linear: the rays' mean in linear light (decoded with pow 2.2, encoded again)
uniform sampler2D u_refMask;
uniform int u_refAspect; // the grid's largest aspect, a power of two (1 = always N x N)
out vec4 shadertoy_out_color;
// every ray counts its own fetches (common/globals.glsl): the debug views show one ray's count, and
// the reference of view=fetches the mean heat of its rays, not a count summed over them
#ifdef COMMON_GLOBALS
#define REF_RAY_START() g_fetches = 0; g_tableFetches = 0
#else
#define REF_RAY_START()
#endif
#ifdef LAB_REFERENCE
// log2 of the grid's aspect a (columns N*a, rows N/a) for a pilot's |dp/dx| / |dp/dy| = r:
// a = sqrt(r) to the nearest power of two, within u_refAspect and N either way; 0 without a footprint
int refGridAspect(float r, int n) {
    if (!(r > 0.0) || u_refAspect <= 1) return 0;
    int k = int(floor(log2(float(min(u_refAspect, n))) + 1e-3)); // a <= N: at least one row or column
    return clamp(int(floor(0.5 * log2(r) + 0.5)), -k, k);
}
// the grid of about N x N rays for aspect 2^k: the short side N / |a| rounded, the long side what
// keeps N x N (for N a power of two exactly N*a by N/a)
ivec2 refGrid(int n, int k) {
    float a = exp2(float(abs(k))), nn = float(n * n);
    int s = max(1, int(floor(float(n) / a + 0.5)));
    int l = max(1, int(floor(nn / float(s) + 0.5)));
    return k >= 0 ? ivec2(l, s) : ivec2(s, l);
}
#endif
void main() {
    // a refinement pass draws only the masked pixels: a 2x2 quad with none runs no ray (the loop
    // bound, not only the discard: a SIMD GPU, or SwiftShader, runs straight code for a group of
    // pixels whether or not they were discarded), one with any runs them in all four pixels, so the
    // implicit derivatives (dFdx) stay those of neighbouring rays, and the others are discarded
    bool skip = false;
    int rays = u_refN;
    if (u_refMasked) {
        ivec2 p = ivec2(gl_FragCoord.xy), q = p & ~1;
        skip = texelFetch(u_refMask, p, 0).r < 0.5;
        float any = texelFetch(u_refMask, q, 0).r + texelFetch(u_refMask, q + ivec2(1, 0), 0).r
                  + texelFetch(u_refMask, q + ivec2(0, 1), 0).r + texelFetch(u_refMask, q + ivec2(1, 1), 0).r;
        if (any < 0.5) rays = 0;
    }
    ivec2 grid = ivec2(u_refN);
#ifdef LAB_REFERENCE
    g_footprint = vec2(u_footprint);
    if (u_footprint > 0.0 && u_refAspect > 1 && rays > 0) {
        // the pilot: the same for the quad's four pixels, so they run the same grid (derivatives).
        // The quad is the image's (u_tileOffset added): the GPU's only while every tile and crop
        // starts on an even pixel, as the app draws them (evenRect in src/app/quad-align.ts)
        vec4 pilot = vec4(0.0, 0.0, 0.0, 1.0);
        g_refAniso = 0.0;
        REF_RAY_START();
        mainImage(pilot, floor((gl_FragCoord.xy + u_tileOffset) * 0.5) * 2.0 + 1.0);
        grid = refGrid(u_refN, refGridAspect(g_refAniso, u_refN));
        g_footprint = 1.0 / vec2(grid);
    }
#endif
    ivec2 loop = rays > 0 ? grid : ivec2(0);
    vec3 acc = vec3(0.0);
    for (int j = 0; j < loop.y; j++)
    for (int i = 0; i < loop.x; i++) {
        vec4 color = vec4(0.0, 0.0, 0.0, 1.0);
        REF_RAY_START();
        mainImage(color, gl_FragCoord.xy + u_tileOffset + (vec2(i, j) + 0.5) / vec2(grid) - 0.5);
        acc += u_refLinear ? pow(clamp(color.rgb, 0.0, 1.0), vec3(2.2)) : color.rgb;
    }
    if (skip) discard;
    vec3 mean = acc / float(grid.x * grid.y);
    shadertoy_out_color = vec4(u_refLinear ? pow(mean, vec3(1.0 / 2.2)) : mean, 1.0);
}
`;

/** Full-screen triangle without attributes. */
export const VERTEX_SHADER = `#version 300 es
void main() {
    vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
`;
