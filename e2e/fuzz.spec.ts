// Hostile and malformed input in the page: fuzzed URLs and share links loaded for
// real, imports through lab.importShadertoy, 1,000 image files through the channel loader. Every
// case: no page error, the page keeps drawing, a clear message for what was refused, and the view
// it refused to change unchanged (pixels and technique). The pure parsers get 1,000+ cases each in
// tests/fuzz/*.test.ts; here a bounded, seeded sample, because every page load and every compile
// costs real time on SwiftShader. The cases come from the same generators (tests/fuzz/cases.ts).
import { readFileSync } from 'node:fs';
import type { Page } from '@playwright/test';
import { PNG } from 'pngjs';
import { isUserTechniqueRecord } from '../src/app/user-techniques';
import { parseUrl } from '../src/app/url-state';
import { resolveIncludes } from '../src/shaders/includes';
import { decodeShare } from '../src/share';
import { parseShadertoy } from '../src/shadertoy/import';
import { TECHNIQUES, findTechnique } from '../src/techniques';
import { type FileCase, TINY_TEXTURED, imageCases, importCases, rawShareFragment, shareCases, urlCases } from '../tests/fuzz/cases';
import { MARKUP, rng } from '../tests/fuzz/gen';
import { shaderTexts } from '../src/dev-server/shader-sources';
import { expect, openLab, test } from './fixtures';

const Q = 'technique=triplanar&t=1&size=160x90&gui=0';
const ORIGIN = 'http://fuzz.invalid'; // only to resolve URLs in Node exactly as the page will
const READY_MS = 20_000;

/** FNV-1a of the canvas after a fresh frame: equal hashes, equal pixels. */
async function viewHash(page: Page): Promise<number> {
  return page.evaluate(async () => {
    await window.lab?.set({});
    const d = window.lab?.pixels().data ?? new Uint8Array();
    let h = 0x811c9dc5;
    for (const b of d) h = Math.imul(h ^ b, 16777619) >>> 0;
    return h;
  });
}

/** The page still draws: three animation frames and a lab.set({}) round trip, within a deadline. */
async function expectAlive(page: Page, where: string): Promise<void> {
  const ok = await page.evaluate(
    () =>
      new Promise<boolean>((resolve) => {
        const timer = setTimeout(() => resolve(false), 5000);
        let n = 0;
        const tick = (): void => {
          if (++n < 3) requestAnimationFrame(tick);
          else void window.lab?.set({}).then(() => (clearTimeout(timer), resolve(true)));
        };
        requestAnimationFrame(tick);
      }),
  );
  expect(ok, `${where}: the page stopped drawing`).toBe(true);
}

/** Load a URL fresh (no same-document navigation, no storage from the case before). */
async function load(page: Page, url: string, readyMs = READY_MS): Promise<'ready' | 'not ready'> {
  await page.evaluate(() => localStorage.clear()).catch(() => undefined);
  await page.goto('about:blank');
  await page.goto(url);
  await page.waitForFunction(() => window.lab !== undefined, undefined, { timeout: READY_MS });
  const ready = page.evaluate((ms) => Promise.race([window.lab?.ready.then(() => 'ready' as const), new Promise<'not ready'>((r) => setTimeout(() => r('not ready'), ms))]), readyMs);
  return (await ready) ?? 'not ready';
}

/** Node and Chromium word JSON.parse errors alike except for this suffix (V8 versions differ). */
const sameWords = (m: string): string => m.replace(/ \(line \d+ column \d+\)/g, '');

/** What app.warn keeps of a list of warnings: each once, the last eight. */
function kept(warnings: readonly string[]): string[] {
  let list: string[] = [];
  for (const w of warnings) list = [...list.filter((x) => x !== w), w].slice(-8);
  return list;
}

/** Page errors and dialogs, each reported with the case that caused it. */
function watch(page: Page): { errors: string[]; dialogs: string[] } {
  const seen = { errors: [] as string[], dialogs: [] as string[] };
  page.on('pageerror', (e) => seen.errors.push(e.message));
  page.on('dialog', (d) => {
    seen.dialogs.push(d.message());
    void d.dismiss();
  });
  return seen;
}

