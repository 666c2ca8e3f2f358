// The app shell: sliders change pixels, bad URLs warn and render the default, time controls work,
// the automation API behaves as documented.
import { SMALL, captureCanvas, expect, expectRendered, meanAbsDiff, openLab, test } from './fixtures';

test('moving a slider changes the pixels', async ({ page, consoleErrors }) => {
  await openLab(page, `technique=triplanar&t=2&size=480x270`);
  const before = await captureCanvas(page);
  // drag the real lil-gui slider for k all the way left
  const row = page.locator('.lil-gui .lil-controller', { hasText: 'blend sharpness k' });
  const slider = row.locator('.lil-slider');
  const box = await slider.boundingBox();
  if (!box) throw new Error('no k slider');
  await page.mouse.move(box.x + box.width * 0.5, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x - 20, box.y + box.height / 2, { steps: 5 }); // past the left end: the minimum, whatever the panel's width
  await page.mouse.up();
  await expect.poll(() => page.evaluate(() => window.lab?.state().params.k)).toBeLessThan(3);
  await page.evaluate(() => window.lab?.set({}));
  const after = await captureCanvas(page);
  expect(meanAbsDiff(before, after)).toBeGreaterThan(0.5);
  await expect(page).toHaveURL(/k=1/);
  // the panel's technique picker moves the address bar too: a reload or a shared link keeps it
  await page.locator('.lil-gui .lil-controller', { hasText: 'technique' }).first().locator('select').selectOption({ label: 'Biplanar mapping' });
  await expect(page).toHaveURL(/technique=biplanar(&|$)/);
  // the panel keeps its order: the technique's folders rebuilt, "Save PNG & record" still last
  expect((await page.locator('#panel .lil-title').allTextContents()).at(-1)).toBe('Save PNG & record');
  await page.reload();
  await page.evaluate(() => window.lab?.ready);
  expect(await page.evaluate(() => window.lab?.state().technique)).toBe('biplanar');
  expect(consoleErrors).toEqual([]);
});

test('an invalid URL value shows a warning and renders the default', async ({ page, consoleErrors }) => {
  await openLab(page, `technique=triplanar&t=2&k=banana&view=sideways&${SMALL}`);
  await expectRendered(page);
  const warnings = page.locator('#warnings');
  await expect(warnings).toBeVisible();
  await expect(warnings).toContainText('k: "banana" is not a number; using 8');
  await expect(warnings).toContainText('view: "sideways"');
  // the address bar now says what runs: the refused values are gone from it
  await expect(page).not.toHaveURL(/banana|sideways/);
  await expect(page).toHaveURL(/technique=triplanar/);
  const state = await page.evaluate(() => window.lab?.state());
  expect(state?.params).toMatchObject({ k: 8, view: 'shaded' });
  // and it is the same image as the clean default URL
  const withWarning = await captureCanvas(page);
  await openLab(page, `technique=triplanar&t=2&${SMALL}`);
  expect(meanAbsDiff(withWarning, await captureCanvas(page))).toBeLessThan(0.01);
  expect(consoleErrors).toEqual([]);
});

test('an unknown technique warns and shows the default technique', async ({ page, consoleErrors }) => {
  await openLab(page, `technique=<img src=x onerror=alert(1)>&t=1&${SMALL}`);
  await expectRendered(page);
  await expect(page.locator('#warnings')).toContainText('does not exist');
  expect(await page.locator('#warnings img').count()).toBe(0); // shown as text, not HTML
  expect(await page.evaluate(() => window.lab?.state().technique)).toBe('triplanar');
  expect(consoleErrors).toEqual([]);
});

test('t freezes time; lab.set changes time, params and pause state and resolves after the frame', async ({ page, consoleErrors }) => {
  await openLab(page, `technique=triplanar&t=3&${SMALL}`);
  const s0 = await page.evaluate(() => window.lab?.state());
  expect(s0).toMatchObject({ technique: 'triplanar', time: 3, paused: true, size: { width: 480, height: 270 } });
  await page.waitForTimeout(300);
  expect(await page.evaluate(() => window.lab?.state().time)).toBe(3);
  const a = await captureCanvas(page);
  const s1 = await page.evaluate(() => window.lab?.set({ time: 40, params: { k: 2 } }));
  expect(s1).toMatchObject({ time: 40, paused: true, params: { k: 2, view: 'shaded' } });
  expect(meanAbsDiff(a, await captureCanvas(page))).toBeGreaterThan(0.2);
  const s2 = await page.evaluate(() => window.lab?.set({ paused: false }));
  expect(s2?.paused).toBe(false);
  await expect.poll(() => page.evaluate(() => window.lab?.state().time ?? 0)).toBeGreaterThan(40);
  expect(consoleErrors).toEqual([]);
});

test('lab.techniques lists every technique with its parameters; lab.set warns on bad values', async ({ page, consoleErrors }) => {
  await openLab(page, `t=1&${SMALL}`);
  const list = await page.evaluate(() => window.lab?.techniques());
  expect(list?.map((t) => t.slug)).toContain('triplanar');
  const tri = list?.find((t) => t.slug === 'triplanar');
  expect(tri?.params.find((p) => p.name === 'k')).toMatchObject({ min: 1, max: 128, default: 8 });
  await page.evaluate(() => window.lab?.set({ params: { k: 999, nonsense: 1 } }));
  expect(await page.evaluate(() => window.lab?.state().params.k)).toBe(128);
  const warnings = await page.evaluate(() => window.lab?.warnings());
  expect(warnings?.join('\n')).toMatch(/clamped to 128/);
  expect(warnings?.join('\n')).toMatch(/nonsense/);
  await expectRendered(page);
  expect(consoleErrors).toEqual([]);
});

