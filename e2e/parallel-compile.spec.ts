// The background compile path (KHR_parallel_shader_compile) in the running page. SwiftShader's
// context has no such extension, so the page is given one: getExtension() answers for it and
// COMPLETION_STATUS_KHR reads "not done" while the test holds a gate shut. Everything else is the
// real context: the compile and link are real, only their completion is held back, as a slow
// driver would. While held, the old program must keep drawing; released, the new one swaps in; a
// compile error that comes back that way is reported at its file and line.
import type { Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { expect, openLab, test, version } from './fixtures';

const FILE = 'techniques/triplanar.glsl';
const source = readFileSync(`shaders/${FILE}`, 'utf8');

interface Gate {
  /** Background compiles report done only while this is true. */
  open: boolean;
  /** Draw calls on the page's own canvas so far. */
  draws: number;
}

test.beforeEach(async ({ page }) => {
  await page.addInitScript(() => {
    const gate: Gate = { open: true, draws: 0 };
    (window as unknown as { __gate: Gate }).__gate = gate;
    const P = WebGL2RenderingContext.prototype;
    const COMPLETION_STATUS_KHR = 0x91b1;
    const ext = Object.freeze({ COMPLETION_STATUS_KHR, MAX_SHADER_COMPILER_THREADS_KHR: 0x91b0, maxShaderCompilerThreadsKHR: () => {} });
    const getExtension = P.getExtension;
    P.getExtension = function (this: WebGL2RenderingContext, name: string) {
      return name === 'KHR_parallel_shader_compile' ? ext : getExtension.call(this, name);
    } as typeof P.getExtension;
    const getProgramParameter = P.getProgramParameter;
    P.getProgramParameter = function (this: WebGL2RenderingContext, p: WebGLProgram, pname: number) {
      return pname === COMPLETION_STATUS_KHR ? gate.open : getProgramParameter.call(this, p, pname);
    };
    const drawArrays = P.drawArrays;
    P.drawArrays = function (this: WebGL2RenderingContext, ...a: Parameters<typeof P.drawArrays>) {
      if ((this.canvas as HTMLCanvasElement).id === 'view') gate.draws++;
      drawArrays.apply(this, a);
    };
  });
});

const gate = (page: Page) => page.evaluate(() => (window as unknown as { __gate: Gate }).__gate);
const shut = (page: Page, open: boolean) => page.evaluate((o) => void ((window as unknown as { __gate: Gate }).__gate.open = o), open);
/** Start lab.edit without waiting for it (its promise waits for the compile); it resolves into window.__edited. */
const startEdit = (page: Page, text: string) =>
  page.evaluate((t) => {
    const w = window as unknown as { __edited?: boolean };
    w.__edited = false;
    void window.lab?.edit('techniques/triplanar.glsl', t).then(() => (w.__edited = true));
  }, text);
const edited = (page: Page) => page.evaluate(() => (window as unknown as { __edited?: boolean }).__edited === true);
/** Mean RGB of the canvas centre (10x10 pixels). */
const centre = (page: Page) =>
  page.evaluate(() => {
    const p = window.lab?.pixels();
    if (!p) throw new Error('no lab');
    const rgb = [0, 0, 0];
    for (let y = -5; y < 5; y++)
      for (let x = -5; x < 5; x++) {
        const i = 4 * ((Math.floor(p.height / 2) + y) * p.width + Math.floor(p.width / 2) + x);
        for (let c = 0; c < 3; c++) rgb[c]! += (p.data[i + c] ?? 0) / 100;
      }
    return rgb;
  });

test('a compile in flight keeps the old program drawing and swaps when done; its error comes back at file and line', async ({ page, consoleErrors }) => {
  test.setTimeout(120_000);
  await openLab(page, 'technique=triplanar&t=1&size=320x180&gui=0');
  const info = await page.evaluate(() => window.lab?.compileInfo());
  expect(info?.parallel, 'the page sees the (given) extension').toBe(true);
  const v0 = await version(page);
  const old = await centre(page);

  // 1. an edit that paints the frame red, its compile held: the old program keeps drawing
  await shut(page, false);
  await startEdit(page, source.replace(/^(\s*fragColor = [^\n]*;)$/m, '$1\n    fragColor = vec4(1.0, 0.0, 0.0, 1.0);'));
  await expect.poll(() => page.evaluate(() => window.lab?.compileInfo().compiling)).toBe(true);
  const drawsBefore = (await gate(page)).draws;
  await page.waitForTimeout(1500);
  expect((await gate(page)).draws - drawsBefore, 'frames keep coming while it compiles').toBeGreaterThan(3);
  expect(await version(page), 'no swap before the compile is done').toBe(v0);
  expect(await edited(page), 'lab.edit waits for the frame that shows the edit').toBe(false);
  expect(await centre(page), 'the old image').toEqual(old);

  // released: the new program swaps in, lab.edit resolves with its frame
  await shut(page, true);
  await expect.poll(() => edited(page), { timeout: 30_000 }).toBe(true);
  expect(await version(page)).toBeGreaterThan(v0);
  expect(await page.evaluate(() => window.lab?.compileInfo().compiling)).toBe(false);
  const red = await centre(page);
  expect(red[0], 'red').toBeGreaterThan(250);
  expect(Math.max(red[1]!, red[2]!)).toBeLessThan(5);

  // 2. a broken edit, held: nothing reported yet, red keeps drawing; released: file and line
  const v1 = await version(page);
  const brokenLine = 12;
  const lines = source.split('\n');
  lines.splice(brokenLine - 1, 0, '    float broken = ;');
  await shut(page, false);
  await startEdit(page, lines.join('\n'));
  await expect.poll(() => page.evaluate(() => window.lab?.compileInfo().compiling)).toBe(true);
  expect(await page.evaluate(() => window.lab?.errors())).toEqual([]);
  await shut(page, true);
  await expect.poll(() => edited(page), { timeout: 30_000 }).toBe(true);
  const errs = await page.evaluate(() => window.lab?.errors() ?? []);
  expect(errs[0]).toMatchObject({ file: FILE, line: brokenLine });
  await expect(page.locator('#errors')).toContainText(`${FILE}:${brokenLine}`);
  expect(await version(page), 'the failed compile swaps nothing in').toBe(v1);
  expect(await centre(page), 'the last good program (red) keeps drawing').toEqual(red);

  await page.evaluate(() => window.lab?.revert('techniques/triplanar.glsl'));
  expect(consoleErrors).toEqual([]);
});