test('fuzzed URLs, loaded for real, give the state the parser gives and show every warning', async ({ page, consoleErrors }) => {
  // the sample: cases the page can render quickly (the parser tests take every case)
  const cheap = (q: string): boolean => {
    const { state } = parseUrl(new URL(`/?${q.replace(/^\?/, '')}`, ORIGIN).search, TECHNIQUES, 'triplanar');
    const area = state.size ? state.size.width * state.size.height : 800 * 500 * Number(state.params.res ?? 1) ** 2;
    return area <= 480 * 270 && state.params.quality !== 'reference' && state.params.quality !== 'brute';
  };
  const cases = urlCases(0x0b0e, 600, TECHNIQUES).filter(cheap).slice(0, 16);
  const seen = watch(page);
  let warned = 0;
  for (const [i, q] of cases.entries()) {
    const url = new URL(`/?${q.replace(/^\?/, '')}`, ORIGIN);
    const where = `URL case ${i}: ${url.search.slice(0, 200)}`;
    const expected = parseUrl(url.search, TECHNIQUES, 'triplanar');
    expect(await load(page, `${url.pathname}${url.search}`), where).toBe('ready');
    expect(seen.errors, where).toEqual([]);
    const state = await page.evaluate(() => window.lab?.state());
    expect(state?.technique, where).toBe(expected.state.technique);
    expect(state?.params, where).toEqual(expected.state.params);
    if (expected.state.time !== undefined) expect(state?.time, where).toBe(expected.state.time);
    const want = kept(expected.warnings);
    const shown = await page.evaluate(() => ({ list: window.lab?.warnings() ?? [], text: document.getElementById('warnings')?.textContent ?? '', tags: [...(document.getElementById('warnings')?.querySelectorAll('*') ?? [])].map((e) => e.tagName) }));
    for (const w of want) {
      expect(shown.list, `${where}: warning missing`).toContain(w);
      expect(shown.text, `${where}: warning not on screen`).toContain(w);
    }
    expect(new Set(shown.tags), where).toEqual(new Set(want.length > 0 ? ['DIV', 'BUTTON'] : []));
    if (want.length > 0) warned++;
    const drawn = await page.evaluate(() => window.lab?.pixels().data.some((v, k) => k % 4 !== 3 && v > 0) ?? false);
    expect(drawn, `${where}: nothing drawn`).toBe(true);
    await expectAlive(page, where);
  }
  console.log(`URL fuzz in the page: ${cases.length} URLs loaded, ${warned} with warnings`);
  expect(warned).toBeGreaterThan(cases.length / 3);
  expect(seen.dialogs).toEqual([]);
  expect(await page.evaluate(() => (window as { __pwned?: unknown }).__pwned)).toBeUndefined();
  expect(consoleErrors).toEqual([]);
});

