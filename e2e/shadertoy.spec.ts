// Fork into Shadertoy and back: every technique's export renders, in a page with nothing of the
// app, the image the app shows; importing the export gives it again; bad imports are refused.
import type { Page } from '@playwright/test';
import { SHADERTOY_HEADER } from '../src/shaders/prelude';
import { TECHNIQUES, findTechnique } from '../src/techniques';
import { renderBare } from './bare-render';
import { captureCanvas, expect, expectRendered, openLab, test, waitForLab } from './fixtures';

const W = 320;
const H = 180;
const T = 2;
const QUERY = (slug: string) => `technique=${slug}&t=${T}&aniso=1&size=${W}x${H}&gui=0`;

/** Per-channel differences: mean, and the share of values off by more than 2 levels. */
function compare(a: readonly number[], b: readonly number[]): { mean: number; off: number } {
  let sum = 0;
  let off = 0;
  for (let i = 0; i < a.length; i++) {
    if (i % 4 === 3) continue;
    const d = Math.abs((a[i] ?? 0) - (b[i] ?? 0));
    sum += d;
    if (d > 2) off++;
  }
  const n = (a.length / 4) * 3;
  return { mean: sum / n, off: off / n };
}

async function bareRender(page: Page, ex: { code: string; channels: { channel: number; texture: string; filter: string; vflip: boolean }[] }): Promise<number[]> {
  const bare = await page.context().newPage();
  await bare.goto('/e2e/bare.html');
  const px = await bare.evaluate(renderBare, { header: SHADERTOY_HEADER, code: ex.code, channels: ex.channels, width: W, height: H, time: T });
  await bare.close();
  return Array.from(px);
}

/** Options beyond the defaults whose code paths the export must carry too (query parameters). */
const VARIANTS: readonly (readonly [string, string])[] = [
  ['triplanar', 'derivatives=cone'],
  ['ray-differentials', 'left=same&derivatives=cone'],
  ...['naive', 'udn', 'whiteout', 'rnm'].flatMap((m) => [['triplanar', `normals=${m}`] as const, ['biplanar', `normals=${m}&view=normals`] as const]),
];

for (const [slug, extra] of [...TECHNIQUES.map((t) => [t.slug, ''] as const), ...VARIANTS]) {
  test(`${slug}${extra ? ` ${extra}` : ''}: the exported code renders the app's image in a bare page`, async ({ page, consoleErrors }) => {
    await openLab(page, `${QUERY(slug)}${extra ? `&${extra}` : ''}`);
    await expectRendered(page);
    const app = await captureCanvas(page);
    const ex = await page.evaluate(() => window.lab?.exportShadertoy());
    if (!ex) throw new Error('no export');
    expect(ex.channels.length).toBeGreaterThan(0);
    for (const c of ex.channels) expect(c).toMatchObject({ filter: 'mipmap', wrap: 'repeat', vflip: true, texture: expect.stringMatching(/^http.*\/textures\/.+\.png$/) });
    if (/normals=(?!none)/.test(extra)) {
      // the normal map has its own channel, which the export names (Shadertoy has none built in)
      expect(ex.channels).toContainEqual(expect.objectContaining({ channel: 1, texture: expect.stringMatching(/\/textures\/stones-normal\.png$/) }));
      expect(ex.code).toMatch(/\/\/ {3}iChannel1: .*stones-normal\.png/);
    }
    const bare = await bareRender(page, ex);
    const t = findTechnique(slug);
    if (!t) throw new Error(`no ${slug}`);
    if (t.shadertoyForm) {
      // another form than the lab's (its data cannot be loaded there): it compiles under Shadertoy's
      // header and renders the same scene, close to the lab's image but not equal to it
      expect(ex.code).toContain(`Exported instead, the closest faithful form: ${t.shadertoyForm.name}`);
      const d = compare(app, bare);
      console.log(`${t.slug}: exported ${t.shadertoyForm.file}: mean |app - bare| ${d.mean.toFixed(3)}`);
      expect(d.mean, 'the same scene and textures').toBeLessThan(12);
      expect(d.mean, 'but not the lab technique itself').toBeGreaterThan(0.05);
      expect(consoleErrors).toEqual([]);
      return;
    }
    const d = compare(app, bare);
    expect(d.mean, `mean |app - bare| = ${d.mean.toFixed(4)}, ${(d.off * 100).toFixed(3)}% off by > 2`).toBeLessThan(0.05);
    expect(d.off).toBeLessThan(0.001);
    expect(consoleErrors).toEqual([]);
  });
}

