// WebGL context loss and code that hangs the GPU: the page says so, restores programs, textures and
// state by itself (20 times in a row, nothing growing), and code that was running when the context
// went is held back in safe mode, also across a reload.
import type { Page } from '@playwright/test';
import { captureCanvas, expect, expectRendered, meanAbsDiff, openLab, test, waitForLab } from './fixtures';

/** Count GL objects created, per kind, from page start (instrumented before the app runs). */
const COUNT_GL = () => {
  const counts: Record<string, number> = {};
  (window as unknown as { glCreated: Record<string, number> }).glCreated = counts;
  const proto = WebGL2RenderingContext.prototype as unknown as Record<string, unknown>;
  for (const name of Object.getOwnPropertyNames(proto)) {
    if (!/^create(Program|Shader|Texture|Framebuffer|Buffer|Sampler|Query|VertexArray|Renderbuffer)$/.test(name)) continue;
    const orig = proto[name] as (...a: unknown[]) => unknown;
    proto[name] = function (this: unknown, ...a: unknown[]) {
      counts[name] = (counts[name] ?? 0) + 1;
      return orig.apply(this, a);
    };
  }
};

/** WEBGL_lose_context, fetched once while the context is alive (a lost context returns null). */
const LOSE = () => {
  const w = window as unknown as { loseExt?: WEBGL_lose_context | null };
  w.loseExt ??= (document.getElementById('view') as HTMLCanvasElement).getContext('webgl2')?.getExtension('WEBGL_lose_context');
  return w.loseExt;
};
const lose = (page: Page) => page.evaluate(`(${LOSE.toString()})().loseContext()`);
const restore = (page: Page) => page.evaluate(`(${LOSE.toString()})().restoreContext()`);

async function loseAndRestore(page: Page): Promise<void> {
  await page.evaluate(`(${LOSE.toString()})()`);
  await page.evaluate(async () => {
    const canvas = document.getElementById('view') as HTMLCanvasElement;
    const ext = (window as unknown as { loseExt: WEBGL_lose_context }).loseExt;
    const lost = new Promise((r) => canvas.addEventListener('webglcontextlost', r, { once: true }));
    ext.loseContext();
    await lost;
    // restoring is allowed only once the lost event's dispatch has finished (a later task)
    await new Promise((r) => setTimeout(r, 0));
    const restored = new Promise((r) => canvas.addEventListener('webglcontextrestored', r, { once: true }));
    ext.restoreContext();
    await restored;
  });
  await page.evaluate(() => window.lab?.set({}));
}

test('context loss: the page says so and restores programs, textures and state, 20 times without growth', async ({ page, consoleErrors }) => {
  test.setTimeout(240_000);
  await page.addInitScript(COUNT_GL);
  // WebGL reports a call it refuses as a console warning ("WebGL: INVALID_ENUM: beginQuery: ...")
  const glWarnings: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'warning' && /WebGL|INVALID|not enabled|query/i.test(m.text())) glWarnings.push(m.text());
  });
  await openLab(page, 'technique=biplanar&t=2&k=20&compare=tiling-offset&split=0.3&size=320x180&gui=0');
  const state = await page.evaluate(() => window.lab?.state());
  const image = await captureCanvas(page);
  // the message while lost
  await lose(page);
  await expect(page.locator('#lost')).toContainText('WebGL context was lost');
  await restore(page);
  await expect(page.locator('#lost')).toBeHidden();
  await page.evaluate(() => window.lab?.set({}));
  expect(meanAbsDiff(image, await captureCanvas(page)), 'same image after restore').toBe(0);

  const created = () => page.evaluate(() => ({ ...(window as unknown as { glCreated: Record<string, number> }).glCreated }));
  await loseAndRestore(page);
  const c1 = await created();
  await loseAndRestore(page);
  const c2 = await created();
  const perCycle = Object.fromEntries(Object.keys(c2).map((k) => [k, (c2[k] ?? 0) - (c1[k] ?? 0)]));
  for (let i = 0; i < 17; i++) await loseAndRestore(page);
  const c19 = await created();
  for (const k of Object.keys(c19)) {
    // each restore makes the same objects again: no cycle makes more than the one before
    expect((c19[k] ?? 0) - (c2[k] ?? 0), `${k} over 17 cycles (per cycle ${perCycle[k]})`).toBeLessThanOrEqual(17 * (perCycle[k] ?? 0));
  }
  expect(await page.evaluate(() => window.lab?.state())).toEqual(state);
  expect(meanAbsDiff(image, await captureCanvas(page))).toBe(0);
  expect(await page.evaluate(() => window.lab?.errors())).toEqual([]);
  // the frames' GPU clock works again (it sizes strips and the frame budget): frames are timed, no refused call
  await page.evaluate(() => window.lab?.set({ paused: false }));
  await expect.poll(() => page.evaluate(() => window.lab?.frameStats().frameMs ?? 0), { timeout: 30_000 }).toBeGreaterThan(0);
  expect(glWarnings.slice(0, 3)).toEqual([]);
  await expectRendered(page);
  expect(consoleErrors).toEqual([]);
});