test('fuzzed share links: a damaged one says so and leaves the view as it was; none breaks the page', async ({ page, consoleErrors }) => {
  test.setTimeout(120_000);
  const shipped = shaderTexts('shaders');
  const triplanar = findTechnique('triplanar');
  if (!triplanar) throw new Error('no triplanar');
  const used = new Set(resolveIncludes(triplanar.file, (p) => shipped.get(p), 1).files);
  await openLab(page, Q);
  const baseline = await viewHash(page);
  const cases = shareCases(0x54a2e, 300).filter((h) => h.startsWith('#') && h.length < 70_000);
  // every kind of outcome, then the rest in order
  const url = (h: string): URL => new URL(`/?${Q}${h}`, ORIGIN);
  const kinds = (k: 'none' | false | true) => cases.filter((h) => decodeShare(url(h).hash).ok === k);
  const sample = [...kinds(true).slice(0, 6), ...kinds(false).slice(0, 9), ...kinds('none').slice(0, 1)];
  const seen = watch(page);
  const stats = { refused: 0, applied: 0, records: 0 };
  for (const [i, h] of sample.entries()) {
    const u = url(h);
    const where = `share case ${i}: ${u.hash.slice(0, 160)}`;
    const d = decodeShare(u.hash);
    const ready = await load(page, `${u.pathname}${u.search}${u.hash}`);
    expect(seen.errors, where).toEqual([]);
    const warnings = await page.evaluate(() => window.lab?.warnings() ?? []);
    if (d.ok === false) {
      stats.refused++;
      // the decoder's message, then what runs instead (the page adds it)
      expect(warnings.map(sameWords).find((w) => w.startsWith(sameWords(d.message))), `${where}: ${warnings.join(' | ')}`).toBeDefined();
    }
    const touches = d.ok === true && Object.keys(d.payload.files).some((f) => used.has(f));
    if (!touches) {
      // the running view is untouched: same technique, same pixels as the clean URL
      expect(ready, where).toBe('ready');
      expect(await page.evaluate(() => window.lab?.state().technique), where).toBe('triplanar');
      expect(await viewHash(page), `${where}: pixels changed`).toBe(baseline);
    } else if (ready !== 'ready') {
      // the page must be ready (the shipped version runs meanwhile) or say why
      expect((await page.evaluate(() => window.lab?.errors() ?? [])).length, `${where}: no frame and no error`).toBeGreaterThan(0);
    }
    if (d.ok === true) {
      stats.applied++;
      const records = d.payload.techniques ?? [];
      const good = records.filter(isUserTechniqueRecord);
      const slugs = await page.evaluate(() => window.lab?.techniques().map((t) => t.slug) ?? []);
      for (const r of good) expect(slugs, where).toContain(r.slug);
      stats.records += good.length;
      if (good.length < records.length) expect(warnings.join('\n'), where).toMatch(/damaged imported technique/);
    }
    await expectAlive(page, where);
  }
  // shared code that breaks the very technique the link opens: the shipped version runs meanwhile,
  // the page says why (as text), keeps its loop running, and recovers when another is chosen
  const broken = rawShareFragment(JSON.stringify({ v: 1, files: { [triplanar.file]: `// ${MARKUP[0]}\nvoid mainImage(out vec4 o, in vec2 p) { o = vec4(undefinedThing); }` } }));
  expect(await load(page, `/?${Q}${broken}`, 3000)).toBe('ready');
  await expect(page.locator('#errors')).toContainText('undefinedThing');
  const ticks = await page.evaluate(() => new Promise<number>((res) => {
    let n = 0;
    const tick = (): void => void (++n < 5 ? requestAnimationFrame(tick) : res(n));
    requestAnimationFrame(tick);
  }));
  expect(ticks).toBe(5);
  await page.evaluate(() => window.lab?.set({ technique: 'tiling-repeat' }));
  expect(await page.evaluate(() => window.lab?.errors())).toEqual([]);
  expect(seen.errors).toEqual([]);
  console.log(`share fuzz in the page: ${sample.length} links (${stats.refused} refused with a message, ${stats.applied} applied, ${stats.records} technique records)`);
  expect(stats.refused).toBeGreaterThan(5);
  expect(stats.applied).toBeGreaterThan(3);
  expect(seen.dialogs).toEqual([]);
  expect(consoleErrors).toEqual([]);
});

