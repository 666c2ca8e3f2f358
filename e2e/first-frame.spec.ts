// The first frame: its textures load while the program compiles (requested before the compile
// finishes), and no frame is drawn without them: the first frame drawn is the textured one.
import { SMALL, expect, expectRendered, test } from './fixtures';

test('the first frame waits for its textures, which load while the program compiles', async ({ page, consoleErrors }) => {
  // hold the material back until the program has compiled and frames are ticking
  let release: () => void = () => undefined;
  const held = new Promise<void>((r) => (release = r));
  let requested = false;
  await page.route('**/textures/stones.png', async (route) => {
    requested = true;
    await held;
    await route.continue();
  });
  await page.addInitScript(() => {
    const w = window as unknown as { compiledAt?: number };
    window.addEventListener('lab:program', (e) => {
      if ((e as CustomEvent<{ kind: string }>).detail.kind === 'compile') w.compiledAt ??= performance.now();
    });
  });
  await page.goto(`/?technique=triplanar&t=2&${SMALL}`);
  await page.waitForFunction(() => window.lab !== undefined && window.lab.programVersion() >= 1);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => setTimeout(r, 200)))));
  expect(requested, 'the texture was asked for').toBe(true);
  const before = await page.evaluate(() => window.lab?.frameStats());
  expect(before?.shownVersion, 'no frame shown while its texture is loading').toBe(-1);
  release();
  await page.evaluate(() => window.lab?.ready);
  const after = await page.evaluate(() => window.lab?.frameStats());
  expect(after?.shownVersion).toBeGreaterThanOrEqual(1);
  const requestedAt = await page.evaluate(() => performance.getEntriesByType('resource').find((r) => r.name.includes('/textures/stones.png'))?.startTime ?? NaN);
  const compiledAt = await page.evaluate(() => (window as unknown as { compiledAt?: number }).compiledAt ?? NaN);
  expect(Number.isFinite(compiledAt), 'the program compiled').toBe(true);
  // asked for before the compile finished: the first draw, after it, would only then have asked
  expect(requestedAt, 'the texture request started before the compile finished').toBeLessThan(compiledAt);
  await expectRendered(page);
  expect(consoleErrors).toEqual([]);
});

// Resizing the drawing buffer waits for the GPU process; done in the first frame, it waited for the
// whole pipeline build of the program's warm-up draw (200-400 ms on SwiftShader). The layout is set
// and the buffer sized before that draw, so no frame resizes it: with a fixed size, with the panel
// alone, and with the editor open at a fractional pixel ratio (where a rounded CSS width and the
// resize observer's would disagree by a pixel).
const CASES = [
  { name: 'size=WxH', query: `technique=triplanar&t=2&${SMALL}`, viewport: { width: 800, height: 500 }, scale: 1 },
  { name: 'default layout, panel', query: 'technique=triplanar&t=2', viewport: { width: 800, height: 500 }, scale: 1 },
  // 1366x768 at 1.5: the canvas is 956.44 CSS px wide, 1435 device px; its rounded clientWidth gives 1434
  { name: 'default layout, editor open, pixel ratio 1.5', query: 'technique=triplanar&t=2', viewport: { width: 1366, height: 768 }, scale: 1.5 },
];
for (const c of CASES) {
  test.describe(c.name, () => {
    test.use({ viewport: c.viewport, deviceScaleFactor: c.scale });
    test(`the canvas has its final size before the first draw, and no frame resizes it (${c.name})`, async ({ page, consoleErrors }) => {
      await page.addInitScript(() => {
        const w = window as unknown as { resizes: { inFrame: boolean; value: number }[] };
        w.resizes = [];
        // inside an animation-frame callback (the app's frames) or not (its start-up)
        let inFrame = false;
        const raf = window.requestAnimationFrame.bind(window);
        window.requestAnimationFrame = (cb) =>
          raf((t) => {
            inFrame = true;
            try {
              cb(t);
            } finally {
              inFrame = false;
            }
          });
        for (const prop of ['width', 'height'] as const) {
          const d = Object.getOwnPropertyDescriptor(HTMLCanvasElement.prototype, prop)!;
          Object.defineProperty(HTMLCanvasElement.prototype, prop, {
            ...d,
            set(this: HTMLCanvasElement, v: number) {
              if (this.id === 'view') w.resizes.push({ inFrame, value: v });
              d.set!.call(this, v);
            },
          });
        }
      });
      await page.goto(`/?${c.query}`);
      await page.waitForFunction(() => window.lab !== undefined);
      await page.evaluate(() => window.lab?.ready);
      // frames after the first, once the resize observer has reported
      await page.evaluate(() => new Promise((r) => { let n = 0; const f = () => (++n < 8 ? requestAnimationFrame(f) : setTimeout(r, 300)); requestAnimationFrame(f); }));
      if (c.name.includes('editor')) await expect(page.locator('#editor')).toBeVisible();
      const r = await page.evaluate(() => (window as unknown as { resizes: { inFrame: boolean; value: number }[] }).resizes);
      expect(r.filter((x) => !x.inFrame).length, 'sized before the first frame').toBeGreaterThan(0);
      expect(r.filter((x) => x.inFrame), 'no frame resized the drawing buffer').toEqual([]);
      await expectRendered(page);
      expect(consoleErrors).toEqual([]);
    });
  });
}