test('code running when the context is lost is held back: safe mode, also after a reload', async ({ page, consoleErrors }) => {
  test.setTimeout(120_000);
  await page.setViewportSize({ width: 1400, height: 800 });
  await openLab(page, 'technique=triplanar&t=2&size=320x180');
  const shipped = await captureCanvas(page);
  const hang = 'void mainImage(out vec4 c, in vec2 p) { c = vec4(1.0, 0.0, 1.0, 1.0); } // pretend this hangs';
  // the context goes in the same task that first runs the edit, before its fence can signal:
  // exactly what a GPU reset after a hung draw looks like to the page
  await page.evaluate(`(${LOSE.toString()})()`);
  await page.evaluate(async (code) => {
    await window.lab?.edit('techniques/triplanar.glsl', code);
    (window as unknown as { loseExt: WEBGL_lose_context }).loseExt.loseContext();
  }, hang);
  await expect(page.locator('#lost')).toContainText('techniques/triplanar.glsl');
  await restore(page);
  await expect(page.locator('#lost')).toBeHidden();
  await page.evaluate(() => window.lab?.set({}));
  expect(meanAbsDiff(shipped, await captureCanvas(page)), 'the shipped version runs').toBe(0);
  await expect(page.locator('#editor .notice')).toContainText('Safe mode');
  await expect(page.locator('#editor .cm-content')).toContainText('pretend this hangs');

  // reload: still held back, the editor opens on the code with the note
  await page.reload();
  await waitForLab(page);
  expect(meanAbsDiff(shipped, await captureCanvas(page))).toBe(0);
  await expect(page.locator('#editor')).toBeVisible();
  await expect(page.locator('#editor .notice')).toContainText('Safe mode');
  await expect(page.locator('#warnings')).toContainText('safe mode');

  // the user retries: the code runs (and, since the GPU gets through it, is trusted again)
  await page.getByRole('button', { name: 'try it again' }).click();
  await page.evaluate(() => window.lab?.set({}));
  const magenta = await page.evaluate(() => Array.from(window.lab?.pixels().data.slice(0, 4) ?? []));
  expect(magenta).toEqual([255, 0, 255, 255]);
  await page.waitForTimeout(500);
  await page.reload();
  await waitForLab(page);
  expect(await page.evaluate(() => Array.from(window.lab?.pixels().data.slice(0, 4) ?? []))).toEqual([255, 0, 255, 255]);
  await expect(page.locator('#editor .notice')).toBeHidden();
  expect(consoleErrors).toEqual([]);
});

test('a trial left open by a page that died is held back on the next load', async ({ page, consoleErrors }) => {
  await openLab(page, 'technique=triplanar&t=2&size=320x180&gui=0');
  const shipped = await captureCanvas(page);
  await page.evaluate(() => {
    localStorage.setItem('texture-lab:edit:techniques/triplanar.glsl', JSON.stringify({ text: 'void mainImage(out vec4 c, in vec2 p) { c = vec4(0.0, 1.0, 0.0, 1.0); }', base: '' }));
    localStorage.setItem('texture-lab:trial', JSON.stringify(['techniques/triplanar.glsl']));
  });
  await page.reload();
  await waitForLab(page);
  expect(meanAbsDiff(shipped, await captureCanvas(page))).toBe(0);
  await expect(page.locator('#warnings')).toContainText('safe mode');
  expect(consoleErrors).toEqual([]);
});