test('mouse drag orbits the camera and the wheel zooms', async ({ page, consoleErrors }) => {
  await openLab(page, `technique=triplanar&t=1&${SMALL}`);
  const before = await page.evaluate(() => window.lab?.state().params);
  const box = await page.locator('#view').boundingBox();
  if (!box) throw new Error('no canvas');
  await page.mouse.move(box.x + 200, box.y + 130);
  await page.mouse.down();
  await page.mouse.move(box.x + 260, box.y + 150, { steps: 4 });
  await page.mouse.up();
  await page.mouse.wheel(0, 200);
  await expect.poll(() => page.evaluate(() => window.lab?.state().params.dist)).not.toBe(before?.dist);
  const after = await page.evaluate(() => window.lab?.state().params);
  expect(after?.yaw).not.toBe(before?.yaw);
  expect(after?.pitch).not.toBe(before?.pitch);
  // at most three decimals, as the panel and the address bar show them (a wheel step gave 5.556136655112884)
  for (const k of ['yaw', 'pitch', 'dist']) expect(String(after?.[k]), k).toMatch(/^-?\d+(\.\d{1,3})?$/);
  await expectRendered(page);
  expect(consoleErrors).toEqual([]);
});

test('a broken image file gets a clear message and the channel keeps working', async ({ page, consoleErrors }) => {
  await openLab(page, `technique=triplanar&t=1&${SMALL}`);
  const before = await captureCanvas(page);
  await page.locator('input[type=file]').setInputFiles({ name: 'broken.png', mimeType: 'image/png', buffer: Buffer.from('not a png at all') });
  await expect(page.locator('#warnings')).toContainText('broken.png: could not decode');
  await page.evaluate(() => window.lab?.set({}));
  expect(meanAbsDiff(before, await captureCanvas(page))).toBeLessThan(0.01);
  expect(consoleErrors).toEqual([]);
});

test('a user image loads into a channel; the panel names it and leads back; links and exports say they cannot carry it', async ({ page, consoleErrors }) => {
  await openLab(page, 'technique=triplanar&t=1&size=480x270');
  const before = await captureCanvas(page);
  const fs = await import('node:fs');
  const checker = { name: 'checker.png', mimeType: 'image/png', buffer: fs.readFileSync('public/textures/uv-checker.png') };
  await page.locator('input[type=file]').setInputFiles(checker);
  await expect.poll(async () => meanAbsDiff(before, await captureCanvas(page))).toBeGreaterThan(2);
  const panel = page.locator('#panel');
  await expect(panel).toContainText('iChannel0: checker.png (load another…)');
  // a share link names the channel's texture: it says so
  await panel.getByText('copy share link').click();
  await expect(page.locator('#warnings')).toContainText('A share link cannot carry your image checker.png on iChannel0: it names stones there');
  await page.keyboard.press('Escape'); // the link's dialog, where the clipboard is refused
  // the way back to the channel's texture
  await panel.getByText('iChannel0: back to stones').click();
  await page.evaluate(() => window.lab?.set({}));
  expect(meanAbsDiff(before, await captureCanvas(page))).toBe(0);
  await expect(panel).toContainText('iChannel0: load image…');
  // picking another texture replaces a loaded image as well
  await page.locator('input[type=file]').setInputFiles(checker);
  await expect(panel).toContainText('iChannel0: checker.png');
  await page.evaluate(() => window.lab?.set({ params: { ch0: 'bricks' } }));
  await expect(panel).toContainText('iChannel0: load image…');
  await page.evaluate(() => window.lab?.set({ params: { ch0: 'stones' } }));
  expect(meanAbsDiff(before, await captureCanvas(page))).toBe(0);
  await expectRendered(page);
  expect(consoleErrors).toEqual([]);
});

test('a browser without WebGL2 gets a clear message instead of a blank page', async ({ page }) => {
  await page.addInitScript(() => {
    const orig = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, id: string, ...rest: unknown[]) {
      return id === 'webgl2' ? null : (orig as (...a: unknown[]) => unknown).call(this, id, ...rest);
    } as typeof orig;
  });
  await page.goto('/?technique=triplanar');
  await expect(page.locator('#fatal')).toBeVisible();
  await expect(page.locator('#fatal')).toContainText('WebGL2 is not available');
  expect(await page.evaluate(() => window.lab)).toBeUndefined();
});

test('iMouse follows Shadertoy: pixels from bottom-left, z > 0 while pressed, negative after release', async ({ page, consoleErrors }) => {
  await openLab(page, `technique=triplanar&t=1&${SMALL}`);
  const box = await page.locator('#view').boundingBox();
  if (!box) throw new Error('no canvas');
  const mouse = () => page.evaluate(() => window.lab?.mouse());
  expect(await mouse()).toEqual([0, 0, 0, 0]);
  await page.mouse.move(box.x + 100, box.y + 70);
  await page.mouse.down();
  // the click frame: w > 0 only then; |zw| is where the click started, y measured from the bottom
  expect(await mouse()).toEqual([100, 200, 100, 200]);
  await page.mouse.move(box.x + 140, box.y + 90, { steps: 2 });
  await page.evaluate(() => window.lab?.set({})); // a frame passes
  expect(await mouse()).toEqual([140, 180, 100, -200]);
  await page.mouse.up();
  expect(await mouse()).toEqual([140, 180, -100, -200]);
  expect(consoleErrors).toEqual([]);
});