test('fuzzed imports: refused ones give the parser’s message and leave technique and pixels as they were', async ({ page, consoleErrors }) => {
  test.setTimeout(120_000);
  await openLab(page, Q);
  const baseParams = await page.evaluate(() => window.lab?.state().params);
  const baseline = await viewHash(page);
  const all = importCases(0x1b9047, 400);
  const r = rng(7);
  // mostly the fast refusals, a dozen that parse (and compile), two at the size limit
  const ok = all.filter((x) => parseShadertoy(x).ok);
  const big = all.filter((x) => typeof x === 'string' && x.length > 900_000);
  const rest = all.filter((x) => !ok.includes(x) && !big.includes(x));
  const sample = [...ok.slice(0, 10), ...big.slice(0, 2), ...rest.filter(() => r.chance(0.5)).slice(0, 20)];
  const seen = watch(page);
  const stats = { imported: 0, refused: 0, compileRefused: 0 };
  for (const [i, input] of sample.entries()) {
    const where = `import case ${i}: ${(JSON.stringify(input) ?? String(input)).slice(0, 160)}`;
    const parsed = parseShadertoy(input);
    const out = await page.evaluate(
      (t) =>
        Promise.race([
          (window.lab as { importShadertoy(x: unknown): Promise<string> }).importShadertoy(t).then(
            (slug) => ({ slug, message: '' }),
            (e: Error) => ({ slug: '', message: e.message }),
          ),
          new Promise<{ slug: string; message: string }>((res) => setTimeout(() => res({ slug: '', message: 'TIMEOUT' }), 30_000)),
        ]),
      input,
    );
    expect(out.message, where).not.toBe('TIMEOUT');
    expect(seen.errors, where).toEqual([]);
    if (!parsed.ok) expect(sameWords(out.message), where).toBe(sameWords(parsed.message));
    if (out.slug) {
      stats.imported++;
      expect(await page.evaluate(() => window.lab?.state().technique), where).toBe(out.slug);
      await page.evaluate((p) => window.lab?.set({ technique: 'triplanar', params: p }), baseParams);
    } else {
      if (parsed.ok) {
        stats.compileRefused++;
        expect(out.message, where).toMatch(/does not compile/);
      } else stats.refused++;
      expect(out.message.length, where).toBeGreaterThan(15);
      expect(await page.evaluate(() => window.lab?.state().technique), where).toBe('triplanar');
    }
    expect(await viewHash(page), `${where}: the view changed`).toBe(baseline);
    await expectAlive(page, where);
  }
  console.log(`import fuzz in the page: ${sample.length} imports (${stats.imported} imported, ${stats.refused} refused by the parser, ${stats.compileRefused} by the compiler)`);
  expect(stats.imported).toBeGreaterThan(3);
  expect(stats.refused).toBeGreaterThan(10);
  expect(seen.dialogs).toEqual([]);
  expect(consoleErrors).toEqual([]);
});

/** Small valid PNGs of every colour type and depth pngjs writes, the shipped checker, one too wide. */
function pngBases(): Uint8Array[] {
  const r = rng(99);
  const png = (width: number, height: number, opts: { colorType?: 0 | 2 | 4 | 6; bitDepth?: 8 | 16 } = {}): Uint8Array => {
    const p = new PNG({ width, height });
    for (let k = 0; k < p.data.length; k++) p.data[k] = r.int(256);
    return new Uint8Array(PNG.sync.write(p, { colorType: opts.colorType ?? 6, bitDepth: opts.bitDepth ?? 8, inputHasAlpha: true }));
  };
  return [
    new Uint8Array(readFileSync('public/textures/uv-checker.png')),
    png(8, 8),
    png(16, 16, { colorType: 2 }),
    png(32, 8, { colorType: 0 }),
    png(4, 4, { colorType: 4 }),
    png(8, 8, { bitDepth: 16 }),
    png(9000, 1, { colorType: 0 }), // valid, but wider than a WebGL2 texture may be on most GPUs
  ];
}

