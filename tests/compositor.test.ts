// The compositor's decisions with every GL collaborator faked: what it draws where (canvas, offscreen
// target, scissor), which programs it pins, how the reference progresses over frames, and how B's
// compile errors are reported.
import { describe, expect, it } from 'vitest';
import { Compositor, type CompositorDeps, type CompositorScene, type Target } from '../src/app/compositor';
import { referenceProgress, referenceStripRows, refineThreshold } from '../src/app/reference';
import type { ProgramRun } from '../src/app/program-run';
import type { DrawCall } from '../src/gl/draw';
import type { ProgramInfo } from '../src/gl/program';
import { carryOver } from '../src/params';
import type { SourceError } from '../src/shaders/includes';
import { TECHNIQUES, type Technique } from '../src/techniques';

const tech = (slug: string): Technique => {
  const t = TECHNIQUES.find((x) => x.slug === slug);
  if (!t) throw new Error(slug);
  return t;
};
const A = tech('triplanar');
const B = tech('biplanar');
const info = (name: string): ProgramInfo => ({ program: name }) as unknown as ProgramInfo;

interface Drawn {
  program: string;
  view: unknown;
  target: string;
  scissor?: readonly number[];
  uniforms: Record<string, unknown>;
  mask?: unknown;
}

function setup(over: { params?: Record<string, unknown>; compileErrors?: Record<string, SourceError[]>; width?: number; height?: number } = {}) {
  const current = info('A');
  const drawn: Drawn[] = [];
  const pins = new Map<unknown, ProgramInfo[]>();
  const compiled: string[] = [];
  const diffs: unknown[][] = [];
  let targets = 0;
  /** Each offscreen target's pixels (RGBA8): what the refinement reads back and writes. */
  const images = new Map<string, Float32Array>();
  /** What each target was created with (the reference's are float). */
  const floats = new Map<string, boolean>();
  const masks: { texture: WebGLTexture; disposed: boolean }[] = [];
  const scene: CompositorScene = {
    tech: A,
    params: { ...carryOver(A.params, {}), ...over.params } as CompositorScene['params'],
    time: 1,
    width: over.width ?? 200,
    height: over.height ?? 100,
    channelGeneration: 0,
  };
  const programs: CompositorDeps['programs'] = {
    current: { info: current, slug: A.slug, code: 'A' },
    version: 1,
    compile: (t, _sources, opts = {}) => {
      const name = `${t.slug}${opts.reference ? ':ref' : ''}`;
      compiled.push(name);
      const errors = over.compileErrors?.[name];
      return errors ? { errors, code: name } : { info: info(name), errors: [], code: name };
    },
    pin: (owner, infos) => void pins.set(owner, [...infos]),
  };
  const name = (fb: unknown): string => (fb === null || fb === undefined ? 'canvas' : String((fb as { name: string }).name));
  const deps: CompositorDeps = {
    programs,
    sources: () => new Map(),
    scene: () => scene,
    drawCall: (overrides = {}, run?: ProgramRun): DrawCall => {
      const r = run ?? { info: current, tech: scene.tech, params: scene.params };
      return { info: r.info, uniforms: { ...overrides, view: r.params.view }, channels: [], width: scene.width, height: scene.height };
    },
    drawer: {
      draw: (call, target, scissor) =>
        void drawn.push({ program: String((call.info as unknown as { program: string }).program), view: call.uniforms.view, target: name(target), scissor, uniforms: call.uniforms, mask: call.mask }),
    },
    createTarget: (opts): Target => {
      const id = `target${targets++}`;
      floats.set(id, opts?.float === true);
      let size = '';
      images.set(id, new Float32Array(0));
      return {
        read: () => Uint8Array.from(images.get(id) ?? [], (v) => Math.round(v)),
        readLevels: () => (images.get(id) ?? new Float32Array(0)).slice(),
        writeLevels: (levels) => void images.set(id, levels.slice()),
        framebuffer: { name: id } as unknown as WebGLFramebuffer,
        texture: { name: `${id}.texture` } as unknown as WebGLTexture,
        ensure: (w, h) => {
          const fresh = size !== `${w}x${h}`;
          size = `${w}x${h}`;
          if (fresh) images.set(id, new Float32Array(w * h * 4));
          return fresh;
        },
        blitTo: (to) => void drawn.push({ program: 'blit', view: undefined, target: `${id}->${name(to)}`, uniforms: {} }),
        blitScaled: (w, h, to, out) => void drawn.push({ program: 'blit', view: undefined, target: `${id}->${name(to)}`, scissor: [0, 0, w, h], uniforms: { to: `${out.width}x${out.height}` } }),
      };
    },
    createDiff: () => ({ draw: (...args) => void diffs.push(args) }),
    createMask: (w, h, bytes) => {
      const m = { texture: { name: `mask${masks.length}`, w, h, bytes } as unknown as WebGLTexture, disposed: false, dispose: () => void (m.disposed = true) };
      masks.push(m);
      return m;
    },
  };
  return { compositor: new Compositor(deps), drawn, pins, compiled, diffs, scene, images, masks, floats };
}

