// The frame budget under a deliberately slow shader (a test-only edit that traces the scene many
// times per pixel): while the user drags, the lab renders at a lower resolution so frames come
// back near the budget; idle, it refines to full resolution; a lab call that waits for a frame
// always sees the full resolution. And how this context compiles is stated (lab.compileInfo).
import type { Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { expect, openLab, test } from './fixtures';
import { DEFAULT_BUDGET_MS } from '../src/scene-params';
import { FIRST_FRAME_STRIP_MS, IDLE_STRIP_MS } from '../src/app/frame-cost';

const FILE = 'techniques/triplanar.glsl';
/** Triplanar with the scene traced 7 times per pixel: the same image, many times the cost. */
const heavy = (): string =>
  readFileSync(`shaders/${FILE}`, 'utf8').replace(
    'SceneHit h = sceneTrace(fragCoord);',
    'SceneHit h = sceneTrace(fragCoord);\n    for (int i = 0; i < 6; i++) { SceneHit g = sceneTrace(fragCoord + vec2(float(i) * 1e-4)); h.t = min(h.t, g.t + 1e3); }',
  );

/** Milliseconds between animation frames over `n` frames (the page's own cadence). */
const frameInterval = (page: Page, n: number) =>
  page.evaluate(
    (n) =>
      new Promise<number>((resolve) => {
        const ts: number[] = [];
        const tick = (t: number): void => {
          ts.push(t);
          if (ts.length > n) resolve(((ts.at(-1) ?? 0) - (ts[0] ?? 0)) / n);
          else requestAnimationFrame(tick);
        };
        requestAnimationFrame(tick);
      }),
    n,
  );

test('a slow shader renders at a lower scale while dragging and refines when idle; lab calls see full resolution', async ({ page, consoleErrors }) => {
  test.setTimeout(240_000);
  // no size=: the canvas follows its CSS box, as for a user; time running
  await openLab(page, 'technique=triplanar&gui=0');
  await page.evaluate((text) => window.lab?.edit('techniques/triplanar.glsl', text), heavy());
  expect(await page.evaluate(() => window.lab?.errors())).toEqual([]);
  const full = await page.evaluate(() => ({ w: window.lab?.pixels().width ?? 0, h: window.lab?.pixels().height ?? 0 }));
  // idle: each whole frame is drawn in strips over several animation frames, so the page keeps
  // answering between them
  await expect.poll(() => page.evaluate(() => window.lab?.frameStats().strips ?? 1), { timeout: 60_000 }).toBeGreaterThan(1);
  const slow = await page.evaluate(() => window.lab?.frameStats().frameMs ?? 0);
  const idle = await frameInterval(page, 8);
  console.log(`heavy triplanar at full resolution ${full.w}x${full.h}: ${slow.toFixed(0)} ms per whole frame, drawn in strips: ${idle.toFixed(0)} ms per animation frame`);
  expect(slow, 'the test shader must be slower than twice the default budget to test anything').toBeGreaterThan(2 * DEFAULT_BUDGET_MS);
  expect(idle, 'idle, the page answers between strips, not once per whole frame').toBeLessThan(slow / 2);

  // drag the camera for a while: the scale drops until frames fit the budget
  const box = await page.locator('#view').boundingBox();
  if (!box) throw new Error('no canvas');
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  let dragged = 0;
  const moveFor = async (ms: number): Promise<void> => {
    const end = Date.now() + ms;
    while (Date.now() < end) {
      dragged++;
      await page.mouse.move(box.x + box.width / 2 + (dragged % 40), box.y + box.height / 2);
      await page.waitForTimeout(30);
    }
  };
  // keep dragging until the render scale has dropped (it adapts over a few slow frames)
  let during = 1;
  for (let i = 0; i < 40 && during >= 1; i++) {
    await moveFor(500);
    during = await page.evaluate(() => window.lab?.frameStats().drawnScale ?? 1);
  }
  // the frame renders smaller offscreen and is scaled up: the drawing buffer itself never resizes
  const canvasWhileDragging = await page.evaluate(() => (document.getElementById('view') as HTMLCanvasElement).width);
  await moveFor(1500);
  const [fast] = await Promise.all([frameInterval(page, 4), moveFor(2500)]);
  await page.mouse.up();
  console.log(`while dragging: scale ${during}, canvas ${canvasWhileDragging} px wide, ${fast.toFixed(0)} ms per frame (full: ${slow.toFixed(0)} ms)`);
  expect(during, 'the render scale drops while dragging').toBeLessThan(1);
  expect(canvasWhileDragging, 'the drawing buffer keeps its size').toBe(full.w);
  // how much faster the frames come back is a benchmark figure (npm run bench), not asserted here

  // idle: back to full resolution by itself
  await expect.poll(() => page.evaluate(() => window.lab?.frameStats().scale), { timeout: 30_000 }).toBe(1);
  await expect.poll(() => page.evaluate(() => (document.getElementById('view') as HTMLCanvasElement).width), { timeout: 30_000 }).toBe(full.w);

  // a lab call right after an input waits for a full-resolution frame
  await page.mouse.move(box.x + 10, box.y + 10);
  await page.mouse.down();
  await moveFor(1500);
  await page.evaluate(() => window.lab?.set({ params: { k: 9 } }));
  expect(await page.evaluate(() => window.lab?.frameStats().drawnScale), 'the frame lab.set waited for').toBe(1);
  expect(await page.evaluate(() => window.lab?.pixels().width)).toBe(full.w);
  await page.mouse.up();
  await page.evaluate(() => window.lab?.revert('techniques/triplanar.glsl'));
  expect(consoleErrors).toEqual([]);
});

test('lab.compileInfo says whether edits compile in the background (SwiftShader: no KHR_parallel_shader_compile)', async ({ page, consoleErrors }) => {
  await openLab(page, 'technique=triplanar&t=1&size=320x180&gui=0');
  const info = await page.evaluate(() => window.lab?.compileInfo());
  const hasExt = await page.evaluate(() => document.createElement('canvas').getContext('webgl2')?.getExtension('KHR_parallel_shader_compile') !== null);
  expect(info?.parallel).toBe(hasExt);
  expect(info?.compiling).toBe(false);
  expect(info?.note).toMatch(hasExt ? /in the background/ : /no KHR_parallel_shader_compile/);
  expect(consoleErrors).toEqual([]);
});

test('a saved shader shows its first frame whole (strips of FIRST_FRAME_STRIP_MS at most), not in strips of the budget; the idle frames after it come in strips', async ({ page, consoleErrors }) => {
  test.setTimeout(180_000);
  await openLab(page, 'technique=triplanar&gui=0&size=480x270');
  // what a save in the dev server does: the whole source map, with the saved file's new text, as a
  // "lab:shaders" event (no lab call waits for its frame, so the frame budget applies)
  // a string, so no transpiler rewrites the dynamic import; Vite serves the module
  await page.evaluate("import('/src/shaders/sources.ts').then((m) => { window.__shipped = m.shippedSources; })");
  const save = (text: string | null) =>
    page.evaluate(
      ([path, text]) => {
        const next = new Map((window as unknown as { __shipped: ReadonlyMap<string, string> }).__shipped);
        if (text !== null) next.set(path as string, text);
        window.dispatchEvent(new CustomEvent('lab:shaders', { detail: next }));
      },
      [FILE, text] as const,
    );
  // per program version, the strips of its first whole frame (frameStats().strips as it is shown)
  // and the frame cost they were laid out for
  await page.evaluate(() => {
    const w = window as unknown as { __firstStrips: [number, number, number][] };
    w.__firstStrips = [];
    let last = window.lab?.frameStats().shownVersion ?? -1;
    const tick = (): void => {
      const s = window.lab?.frameStats();
      if (s && s.shownVersion !== last) {
        last = s.shownVersion;
        w.__firstStrips.push([s.shownVersion, s.strips, s.stripsForMs]);
      }
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  });
  const firstStrips = () => page.evaluate(() => (window as unknown as { __firstStrips: [number, number, number][] }).__firstStrips);
  await save(heavy());
  // the heavy program idles in strips: the frame cost it learned says so
  await expect.poll(() => page.evaluate(() => window.lab?.frameStats().strips ?? 1), { timeout: 60_000 }).toBeGreaterThan(1);
  const { strips: idle, frameMs } = (await page.evaluate(() => window.lab?.frameStats())) ?? { strips: 0, frameMs: 0 };
  const v = await page.evaluate(() => window.lab?.programVersion() ?? -1);
  // saved again, as heavy: its first frame is drawn whole (in strips of FIRST_FRAME_STRIP_MS if it
  // costs more than 1.5 of them), the ones after it in strips of the budget again
  await save(heavy().replace('fragColor = ', 'fragColor = 0.99 * '));
  await expect.poll(async () => (await firstStrips()).some(([version]) => version > v), { timeout: 60_000 }).toBe(true);
  const first = (await firstStrips()).find(([version]) => version > v);
  const [version, strips, laidOutFor] = first ?? [0, 0, 0];
  console.log(`heavy triplanar 480x270: ${frameMs.toFixed(0)} ms per whole frame, idle in ${idle} strips, a new version's first frame in ${strips} (laid out for ${laidOutFor.toFixed(0)} ms)`);
  // fewer strips than an idle frame laid out for the same cost (the idle count above came from an
  // estimate taken at another moment: on a loaded machine the two differ, and it once read 2 against 3)
  const idleFor = Math.ceil(laidOutFor / Math.max(DEFAULT_BUDGET_MS, IDLE_STRIP_MS));
  expect(strips, `the first frame of version ${version}: fewer strips than an idle frame of the same cost (${idleFor})`).toBeLessThan(idleFor);
  // the frame loop's cost estimate moves from frame to frame (it is the last strip's time per pixel:
  // SwiftShader's timer query reads 0.7-2x the frame's mean on a strip, by its rows and the machine's
  // load), so 1 strip is not assured near 300 ms: the strips follow the estimate the frame was laid
  // out for, in FIRST_FRAME_STRIP_MS each (strips of the budget would be several times as many)
  // (frameStats().frameMs can still be 0 here, before a whole idle frame has been counted)
  expect(laidOutFor, 'a cost estimate').toBeGreaterThan(0);
  const expected = laidOutFor <= 1.5 * FIRST_FRAME_STRIP_MS ? 1 : Math.ceil(laidOutFor / FIRST_FRAME_STRIP_MS);
  expect(strips, `the first frame of version ${version}, laid out for ${laidOutFor.toFixed(0)} ms`).toBe(expected);
  await expect.poll(() => page.evaluate(() => window.lab?.frameStats().strips ?? 1), { timeout: 60_000 }).toBeGreaterThan(1);
  expect(await page.evaluate(() => window.lab?.errors())).toEqual([]);
  await save(null);
  expect(consoleErrors).toEqual([]);
});
