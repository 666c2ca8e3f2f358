// No leaks: switching technique, texture and compare mode nine rounds of a cycle that visits every
// technique in every compare mode leaves the live WebGL
// objects, the DOM and the JS heap where one warm-up round left them; and the program cache stays
// capped when more distinct programs than it holds are compiled. GL objects are counted by wrapping
// every create*/delete* (scripts/gl-objects.js, installed before the app); the heap is
// performance.memory after forced garbage collections (Chromium flags below).
import type { Page } from '@playwright/test';
import { TINY_TEXTURED } from '../tests/fuzz/cases';
// @ts-expect-error: a plain ES module shared with the Node scripts, no type declarations
import { GPU_ARGS, chromiumPath } from '../scripts/chromium.mjs';
import { expect, expectRendered, openLab, test } from './fixtures';
import { TECHNIQUES } from '../src/techniques';

test.use({
  launchOptions: { executablePath: chromiumPath() as string, args: [...(GPU_ARGS as string[]), '--enable-precise-memory-info', '--js-flags=--expose-gc'] },
});

interface Counts {
  live: Record<string, number>;
  made: Record<string, number>;
  total: number;
}
interface Snapshot {
  gl: Counts;
  heap: number;
  nodes: number;
}

declare global {
  interface Window {
    __glObjects?: () => Counts;
    gc?: () => void;
  }
}

/** GL objects, DOM nodes and the JS heap after two full garbage collections. */
async function snapshot(page: Page): Promise<Snapshot> {
  return page.evaluate(async () => {
    for (let i = 0; i < 2; i++) {
      window.gc?.();
      await new Promise((r) => setTimeout(r, 50));
    }
    const mem = (performance as unknown as { memory?: { usedJSHeapSize: number } }).memory;
    return { gl: window.__glObjects?.() ?? { live: {}, made: {}, total: -1 }, heap: mem?.usedJSHeapSize ?? -1, nodes: document.getElementsByTagName('*').length };
  });
}

const SLUGS = TECHNIQUES.map((t) => t.slug);
const TEXTURES = ['stones', 'uv-checker', 'noise', 'bricks'];
const MODES = ['none', 'split', 'diff'] as const;
const CYCLE = SLUGS.length * MODES.length; // every technique in every mode, with every texture in turn
const ROUNDS = 9;

/** Step i of the cycle: technique, ch0 texture, and compare mode (B is another technique). */
async function step(page: Page, i: number): Promise<void> {
  const technique = SLUGS[i % SLUGS.length] ?? 'triplanar';
  const mode = MODES[i % MODES.length] ?? 'none';
  const b = SLUGS[(i + 3) % SLUGS.length] ?? null;
  await page.evaluate(
    (s) => window.lab?.set({ technique: s.technique, params: { ch0: s.texture, view: s.mode === 'diff' ? 'diff' : 'shaded' }, compare: s.mode === 'none' ? null : s.b }),
    { technique, texture: TEXTURES[i % TEXTURES.length], mode, b },
  );
}

const fmt = (s: Snapshot): string => `${s.gl.total} GL objects ${JSON.stringify(s.gl.live)}, heap ${(s.heap / 1e6).toFixed(2)} MB, ${s.nodes} DOM nodes`;

test(`${ROUNDS * CYCLE} switches of technique, texture and compare mode leave GL objects, DOM and heap flat`, async ({ page, consoleErrors }) => {
  test.setTimeout(180_000);
  await page.addInitScript({ path: 'scripts/gl-objects.js' });
  await openLab(page, 'technique=triplanar&t=1&size=160x90');
  expect(await page.evaluate(() => typeof window.gc === 'function' && window.__glObjects !== undefined)).toBe(true);
  for (let i = 0; i < CYCLE; i++) await step(page, i); // warm-up: every program compiled, every texture loaded
  // a user image in channel 1, replaced each round: the old texture must go
  const png = await page.evaluate(() => fetch('/textures/uv-checker.png').then((r) => r.blob()).then((b) => b.arrayBuffer()).then((a) => new Uint8Array(a))); // typed: carried as base64
  const loadUserImage = (): Promise<void> => page.evaluate((bytes) => window.lab?.loadImage(1, bytes, 'user.png'), png);
  await loadUserImage();
  await step(page, 0);
  const before = await snapshot(page);
  for (let r = 0; r < ROUNDS; r++) {
    for (let i = 1; i <= CYCLE; i++) await step(page, i); // ends where the warm-up ended (i = CYCLE ≡ 0)
    await loadUserImage();
  }
  await step(page, 0);
  const after = await snapshot(page);
  await expectRendered(page);
  const switches = ROUNDS * CYCLE;
  const made = Object.fromEntries(Object.entries(after.gl.made).map(([k, v]) => [k, v - (before.gl.made[k] ?? 0)]).filter(([, v]) => Number(v) > 0));
  console.log(`leaks: ${switches} switches (+${ROUNDS} user images)\n  before: ${fmt(before)}\n  after:  ${fmt(after)}\n  created during the run (and deleted again unless counted above): ${JSON.stringify(made)}`);
  expect(switches).toBeGreaterThanOrEqual(200);
  // every kind of GL object exactly where it was: the cycle ends in the state it started from
  expect(after.gl.live).toEqual(before.gl.live);
  expect(after.nodes - before.nodes, 'DOM nodes').toBeLessThanOrEqual(5);
  // JS heap: a panel, an editor state or a program kept per switch would be tens of kB each
  expect(before.heap).toBeGreaterThan(0);
  expect(after.heap - before.heap, `heap grew ${((after.heap - before.heap) / 1e3).toFixed(0)} kB`).toBeLessThan(1_000_000);
  expect(consoleErrors).toEqual([]);
});

test('the program cache stays capped: 24 distinct programs compiled, at most 16 cached + the diff pass live', async ({ page, consoleErrors }) => {
  test.setTimeout(120_000);
  await page.addInitScript({ path: 'scripts/gl-objects.js' });
  await openLab(page, 'technique=triplanar&t=1&size=160x90&gui=0');
  const slug = await page.evaluate((code) => window.lab?.importShadertoy(code), TINY_TEXTURED);
  const file = `user/${slug}/image.glsl`;
  const start = await snapshot(page);
  for (let i = 0; i < 24; i++) {
    // each edit is a new source, so a new program; the cache must evict the oldest
    await page.evaluate(({ f, t }) => window.lab?.edit(f, t), { f: file, t: TINY_TEXTURED.replace('0.5 + 0.5', `${(0.3 + i / 100).toFixed(2)} + 0.5`) });
  }
  const end = await snapshot(page);
  await expectRendered(page);
  const compiled = (end.gl.made.programs ?? 0) - (start.gl.made.programs ?? 0);
  console.log(`program cache: ${compiled} programs compiled, live programs ${start.gl.live.programs} -> ${end.gl.live.programs}, live shaders ${start.gl.live.shaders} -> ${end.gl.live.shaders}`);
  expect(compiled).toBe(24);
  expect(end.gl.live.programs ?? Infinity).toBeLessThanOrEqual(16 + 1); // + the diff view's own program
  expect(end.gl.live.shaders).toBe(start.gl.live.shaders); // shaders are deleted once linked
  expect(await page.evaluate(() => window.lab?.errors())).toEqual([]);
  expect(consoleErrors).toEqual([]);
});