describe('Compositor', () => {
  it('draws the technique alone onto the whole canvas and pins nothing', () => {
    const { compositor, drawn, pins } = setup();
    expect(compositor.draw()).toBe(true);
    expect(drawn).toEqual([expect.objectContaining({ program: 'A', target: 'canvas', scissor: undefined })]);
    expect(pins.get('compositor') ?? []).toEqual([]);
  });

  it('splits A | B at the divider with scissors, B with the shared values of A, and pins B', () => {
    const { compositor, drawn, pins } = setup({ params: { view: 'weights', k: 20 } });
    compositor.compare = B;
    compositor.split = 0.25;
    compositor.draw();
    expect(drawn.map((d) => [d.program, d.target, d.scissor])).toEqual([
      ['A', 'canvas', [0, 0, 50, 100]],
      ['biplanar', 'canvas', [50, 0, 150, 100]],
    ]);
    expect(drawn[1]?.view).toBe('weights'); // a shared parameter B has too
    expect(pins.get('compositor')).toEqual([info('biplanar')]);
    compositor.split = 7; // out of range: clamped to the right edge
    drawn.length = 0;
    compositor.draw();
    expect(drawn.map((d) => d.scissor)).toEqual([
      [0, 0, 200, 100],
      [200, 0, 0, 100],
    ]);
  });

  it('below full resolution draws into the corner of a canvas-sized target and scales it up onto the canvas', () => {
    const { compositor, drawn, scene } = setup({ width: 100, height: 50 });
    scene.output = { width: 200, height: 100 };
    compositor.draw();
    expect(drawn.map((d) => [d.program, d.target, d.scissor, d.uniforms.to])).toEqual([
      ['A', 'target0', undefined, undefined],
      ['blit', 'target0->canvas', [0, 0, 100, 50], '200x100'],
    ]);
    // the split too, with the divider at the render size; the same target (no reallocation per scale)
    compositor.compare = B;
    drawn.length = 0;
    scene.width = 60;
    scene.height = 30;
    compositor.draw();
    expect(drawn.map((d) => [d.program, d.target, d.scissor])).toEqual([
      ['A', 'target0', [0, 0, 30, 30]],
      ['biplanar', 'target0', [30, 0, 30, 30]],
      ['blit', 'target0->canvas', [0, 0, 60, 30]],
    ]);
  });

  it('slow: draws the frame in strips offscreen with one draw call, and shows it when whole', () => {
    const { compositor, drawn, scene } = setup({ width: 200, height: 100 });
    scene.strips = 3;
    expect(compositor.draw()).toBe(false);
    expect(compositor.shaded).toBe(200 * 34); // what the strip cost: its pixels
    scene.time = 2; // time moves on between strips: the frame keeps the uniforms of its first strip
    expect(compositor.draw()).toBe(false);
    expect(compositor.draw()).toBe(true);
    expect(compositor.shaded).toBe(200 * 32);
    expect(drawn.map((d) => [d.program, d.target, d.scissor])).toEqual([
      ['A', 'target0', [0, 66, 200, 34]],
      ['A', 'target0', [0, 32, 200, 34]],
      ['A', 'target0', [0, 0, 200, 32]],
      ['blit', 'target0->canvas', undefined],
    ]);
    expect(new Set(drawn.slice(0, 3).map((d) => d.uniforms)).size).toBe(1);
    // a parameter change does not restart it (a slider dragged on every event would never show a
    // frame): the frame finishes with its own values, the next one takes the new ones
    drawn.length = 0;
    compositor.draw();
    scene.params = { ...scene.params, k: 9 };
    const first = drawn[0]?.uniforms;
    compositor.draw();
    compositor.draw();
    compositor.draw();
    expect(drawn.map((d) => d.scissor)).toEqual([[0, 66, 200, 34], [0, 32, 200, 34], [0, 0, 200, 32], undefined, [0, 66, 200, 34]]);
    expect(drawn[2]?.uniforms).toBe(first);
    // a new size does restart it
    drawn.length = 0;
    scene.width = 100;
    compositor.draw();
    expect(drawn.map((d) => d.scissor)).toEqual([[0, 66, 100, 34]]);
  });

  it('below full resolution too: the strips fill the corner of the scaled-up target, shown scaled when whole', () => {
    const { compositor, drawn, scene } = setup({ width: 50, height: 40 });
    scene.output = { width: 200, height: 160 };
    scene.strips = 2;
    expect(compositor.draw()).toBe(false);
    expect(compositor.draw()).toBe(true);
    expect(drawn.map((d) => [d.program, d.target, d.scissor, d.uniforms.to])).toEqual([
      ['A', 'target0', [0, 20, 50, 20], undefined],
      ['A', 'target0', [0, 0, 50, 20], undefined],
      ['blit', 'target0->canvas', [0, 0, 50, 40], '200x160'],
    ]);
  });

  it('in the difference view draws both shaded images offscreen and the heatmap pass onto the canvas', () => {
    const { compositor, drawn, diffs } = setup({ params: { view: 'diff', gain: 16 } });
    compositor.compare = B;
    compositor.draw();
    expect(drawn.map((d) => [d.program, d.view, d.target])).toEqual([
      ['A', 'shaded', 'target0'],
      ['biplanar', 'shaded', 'target1'],
    ]);
    expect(diffs).toEqual([[{ name: 'target0.texture' }, { name: 'target1.texture' }, 16, 200, 100]]);
  });

  it('reports B that does not compile as B errors and shows A alone', () => {
    const { compositor, drawn, pins } = setup({ compileErrors: { biplanar: [{ file: 'techniques/biplanar.glsl', line: 3, message: 'syntax error' }] } });
    compositor.compare = B;
    compositor.draw();
    expect(compositor.errors).toEqual([{ file: 'techniques/biplanar.glsl', line: 3, message: '(B: biplanar) syntax error' }]);
    expect(drawn.map((d) => [d.program, d.scissor])).toEqual([['A', undefined]]);
    expect(pins.get('compositor') ?? []).toEqual([]);
  });

  it('unpins B once the comparison ends', () => {
    const { compositor, pins } = setup();
    compositor.compare = B;
    compositor.draw();
    expect(pins.get('compositor')).toHaveLength(1);
    compositor.compare = undefined;
    compositor.draw();
    expect(pins.get('compositor')).toEqual([]);
  });

  it('renders the reference in strips, top down over the plain image, then holds', () => {
    const h = 100;
    const n = 8;
    const { compositor, drawn, pins, scene } = setup({ params: { quality: 'reference', samples: n, refine: 0 }, height: h });
    const rows = referenceStripRows(h, n);
    const frames = Math.ceil(h / rows);
    expect(frames).toBeGreaterThan(1);
    const done: boolean[] = [];
    // time running: the clock moves on every frame, and every strip still shows the instant it started at
    for (let i = 0; i < frames; i++) {
      done.push(compositor.draw());
      scene.time += 0.25;
    }
    expect(done).toEqual([...Array<boolean>(frames - 1).fill(false), true]);
    expect(compositor.progress).toBe(1);
    expect(pins.get('compositor')).toEqual([info('triplanar:ref')]);
    const strips = drawn.filter((d) => d.program === 'triplanar:ref');
    expect(strips).toHaveLength(frames);
    // u_footprint = 1/N: the reference mode (MAIN_REFERENCE lays its grid of about N x N rays out from it)
    expect(strips.every((s) => s.target === 'target0' && s.uniforms.u_footprint === 1 / n && s.uniforms.u_refN === n)).toBe(true);
    expect(strips.map((s) => s.uniforms.iTime)).toEqual(Array<number>(frames).fill(1));
    const top = h - (frames - 1) * rows; // strips from multiples of their (even) height: the top one is short
    expect(top).toBeGreaterThan(0);
    expect(strips[0]?.scissor).toEqual([0, h - top, 200, top]); // the top strip first
    expect(strips.slice(1).every((s) => (s.scissor?.[1] ?? 1) % rows === 0 && s.scissor?.[3] === rows)).toBe(true);
    expect(strips.map((s) => s.scissor?.[3] ?? 0).reduce((a, b) => a + b, 0)).toBe(h);
    // the plain image under the strips, once, before the first strip
    expect(drawn[0]).toMatchObject({ program: 'A', target: 'target0', scissor: undefined });
    expect(drawn.filter((d) => d.program === 'A')).toHaveLength(1);
    // complete: later frames only show it again
    drawn.length = 0;
    expect(compositor.draw()).toBe(true);
    expect(drawn.map((d) => d.program)).toEqual(['blit']);
    // running on, it holds that image
    scene.time = 9;
    drawn.length = 0;
    expect(compositor.draw()).toBe(true);
    expect(drawn.map((d) => d.program)).toEqual(['blit']);
    // paused, a new time restarts it, at that time
    scene.paused = true;
    scene.time = 2;
    drawn.length = 0;
    expect(compositor.draw()).toBe(false);
    expect(drawn.map((d) => d.program)).toEqual(['A', 'triplanar:ref', 'blit']);
    expect(drawn.slice(0, 2).map((d) => d.uniforms.iTime)).toEqual([2, 2]);
    drawn.length = 0;
    scene.time = 3;
    compositor.draw();
    expect(drawn.map((d) => d.program)).toEqual(['A', 'triplanar:ref', 'blit']);
  });

  it('leaving the reference view before it is complete hides its progress and restarts it on return', () => {
    const { compositor, drawn, scene } = setup({ params: { quality: 'reference', samples: 8 } });
    compositor.draw();
    expect(referenceProgress.active).toBe(true);
    scene.params = { ...scene.params, quality: 'normal' };
    compositor.draw();
    expect(referenceProgress.active).toBe(false);
    scene.params = { ...scene.params, quality: 'reference' };
    drawn.length = 0;
    compositor.draw();
    expect(drawn[0]).toMatchObject({ program: 'A', target: 'target0' }); // the plain image again under the first strip
    expect(referenceProgress).toMatchObject({ active: true, strip: 1 });
  });

  it('quality=brute: the same strips with every fetch at the finest level', () => {
    const { compositor, drawn } = setup({ params: { quality: 'brute', samples: 4 } });
    compositor.draw();
    const strip = drawn.find((d) => d.program === 'triplanar:ref');
    expect(strip?.uniforms).toMatchObject({ u_footprint: 0, u_refN: 4 });
  });

  it('view=noise: the reference at N, then at N/2 in a second target, then |R(N/2) - R(N)| as a heatmap', () => {
    const h = 100;
    const n = 4;
    const { compositor, drawn, diffs, scene } = setup({ params: { quality: 'reference', samples: n, view: 'noise', gain: 8, refine: 0 }, height: h });
    const frames = Math.ceil(h / referenceStripRows(h, n)) + Math.ceil(h / referenceStripRows(h, n / 2));
    const done: boolean[] = [];
    // time running: the clock moves on every frame, and every strip still shows the instant it started at
    for (let i = 0; i < frames; i++) {
      done.push(compositor.draw());
      scene.time += 0.25;
    }
    expect(done).toEqual([...Array<boolean>(frames - 1).fill(false), true]);
    const strips = drawn.filter((d) => d.program === 'triplanar:ref');
    expect(new Set(strips.map((s) => `${s.target} N=${String(s.uniforms.u_refN)}`))).toEqual(new Set(['target0 N=4', 'target1 N=2']));
    // the reference draws the shaded image: 'noise' is the app's view, not the shader's
    expect(strips.every((s) => s.view === 'shaded')).toBe(true);
    // both passes at the one instant: N/2 against N measures the noise, not the clock's motion
    expect(new Set(strips.map((s) => s.uniforms.iTime))).toEqual(new Set([1]));
    expect(diffs).toHaveLength(1);
    expect(diffs[0]?.slice(0, 3)).toEqual([{ name: 'target0.texture' }, { name: 'target1.texture' }, 8]);
    expect(compositor.progress).toBe(1);
  });

  it('the noise view and its gain show the image already drawn: no strip is drawn again; a parameter of the image draws it again', () => {
    const [w, h, n] = [40, 20, 4];
    const { compositor, drawn, diffs, scene } = setup({ params: { quality: 'reference', samples: n, refine: 1 }, width: w, height: h });
    let frames = 0;
    while (!compositor.draw() && frames < 100) frames++; // N, N/2 (for the refinement), and the level if any pixel asks
    expect(frames).toBeGreaterThan(0);
    const strips = () => drawn.filter((d) => d.program === 'triplanar:ref').length;
    const before = strips();
    scene.params = { ...scene.params, view: 'noise', gain: 8 };
    expect(compositor.draw(), 'the heatmap of the images at hand, in the same frame').toBe(true);
    scene.params = { ...scene.params, gain: 32 };
    expect(compositor.draw()).toBe(true);
    expect(strips(), 'strips drawn again for a view or gain change').toBe(before);
    expect(diffs.map((d) => d[2])).toEqual([8, 32]);
    scene.params = { ...scene.params, view: 'shaded' };
    expect(compositor.draw()).toBe(true);
    expect(strips()).toBe(before);
    // what the image is drawn from does restart it
    scene.params = { ...scene.params, samples: 2 };
    expect(compositor.draw()).toBe(false);
    expect(strips()).toBeGreaterThan(before);
  });

  it('without refinement the shaded reference has no N/2 image: the noise view draws it', () => {
    const [h, n] = [20, 4];
    const { compositor, drawn, scene } = setup({ params: { quality: 'reference', samples: n, refine: 0 }, height: h });
    while (!compositor.draw());
    const before = drawn.filter((d) => d.program === 'triplanar:ref' && d.uniforms.u_refN === n / 2).length;
    expect(before).toBe(0);
    scene.params = { ...scene.params, view: 'noise' };
    let frames = 0;
    while (!compositor.draw() && frames < 100) frames++;
    expect(drawn.filter((d) => d.program === 'triplanar:ref' && d.uniforms.u_refN === n / 2).length).toBeGreaterThan(0);
  });

  it('refines: after N and N/2 it draws again at 2N, then 4N, only the pixels where the two still disagree', () => {
    const [w, h, n] = [40, 20, 4];
    const { compositor, drawn, scene, images, masks, floats } = setup({ params: { quality: 'reference', samples: n, refine: 2 }, width: w, height: h });
    const frames = Math.ceil(h / referenceStripRows(h, n)) + Math.ceil(h / referenceStripRows(h, n / 2));
    for (let i = 0; i < frames; i++) expect(compositor.draw()).toBe(false); // N and N/2 drawn, refinement to come
    expect(referenceProgress.label).toContain('2×2 for where to refine');
    expect(referenceProgress.active).toBe(true); // every strip of N and N/2 drawn, and the bar stays: levels may follow
    expect([...floats]).toEqual([['target0', true], ['target1', true]]); // N and N/2 keep their fractions of a level
    // what the GPU drew (unrounded levels): N/2 and N agree except at two pixels (row 3, x 5: 1 level,
    // the first level's threshold; row 15, x 30: 4 levels) and differ by 0.95 levels, below it, at a
    // third (which rounded to bytes would read 1)
    expect([refineThreshold(1), refineThreshold(2)]).toEqual([1, 2]);
    const px = (x: number, y: number) => 4 * (y * w + x);
    const full = new Float32Array(w * h * 4).fill(100);
    const half = full.slice();
    half[px(5, 3)] = 101;
    half[px(30, 15) + 2] = 96;
    half[px(10, 10) + 1] = 100.95;
    images.set('target0', full);
    images.set('target1', half);
    drawn.length = 0;
    expect(compositor.draw()).toBe(false);
    const level1 = drawn.filter((d) => d.program === 'triplanar:ref');
    expect(level1).toHaveLength(1); // two quads: one strip
    expect(level1[0]).toMatchObject({ target: 'target0', uniforms: expect.objectContaining({ u_refN: 2 * n, u_refMasked: true, u_footprint: 1 / (2 * n) }) });
    // the strip spans the rows of the two pixels' 2x2 quads, the mask says which: all of both quads
    expect(level1[0]?.scissor).toEqual([0, 2, w, 14]);
    const bytes = (masks[0]?.texture as unknown as { bytes: Uint8Array }).bytes;
    const quad = (x: number, y: number) => [y * w + x, y * w + x + 1, (y + 1) * w + x, (y + 1) * w + x + 1];
    expect([...bytes.keys()].filter((p) => bytes[p] !== 0)).toEqual([...quad(4, 2), ...quad(30, 14)]);
    expect(level1[0]?.mask).toBe(masks[0]?.texture);
    // the N/2 image now holds N's pixels where they are drawn again: the estimate becomes |R(N) - R(2N)|
    expect(images.get('target1')?.[px(5, 3)]).toBe(100);
    expect(images.get('target1')?.[px(10, 10) + 1]).toBeCloseTo(100.95, 4); // not refined: still N/2
    expect(referenceProgress.label).toBe('refining 8 pixels at 8×8 rays');
    // the 2N draw changed one of them by 4 levels (still disagreeing), the other by 1.5: over the
    // first level's threshold, under the second's (2): settled
    images.get('target0')?.set([104], px(5, 3));
    images.get('target0')?.set([101.5], px(30, 15));
    drawn.length = 0;
    expect(compositor.draw()).toBe(false);
    expect(masks[0]?.disposed).toBe(true);
    const level2 = drawn.filter((d) => d.program === 'triplanar:ref');
    expect(level2.map((d) => [d.uniforms.u_refN, d.scissor])).toEqual([[4 * n, [0, 2, w, 2]]]);
    const bytes2 = (masks[1]?.texture as unknown as { bytes: Uint8Array }).bytes;
    expect([...bytes2.keys()].filter((p) => bytes2[p] !== 0)).toEqual(quad(4, 2));
    // two levels asked for: done, and it holds
    drawn.length = 0;
    expect(referenceProgress.active).toBe(true); // between the levels too
    expect(compositor.draw()).toBe(true);
    expect(referenceProgress.active).toBe(false);
    expect(masks[1]?.disposed).toBe(true);
    expect(drawn.map((d) => d.program)).toEqual(['blit']);
    expect(compositor.progress).toBe(1);
    scene.time += 1; // running: it holds
    expect(compositor.draw()).toBe(true);
  });

  it('an image done in its first frame still ends its bar (N = 2: one strip, no N/2 pass)', () => {
    const { compositor, drawn } = setup({ params: { quality: 'reference', samples: 2, refine: 0 }, height: 100 });
    expect(referenceStripRows(100, 2)).toBeGreaterThanOrEqual(100);
    expect(compositor.draw()).toBe(true);
    expect(referenceProgress.active).toBe(false);
    // the plain image under the strip never draws masked, whichever program it is
    expect(drawn[0]?.uniforms.u_refMasked).toBe(false);
  });

  it('falls back to the plain image when the reference does not compile', () => {
    const { compositor, drawn } = setup({ params: { quality: 'reference' }, compileErrors: { 'triplanar:ref': [{ file: 'x', line: 1, message: 'bad' }] } });
    expect(compositor.draw()).toBe(true);
    expect(compositor.errors).toEqual([{ file: 'x', line: 1, message: 'bad' }]);
    expect(drawn.map((d) => [d.program, d.target])).toEqual([['A', 'canvas']]);
  });
});