test('1,000 fuzzed image files: each loads or is refused with its name, the view unchanged, no GL error', async ({ page, consoleErrors }) => {
  test.setTimeout(180_000);
  await openLab(page, Q);
  // a tiny imported technique that shows iChannel0 as it is: cheap frames, and the channel is the view
  await page.evaluate((code) => window.lab?.importShadertoy(code), TINY_TEXTURED);
  const cases = imageCases(0x1a9e, 1000, pngBases());
  const seen = watch(page);
  type Out = { name: string; predicted: boolean; loaded: boolean; message: string; unchanged: boolean; glError: number; technique: string };
  const results: Out[] = [];
  const BATCH = 100;
  for (let b = 0; b < cases.length; b += BATCH) {
    const batch = cases.slice(b, b + BATCH).map((c: FileCase) => ({ name: c.name, type: c.type, b64: Buffer.from(c.bytes).toString('base64') }));
    const out = await page.evaluate(async (files) => {
      const lab = window.lab;
      if (!lab) throw new Error('no lab');
      const gl = (document.getElementById('view') as HTMLCanvasElement).getContext('webgl2') as WebGL2RenderingContext;
      const max = Number(gl.getParameter(gl.MAX_TEXTURE_SIZE));
      const hash = (): number => {
        let h = 0x811c9dc5;
        for (const v of lab.pixels().data) h = Math.imul(h ^ v, 16777619) >>> 0;
        return h;
      };
      const blobs = files.map((f) => new Blob([Uint8Array.from(atob(f.b64), (c) => c.charCodeAt(0))], { type: f.type }));
      // which files this browser decodes to a texture the GPU takes (the app must agree exactly)
      const predicted = await Promise.all(
        blobs.map((blob) =>
          createImageBitmap(blob, { imageOrientation: 'flipY', premultiplyAlpha: 'none', colorSpaceConversion: 'none' }).then(
            (img) => {
              const fits = img.width <= max && img.height <= max;
              img.close();
              return fits;
            },
            () => false,
          ),
        ),
      );
      const res: Out[] = [];
      const attempt = async (k: number): Promise<Out> => {
        const f = files[k] as (typeof files)[number];
        let loaded = true;
        let message = '';
        try {
          await lab.loadImage(0, blobs[k] as Blob, f.name);
        } catch (e) {
          loaded = false;
          message = (e as Error).message;
        }
        return { name: f.name, predicted: predicted[k] ?? false, loaded, message, unchanged: true, glError: gl.getError(), technique: lab.state().technique };
      };
      // refusals in groups of ten, one fresh frame per group: each group must leave the pixels as they were
      const refusals = files.map((_, k) => k).filter((k) => !predicted[k]);
      for (let g = 0; g < refusals.length; g += 10) {
        const before = hash();
        const group: Out[] = [];
        for (const k of refusals.slice(g, g + 10)) group.push(await attempt(k));
        await lab.set({});
        const unchanged = hash() === before;
        for (const o of group) res.push({ ...o, unchanged });
      }
      for (const k of files.map((_, k) => k).filter((k) => predicted[k])) res.push(await attempt(k));
      return res;
    }, batch);
    results.push(...out);
    expect(seen.errors, `after image case ${b + BATCH}`).toEqual([]);
  }
  const slug = await page.evaluate(() => window.lab?.state().technique);
  for (const r of results) {
    const where = `image ${r.name}`;
    expect(r.glError, `${where}: GL error`).toBe(0);
    expect(r.technique, where).toBe(slug);
    expect(r.loaded, `${where}: the app ${r.loaded ? 'loaded' : 'refused'} it (${r.message})`).toBe(r.predicted);
    if (!r.loaded) {
      expect(r.message, where).toContain(r.name);
      expect(r.message.length, where).toBeGreaterThan(r.name.length + 15);
      expect(r.unchanged, `${where}: refused, but the view changed`).toBe(true);
    }
  }
  const loaded = results.filter((r) => r.loaded).length;
  const tooBig = results.filter((r) => /takes textures up to/.test(r.message)).length;
  console.log(`image fuzz in the page: ${results.length} files, ${loaded} decoded and loaded, ${results.length - loaded} refused (${tooBig} too large for the GPU)`);
  expect(results.length).toBe(1000);
  expect(loaded).toBeGreaterThan(30); // mutated PNGs that still decode do load
  expect(results.length - loaded).toBeGreaterThan(500);
  expect(tooBig).toBeGreaterThan(0);
  // the page's own path ("load image…"): the message appears in the warnings banner, as text
  const junk = cases.filter((c, i) => results.find((r) => r.name === c.name)?.loaded === false && !c.name.includes('/') && i % 2 === 0).slice(0, 4);
  for (const c of junk) {
    await page.locator('input[type=file]').setInputFiles({ name: c.name, mimeType: c.type || 'application/octet-stream', buffer: Buffer.from(c.bytes) });
    await expect(page.locator('#warnings')).toContainText(`${c.name}: `);
  }
  await expectAlive(page, 'after the image files');
  expect(seen.dialogs).toEqual([]);
  expect(await page.evaluate(() => (window as { __pwned?: unknown }).__pwned)).toBeUndefined();
  expect(consoleErrors).toEqual([]);
});