test('importing the exported JSON gives the same image again (round trip)', async ({ page, consoleErrors }) => {
  await openLab(page, QUERY('triplanar'));
  const original = await captureCanvas(page);
  const ex = await page.evaluate(() => window.lab?.exportShadertoy());
  const slug = await page.evaluate((json) => window.lab?.importShadertoy(json), ex?.json ?? '');
  expect(slug).toMatch(/^user-/);
  await page.evaluate(() => window.lab?.set({ params: { aniso: 1 } }));
  const state = await page.evaluate(() => window.lab?.state());
  expect(state?.technique).toBe(slug);
  const d = compare(original, await captureCanvas(page));
  expect(d.mean, `round trip mean diff ${d.mean}`).toBeLessThan(0.05);
  // kept like any edit: still there after a reload
  await openLab(page, `technique=${slug}&t=${T}&aniso=1&size=${W}x${H}&gui=0`);
  expect(await page.evaluate(() => window.lab?.state().technique)).toBe(slug);
  expect(compare(original, await captureCanvas(page)).mean).toBeLessThan(0.05);
  expect(consoleErrors).toEqual([]);
});

test('a Shadertoy JSON with a Common part imports and runs at once; so does plain code', async ({ page, consoleErrors }) => {
  await openLab(page, QUERY('triplanar'));
  const json = JSON.stringify({
    Shader: {
      info: { name: 'Gradient test' },
      renderpass: [
        { type: 'common', code: 'vec3 tint(vec2 uv) { return vec3(uv, 0.5 + 0.5 * sin(iTime)); }' },
        { type: 'image', code: 'void mainImage(out vec4 o, in vec2 p) { vec2 uv = p / iResolution.xy; o = vec4(tint(uv) * texture(iChannel0, uv).rgb, 1.0); }', inputs: [{ ctype: 'texture', channel: 0, src: '/media/a/ad56fba948dfba9ae698198c109e71f118a54d209c0ea50d77ea546abad89c57.png' }] },
      ],
    },
  });
  const slug = await page.evaluate((j) => window.lab?.importShadertoy(j), json);
  expect(slug).toBe('user-gradient-test');
  await expectRendered(page);
  expect(await page.evaluate(() => window.lab?.state().params.ch0)).toBe('stones');
  const plain = await page.evaluate(() => window.lab?.importShadertoy('void mainImage(out vec4 o, in vec2 p) { o = vec4(p / iResolution.xy, 0.2, 1.0); }'));
  expect(plain).toBe('user-imported-shader');
  const s = await expectRendered(page);
  expect(s.mean).toBeGreaterThan(50);
  // a channel bound to another of Shadertoy's textures: the import runs with the binding it names
  // (not the texture the technique before it had on that channel)
  const abstract = JSON.stringify({ Shader: { info: { name: 'Abstract test' }, renderpass: [{ type: 'image', code: 'void mainImage(out vec4 o, in vec2 p) { o = texture(iChannel0, p / iResolution.xy); }', inputs: [{ ctype: 'texture', channel: 0, src: '/media/a/52d2a8f514c4fd2d9866587f4d7b2a5bfa1a11a0e772077d7682deb8b3b517e5.jpg' }] }] } });
  await page.evaluate(() => window.lab?.set({ technique: 'triplanar', params: { ch0: 'stones' } }));
  await page.evaluate((j) => window.lab?.importShadertoy(j), abstract);
  const said = await page.locator('#warnings').textContent();
  const bound = await page.evaluate(() => window.lab?.state().params.ch0);
  expect(bound).not.toBe('stones');
  expect(said).toContain(`iChannel0 ← ${String(bound)}`);
  expect(consoleErrors).toEqual([]);
});

const BAD: [string, string][] = [
  ['truncated JSON', '{"Shader": {"renderpass": [{"type": "image", "code": "void mainIm'],
  ['wrong types', '{"renderpass": {"code": 1}}'],
  ['empty code', '{"renderpass": [{"type": "image", "code": ""}]}'],
  ['code that does not compile', 'void mainImage(out vec4 o, in vec2 p) { o = vec4(undefinedThing); }'],
  ['a huge file', `void mainImage(out vec4 o, in vec2 p) { o = vec4(1.0); }\n//${'x'.repeat(1_200_000)}`],
  ['a multipass shader', '[{"renderpass": [{"type": "buffer", "name": "Buffer A", "code": "void mainImage(out vec4 o, in vec2 p){o=vec4(1);}"}, {"type": "image", "code": "void mainImage(out vec4 o, in vec2 p){o=vec4(1);}"}]}]'],
];

test('malformed imports get a clear message and leave the running technique untouched', async ({ page, consoleErrors }) => {
  await openLab(page, QUERY('triplanar'));
  const before = await captureCanvas(page);
  for (const [name, text] of BAD) {
    const msg = await page.evaluate((t) => window.lab?.importShadertoy(t).then(() => 'resolved', (e: Error) => e.message), text);
    expect(msg, name).not.toBe('resolved');
    expect(msg?.length, `${name}: ${msg}`).toBeGreaterThan(15);
    expect(await page.evaluate(() => window.lab?.state().technique), name).toBe('triplanar');
    expect(await page.evaluate(() => window.lab?.errors()), name).toEqual([]);
  }
  await page.evaluate(() => window.lab?.set({}));
  expect(compare(before, await captureCanvas(page)).mean).toBe(0);
  expect(await page.evaluate(() => window.lab?.techniques().filter((t) => t.slug.startsWith('user-')).length)).toBe(0);
  expect(consoleErrors).toEqual([]);
});

