import { describe, expect, it } from 'vitest';
// @ts-expect-error: plain ES module of the GPU report script, no type declarations
import { reachedGpu, renderChromium } from '../scripts/gpu/chromium-section.mjs';

const fail = {
  try: 'gl-egl',
  renderer: 'no lab after 12 s; webgl2=false; page: ',
  gpu: { featureStatus: { webgl: 'disabled_off' }, aux: { glImplementationParts: '(gl=disabled,angle=none)' } },
  errors: ['Initialization of all (0) EGL display types failed.', 'GLDisplayEGL::Initialize failed.', 'Exiting GPU process | due to errors', 'a fourth'],
};
const ok = { try: 'vulkan', renderer: 'ANGLE (NVIDIA, Vulkan 1.3 (NVIDIA H100 80GB HBM3), NVIDIA)', gpu: { featureStatus: { webgl: 'enabled' }, aux: {} }, errors: [] };
const timing = (m: number) => ({ medianMs: m, minMs: m - 0.1, maxMs: m + 0.1 });
const measure = {
  try: 'vulkan',
  size: '1920x1080',
  value: {
    renderer: ok.renderer,
    m: { method: 'timer-query', untextured: timing(3.2), rows: [{ technique: 'triplanar', fetches: { mean: 3 }, gpu: timing(5.5), vsUntextured: 5.5 / 3.2 }] },
  },
};
const harness = [{ width: 1920, height: 1080, rows: { untextured: { medianMs: 3.0 }, triplanar: { medianMs: 5.0 } } }];
const bench = {
  try: 'vulkan',
  value: {
    size: '480x270',
    firstFrameMs: [900, 300, 310],
    compile: [
      { technique: 'triplanar', switchMs: 40, rawMs: 20, frames: 3 },
      { technique: 'triplanar', switchMs: 10, rawMs: 22, frames: 1 },
    ],
    edit: { edits: [{ ms: 30, swapped: true }, { ms: 34, swapped: true }] },
    frameStats: { frames: 100, medianMs: 0.2, p95Ms: 0.4, isolated: false },
    compilePaths: {
      rafIntervalMs: [16.7, 16.6, 16.7],
      rows: [
        { technique: 'triplanar', mode: 'sync', ms: 11, linkedMs: 9, polls: 0, parallel: true },
        { technique: 'triplanar', mode: 'sync', ms: 13, linkedMs: 11, polls: 0, parallel: true },
        { technique: 'triplanar', mode: 'raf', ms: 60, linkedMs: 58, polls: 3, parallel: true },
        { technique: 'triplanar', mode: 'spin', ms: 20, linkedMs: 18, polls: 40, parallel: true },
        { technique: 'triplanar', mode: 'spin', ms: -1, linkedMs: 1, polls: 1, parallel: true },
      ],
    },
    profiles: {
      'switch-gui0': { ms: 120, sampledMs: 125, inclusive: [['(root) :0', 125], ['(anonymous) :1', 121], ['readPixels :0', 100], ['setTechnique index.js:8038', 15]], self: [['readPixels :0', 100], ['(program) :0', 5]] },
      'edit-gui0': { ms: { edits: [{ ms: 118, swapped: true }], errors: 0 }, sampledMs: 130, inclusive: [], self: [] },
    },
  },
};

describe('Chromium attempt in the GPU section', () => {
  it('counts only an NVIDIA renderer that is not a software one as reaching the GPU', () => {
    expect(reachedGpu(ok.renderer)).toBe(true);
    expect(reachedGpu('ANGLE (Google, Vulkan 1.3.0 (SwiftShader Device (Subzero)), SwiftShader driver)')).toBe(false);
    expect(reachedGpu('failed: no answer in 60 s')).toBe(false);
    expect(reachedGpu(undefined)).toBe(false);
  });
  it('lists per flag set the renderer, WebGL status and at most three GPU errors, pipes escaped', () => {
    const md = renderChromium([fail], [], null, 'vulkan instance extensions: VK_KHR_surface').join('\n');
    expect(md).toContain('**No flag set reached the GPU**');
    expect(md).toContain('| gl-egl | `no lab after 12 s; webgl2=false; page:` | webgl disabled_off, (gl=disabled,angle=none) |');
    expect(md).toContain('`Exiting GPU process / due to errors`');
    expect(md).not.toContain('a fourth');
    expect(md).toContain('VK_KHR_surface');
    expect(renderChromium([], [], null)).toEqual([]);
  });
  it('puts lab.measure() beside the harness on the same card, with the ratio, and the responsiveness figures', () => {
    const md = renderChromium([fail, ok], [measure], bench, '', harness).join('\n');
    expect(md).toContain('The flag set **vulkan** reached the GPU.');
    expect(md).toContain('| untextured | 0 | 3.00 | 3.20 (3.10–3.30) | 1.07× | 1.00× |');
    expect(md).toContain('| triplanar | 3.00 | 5.00 | 5.50 (5.40–5.60) | 1.10× | 1.72× |');
    expect(md).toMatch(/first complete frame.*median 310\.00 ms \(first, cold 900\.00 ms; n=3\)/);
    expect(md).toContain('| triplanar* | 40.00 | 10.00 | 21.00 | 1.90× | 3 |');
    expect(md).toContain('*: the page opened on triplanar, so its first visit compiles nothing.');
    expect(md).toContain('KHR_parallel_shader_compile offered; animation frame every 16.70 ms');
    expect(md).toContain('| triplanar | in place | 12.00 | 10.00 | 0 |');
    expect(md).toContain('| triplanar | parallel, polled per animation frame | 60.00 | 58.00 | 3 |');
    expect(md).toContain('| triplanar | parallel, polled from a message loop | 20.00 | 18.00 | 40 |'); // a failed link (-1) is left out
    expect(md).toContain('whole ticks');
    expect(md).toContain('- first visit of tiling-hex (`lab.set`, then a readPixels), gui=0: **120.00 ms**, 125.00 ms sampled. Inclusive: `readPixels :0` 100.00, `setTechnique index.js:8038` 15.00. Self: `readPixels :0` 100.00.');
    expect(md).toContain('- an edit of triplanar.glsl (`lab.edit`, then a readPixels), gui=0: **118.00 ms**');
    expect(renderChromium([ok], [], { value: { firstFrameMs: { error: 'Broken pipe' }, frameStats: { error: 'Broken pipe' }, profiles: { error: 'no answer in 60 s' } } }, '', harness).join('\n')).toMatch(/first complete frame: not measured \(Broken pipe\)[\s\S]*app JS per frame: not measured[\s\S]*CPU profiles of the page: not taken \(`no answer in 60 s`\)/);
    expect(md).not.toContain('(root)');
    expect(md).toMatch(/lab\.edit.*median 32\.00 ms \(n=2, all swapped: true\)/);
    expect(md).toMatch(/app JS per frame outside the draw: median 0\.200 ms, p95 0\.400 ms over 100 frames/);
  });
  it('says why a measurement is missing instead of dropping it', () => {
    const md = renderChromium([ok], [{ try: 'vulkan', size: '3840x2160', value: { error: 'no answer in 400 s' } }], { value: { error: 'chrome closed the pipe' } }, '', harness).join('\n');
    expect(md).toContain('vulkan at 3840x2160: no measurement');
    expect(md).toContain('Responsiveness: not measured (`chrome closed the pipe`)');
  });
});
