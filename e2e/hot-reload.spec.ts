// Hot reload through the dev server: saving a technique or library file swaps the program without
// a page reload, keeping time and parameters; a broken save shows file, line and message while the
// last good frame stays; restoring recovers. This spec rewrites files under shaders/ and puts them
// back; the config runs it alone, after every other spec.
import { readFileSync, writeFileSync } from 'node:fs';
import type { Page } from '@playwright/test';
import { captureCanvas, expect, meanAbsDiff, openLab, test } from './fixtures';

const TECH = 'shaders/techniques/triplanar.glsl';
const LIB = 'shaders/lib/sample/triplanar.glsl';
const originals = new Map<string, string>();

function write(path: string, text: string): void {
  if (!originals.has(path)) originals.set(path, readFileSync(path, 'utf8'));
  writeFileSync(path, text);
}
function restoreAll(): void {
  for (const [p, t] of originals) writeFileSync(p, t);
  originals.clear();
}
test.afterEach(restoreAll);

const version = (page: Page) => page.evaluate(() => window.lab?.programVersion() ?? -1);
const errors = (page: Page) => page.evaluate(() => window.lab?.errors() ?? []);

/** Insert `line` so that it becomes line number `at` (1-based) of the file. */
function withLineAt(text: string, at: number, line: string): string {
  const lines = text.split('\n');
  lines.splice(at - 1, 0, line);
  return lines.join('\n');
}

test('saving shader files hot-swaps the program, keeps state, and reports errors at the right file and line', async ({ page, consoleErrors }) => {
  test.setTimeout(180_000);
  await openLab(page, 'technique=triplanar&size=480x270&gui=0');
  await page.evaluate(() => {
    (window as unknown as { marker: number }).marker = 42; // gone if the page reloads
    return window.lab?.set({ params: { k: 20, yaw: 50 } });
  });
  await expect.poll(() => page.evaluate(() => window.lab?.state().time ?? 0)).toBeGreaterThan(0.5);
  await page.evaluate(() => window.lab?.set({ paused: true }));
  const before = await page.evaluate(() => window.lab?.state());
  const v0 = await version(page);
  const good = await captureCanvas(page);
  const techSrc = readFileSync(TECH, 'utf8');
  const libSrc = readFileSync(LIB, 'utf8');

  // 1. a changed technique file: new pixels, no reload, same time and parameters
  write(TECH, techSrc.replace('fragColor = sceneColor(h, albedo);', 'fragColor = sceneColor(h, albedo);\n    fragColor.rgb = 1.0 - fragColor.rgb;'));
  await expect.poll(() => version(page), { timeout: 20_000 }).toBeGreaterThan(v0);
  await page.evaluate(() => window.lab?.set({}));
  const inverted = await captureCanvas(page);
  expect(meanAbsDiff(good, inverted), 'inverted image differs').toBeGreaterThan(40);
  const after = await page.evaluate(() => ({ marker: (window as unknown as { marker?: number }).marker, s: window.lab?.state() }));
  expect(after.marker, 'no page reload').toBe(42);
  expect(after.s?.time).toBe(before?.time);
  expect(after.s?.params).toEqual(before?.params);

  // 2. a broken technique file: overlay names the file and line; the last good frame stays
  const brokenLine = 12;
  write(TECH, withLineAt(techSrc, brokenLine, '    float broken = ;'));
  await expect(page.locator('#errors')).toBeVisible({ timeout: 20_000 });
  await expect(page.locator('#errors')).toContainText(`techniques/triplanar.glsl:${brokenLine}`);
  expect((await errors(page))[0]).toMatchObject({ file: 'techniques/triplanar.glsl', line: brokenLine });
  await page.evaluate(() => window.lab?.set({}));
  expect(meanAbsDiff(inverted, await captureCanvas(page)), 'last good program keeps rendering').toBeLessThan(0.01);

  // 3. a broken included library file: the error points into the library file
  write(TECH, techSrc);
  const libLine = 19;
  write(LIB, withLineAt(libSrc, libLine, '    vec3 oops = undefinedThing;'));
  await expect(page.locator('#errors')).toContainText(`lib/sample/triplanar.glsl:${libLine}`, { timeout: 20_000 });
  const libErr = (await errors(page))[0];
  expect(libErr).toMatchObject({ file: 'lib/sample/triplanar.glsl', line: libLine });
  expect(libErr?.message).toContain('undefinedThing');

  // 4. a missing include: reported at the including file and line
  write(LIB, libSrc);
  const inc = techSrc.split('\n').findIndex((l) => l.includes('#include "../lib/sample/triplanar.glsl"')) + 1;
  write(TECH, techSrc.replace('#include "../lib/sample/triplanar.glsl"', '#include "../lib/sample/missing.glsl"'));
  await expect.poll(async () => (await errors(page))[0]?.message ?? '', { timeout: 20_000 }).toContain('not found');
  expect((await errors(page))[0]).toMatchObject({ file: 'techniques/triplanar.glsl', line: inc });

  // 5. an include cycle: reported, nothing breaks
  write(LIB, `${libSrc}\n#include "../../techniques/triplanar.glsl"\n`);
  write(TECH, techSrc);
  await expect.poll(async () => (await errors(page))[0]?.message ?? '', { timeout: 20_000 }).toContain('cycle');

  // 6. restore: errors clear, the original image is back
  restoreAll();
  await expect(page.locator('#errors')).toBeHidden({ timeout: 20_000 });
  expect(await errors(page)).toEqual([]);
  await page.evaluate(() => window.lab?.set({}));
  expect(meanAbsDiff(good, await captureCanvas(page))).toBeLessThan(0.01);
  expect(await page.evaluate(() => (window as unknown as { marker?: number }).marker)).toBe(42);
  expect(consoleErrors).toEqual([]);
});
