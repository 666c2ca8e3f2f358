// Hot reload through the dev server: saving a technique or library file swaps the program without
// a page reload, keeping time and parameters; a broken save shows file, line and message while the
// last good frame stays; restoring recovers. This spec rewrites files under shaders/ and puts them
// back; the config runs it alone, after every other spec.
import { existsSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import type { Page } from '@playwright/test';
import { captureCanvas, expect, meanAbsDiff, openLab, test, typeAtEndOfLine, version, waitForLab } from './fixtures';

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

const errors = (page: Page) => page.evaluate(() => window.lab?.errors() ?? []);

/** Insert `line` so that it becomes line number `at` (1-based) of the file. */
function withLineAt(text: string, at: number, line: string): string {
  const lines = text.split('\n');
  lines.splice(at - 1, 0, line);
  return lines.join('\n');
}

test('every shader file comes in one module: a new file joins the page\'s sources, a deleted one leaves (twice, with no page reload), and a reload reads a saved file\'s new text', async ({ page, consoleErrors }) => {
  test.setTimeout(120_000);
  const NEW = 'shaders/lib/common/e2e-new-file.glsl';
  try {
    await openLab(page, 'technique=triplanar&size=480x270&gui=0');
    // the page asked for one shader module, not one per file
    const modules = await page.evaluate(() => performance.getEntriesByType('resource').map((e) => e.name).filter((n) => /\.glsl|shader-sources/.test(n)));
    expect(modules).toHaveLength(1);
    expect(modules[0]).toContain('virtual:shader-sources');
    await page.evaluate(() => {
      const w = window as unknown as { shaderPaths?: string[][] };
      w.shaderPaths = [];
      window.addEventListener('lab:shaders', (e) => w.shaderPaths?.push([...(e as CustomEvent<ReadonlyMap<string, string>>).detail.keys()]));
    });
    const last = () => page.evaluate(() => (window as unknown as { shaderPaths: string[][] }).shaderPaths.at(-1) ?? []);
    writeFileSync(NEW, '// a new file\n');
    await expect.poll(last, { timeout: 20_000 }).toContain('lib/common/e2e-new-file.glsl');
    rmSync(NEW);
    await expect.poll(async () => (await last()).includes('lib/common/e2e-new-file.glsl'), { timeout: 20_000 }).toBe(false);
    expect((await last()).length, 'the other files stay').toBeGreaterThan(40);
    // the same file again: it joins again, without a page reload (the listener above would be gone)
    writeFileSync(NEW, '// the new file again\n');
    await expect.poll(last, { timeout: 20_000 }).toContain('lib/common/e2e-new-file.glsl');
    rmSync(NEW);
    await expect.poll(async () => (await last()).includes('lib/common/e2e-new-file.glsl'), { timeout: 20_000 }).toBe(false);
    // a saved file, then a page load: the module is served with the new text
    const src = readFileSync(TECH, 'utf8');
    write(TECH, src.replace(/^(\s*fragColor = [^\n]*;)$/m, '$1\n    // saved before the reload'));
    await page.waitForTimeout(500);
    await openLab(page, 'technique=triplanar&size=480x270&gui=0');
    const text = await page.evaluate(() => window.lab?.source() ?? '');
    expect(text).toContain('// saved before the reload');
  } finally {
    if (existsSync(NEW)) rmSync(NEW);
  }
  expect(consoleErrors).toEqual([]);
});

test('the app comes as one bundled module; a TypeScript save rebuilds it and reloads the page, one that does not build keeps the page and says why', async ({ page, consoleErrors }) => {
  test.setTimeout(120_000);
  const MAIN = 'src/main.ts';
  await openLab(page, 'technique=triplanar&size=480x270&gui=0');
  const scripts = await page.evaluate(() => performance.getEntriesByType('resource').map((e) => new URL(e.name).pathname).filter((p) => /\.(ts|js)$/.test(p)));
  expect(scripts).toContain('/@lab/main.js');
  // the sources module (preloaded beside the bundle) and its imports came once each
  const preloaded = await page.evaluate(() => performance.getEntriesByType('resource').map((e) => new URL(e.name).pathname).filter((p) => /sources\.ts|shader-sources|routes\.ts/.test(p)));
  expect(preloaded.sort()).toEqual(['/@id/__x00__virtual:shader-sources', '/src/dev-server/routes.ts', '/src/shaders/sources.ts']);
  // with gui=0 the editor's chunk (CodeMirror) is never loaded
  expect(scripts.filter((p) => p.includes('editor'))).toEqual([]);
  // from src/ only the kept module (the shader sources, with their HMR) and what it imports
  expect(scripts.filter((p) => p.startsWith('/src/')).sort()).toEqual(['/src/dev-server/routes.ts', '/src/shaders/sources.ts']);
  const mark = () => page.evaluate(() => (window as unknown as { marker?: number }).marker);
  await page.evaluate(() => {
    (window as unknown as { marker: number }).marker = 7; // gone if the page reloads
  });
  const src = readFileSync(MAIN, 'utf8');
  // a save that does not build: the page stays (no reload), Vite's overlay names the file
  write(MAIN, `${src}\nconst = ;\n`);
  await expect(page.locator('vite-error-overlay')).toBeAttached({ timeout: 20_000 });
  expect(await page.locator('vite-error-overlay').evaluate((e) => e.shadowRoot?.textContent ?? '')).toContain('main.ts');
  expect(await mark()).toBe(7);
  // a save that builds: a new bundle and a reload that runs it
  const rebuilt = page.waitForEvent('console', { predicate: (m) => m.text() === 'e2e: bundle rebuilt', timeout: 30_000 });
  write(MAIN, `${src}\nconsole.debug('e2e: bundle rebuilt');\n`);
  await rebuilt;
  await waitForLab(page);
  expect(await mark()).toBeUndefined();
  expect(await errors(page)).toEqual([]);
  // put main.ts back here and wait for that rebuild's reload, so it cannot reach the next test
  await page.evaluate(() => {
    (window as unknown as { marker: number }).marker = 8;
  });
  // wait for the page's load event, not by polling the marker: a poll's evaluate that meets the
  // navigation throws 'Execution context was destroyed' (seen once in CI, stop 23)
  const reloaded = page.waitForEvent('load', { timeout: 30_000 });
  restoreAll();
  await reloaded;
  await waitForLab(page);
  expect(await mark()).toBeUndefined();
  expect(consoleErrors).toEqual([]);
});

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

  // 1. a changed technique file: new pixels, no reload, same time and parameters. It is saved twice
  //    20 ms apart, a broken version then the fixed one: the file watcher drops the second change
  //    inside its 50 ms throttle, and the dev server's late-save guard must report it (the page may
  //    not stay on the broken save)
  write(TECH, withLineAt(techSrc, 12, '    float broken = ;'));
  await new Promise((r) => setTimeout(r, 20));
  write(TECH, techSrc.replace(/^(\s*fragColor = [^\n]*;)$/m, '$1\n    fragColor.rgb = 1.0 - fragColor.rgb;'));
  await expect.poll(() => version(page), { timeout: 20_000 }).toBeGreaterThan(v0);
  expect(await errors(page)).toEqual([]);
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
  await expect.poll(() => errors(page), { timeout: 20_000 }).toEqual([]);
  const libLine = 19;
  write(LIB, withLineAt(libSrc, libLine, '    vec3 oops = undefinedThing;'));
  await expect(page.locator('#errors')).toContainText(`lib/sample/triplanar.glsl:${libLine}`, { timeout: 20_000 });
  const libErr = (await errors(page))[0];
  expect(libErr).toMatchObject({ file: 'lib/sample/triplanar.glsl', line: libLine });
  expect(libErr?.message).toContain('undefinedThing');

  // 4. a missing include: reported at the including file and line (one change at a time)
  write(LIB, libSrc);
  await expect.poll(() => errors(page), { timeout: 20_000 }).toEqual([]);
  const inc = techSrc.split('\n').findIndex((l) => l.includes('#include "../lib/sample/triplanar.glsl"')) + 1;
  write(TECH, techSrc.replace('#include "../lib/sample/triplanar.glsl"', '#include "../lib/sample/missing.glsl"'));
  await expect.poll(async () => (await errors(page))[0]?.message ?? '', { timeout: 20_000 }).toContain('not found');
  expect((await errors(page))[0]).toMatchObject({ file: 'techniques/triplanar.glsl', line: inc });

  // 5. an include cycle: reported, nothing breaks
  write(TECH, techSrc);
  await expect.poll(() => errors(page), { timeout: 20_000 }).toEqual([]);
  write(LIB, `${libSrc}\n#include "../../techniques/triplanar.glsl"\n`);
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

test.describe('with browser edits', () => {
  test.use({ viewport: { width: 1400, height: 800 } });

  test('a disk change keeps the browser edit and offers the disk version; save to disk writes the file', async ({ page, consoleErrors }) => {
    test.setTimeout(120_000);
    const techSrc = readFileSync(TECH, 'utf8');
    originals.set(TECH, techSrc); // the save-to-disk step writes it through the dev server
    await openLab(page, 'technique=triplanar&t=2&size=320x180');
    const line = techSrc.split('\n').findIndex((l) => l.trim().startsWith('fragColor = ')) + 1;
    const v0 = await version(page);
    await typeAtEndOfLine(page, line, ' fragColor.rgb *= 0.25;');
    await expect.poll(() => version(page)).toBeGreaterThan(v0);
    await page.evaluate(() => window.lab?.set({}));
    const mine = await captureCanvas(page);

    // the file changes on disk: my edit stays on screen, a notice offers the disk version
    write(TECH, techSrc.replace('fragColor = sceneColorNormal(h, albedo, nor);', 'fragColor = sceneColorNormal(h, albedo, nor).gbra;'));
    await expect(page.locator('#editor .notice')).toContainText('techniques/triplanar.glsl changed on disk', { timeout: 20_000 });
    await page.evaluate(() => window.lab?.set({}));
    expect(meanAbsDiff(mine, await captureCanvas(page)), 'browser edit still renders').toBe(0);
    await expect(page.locator('#editor .cm-content')).toContainText('fragColor.rgb *= 0.25;');
    const v1 = await version(page);
    await page.getByRole('button', { name: 'load disk version' }).click();
    await expect(page.locator('#editor .cm-content')).toContainText('sceneColorNormal(h, albedo, nor).gbra;');
    await expect.poll(() => version(page)).toBeGreaterThan(v1);
    await expect(page.locator('#editor .notice')).toBeHidden();

    // edit again, then save to disk: the file on disk is the editor's text, the mark goes away
    await typeAtEndOfLine(page, line, ' // saved from the browser');
    await expect(page.locator('#editor .tab.active')).toContainText('●');
    await page.getByRole('button', { name: 'save to disk' }).click();
    await expect.poll(() => readFileSync(TECH, 'utf8'), { timeout: 20_000 }).toContain('// saved from the browser');
    await expect(page.locator('#editor .tab.active')).not.toContainText('●', { timeout: 20_000 });
    expect(await errors(page)).toEqual([]);
    expect(consoleErrors).toEqual([]);
  });
});