test('the import dialog shows the message for a bad paste', async ({ page, consoleErrors }) => {
  await openLab(page, `technique=triplanar&t=${T}&size=${W}x${H}`);
  await page.getByText('import from Shadertoy…').click();
  await page.locator('dialog textarea').fill('{"Shader": {"renderpass": 5}}');
  await page.locator('dialog').getByRole('button', { name: 'import' }).click();
  await expect(page.locator('dialog .message')).toContainText('renderpass');
  // code that does not compile: the warning over the canvas names the error too, not only "does not compile here:"
  await page.locator('dialog textarea').fill('void mainImage(out vec4 o, in vec2 p) { o = vec4(undefinedThing); }');
  await page.locator('dialog').getByRole('button', { name: 'import' }).click();
  await expect(page.locator('dialog .message')).toContainText('undefinedThing');
  await expect(page.locator('#warnings')).toContainText(/import failed: .*undefinedThing/);
  await page.locator('dialog').getByRole('button', { name: 'cancel' }).click();
  // the fetch heatmap's legend: its last swatch stands for the top of the scale and anything above it
  await page.evaluate(() => window.lab?.set({ params: { view: 'fetches' } }));
  await expect(page.locator('#legend')).toContainText('10 or more');
  await expectRendered(page);
  expect(consoleErrors).toEqual([]);
});

test('the dev-server write endpoint refuses paths outside shaders/ and cross-origin requests', async ({ page, request }) => {
  await openLab(page, QUERY('triplanar'));
  for (const path of ['../package.json', '../index.html.glsl', '/etc/passwd.glsl', 'lib/../../x.glsl', '..%2Fx.glsl', '%2e%2e/x.glsl', 'lib\\..\\..\\x.glsl']) {
    const r = await request.post('/__lab/save', { data: { path, content: 'x' } });
    expect(r.status(), path).toBe(403);
  }
  const cross = await request.post('/__lab/save', { data: { path: 'x.glsl', content: 'x' }, headers: { Origin: 'http://evil.example' } });
  expect(cross.status()).toBe(403);
  expect((await request.get('/__lab/save')).status()).toBe(405);
});

test.describe('the copy buttons', () => {
  test.use({ viewport: { width: 1400, height: 800 }, permissions: ['clipboard-read', 'clipboard-write'] });
  const clipboard = (page: Page) => page.evaluate(() => navigator.clipboard.readText());

  test('copy code and copy share link put the right text on the clipboard and say so; a refused clipboard shows the text instead', async ({ page, consoleErrors }) => {
    await openLab(page, 'technique=biplanar&k=24&t=1.5');
    await page.getByRole('button', { name: 'Shadertoy: copy code' }).click();
    await expect(page.locator('#toast')).toContainText('Shadertoy code copied to the clipboard');
    await expect(page.locator('#toast')).toContainText('Image tab');
    const code = await page.evaluate(() => window.lab?.exportShadertoy().code);
    expect(code).toContain('void mainImage');
    expect(await clipboard(page)).toBe(code);

    await page.getByRole('button', { name: 'copy share link' }).click();
    await expect(page.locator('#toast')).toContainText('Share link copied to the clipboard');
    const link = await clipboard(page);
    expect(link.startsWith(new URL(page.url()).origin)).toBe(true);
    await expect(page.locator('#toast')).toBeHidden({ timeout: 5_000 }); // it goes away by itself

    // the link opens the same technique, parameters and time in a fresh page
    const other = await page.context().newPage();
    await other.goto(link);
    await waitForLab(other);
    const s = await other.evaluate(() => window.lab?.state());
    expect(s?.technique).toBe('biplanar');
    expect(s?.params.k).toBe(24);
    expect(s?.time).toBe(1.5);
    await other.close();

    // where the browser refuses the clipboard, the text is shown selected in a dialog to copy by hand
    await page.evaluate(() => {
      navigator.clipboard.writeText = () => Promise.reject(new DOMException('denied', 'NotAllowedError'));
    });
    await page.getByRole('button', { name: 'Shadertoy: copy code' }).click();
    await expect(page.locator('dialog')).toContainText('Shadertoy code');
    expect(await page.locator('dialog textarea').inputValue()).toBe(code);
    await page.locator('dialog').getByRole('button', { name: 'close' }).click();
    await expect(page.locator('dialog')).toHaveCount(0);
    expect(consoleErrors).toEqual([]);
  });
});
