// Texture repetition: fetch counts (the registry's), the periodicity metric in the top view, variation=0
// giving back the plain repeat, no mip seam at tile borders, baselines, bad input.
import type { Page } from '@playwright/test';
import { TILING } from '../src/registry/tiling';
import { CANVAS_ONLY, SMALL, axes, canvas, captureCanvas, expect, expectRendered, fetches, meanAbsDiff, openLab, set, test } from './fixtures';
import { count, maskOf, pairContrast } from './images';

/** Object ids in the scene-axes probe (shaders/lib/scene/sdf.glsl). */
const ID_SPHERE = 2;
const ID_TORUS = 4;
/**
 * Jump across the axis-switch lines over the ordinary contrast (SwiftShader, 480x270, dist 5):
 * dominant 2.89 (repeat) and 3.21 (virtual), biplanar 1.19 and 1.26 (what is left is the switch
 * lines running along shading and silhouettes). The bounds sit between, with margin both ways.
 */
const RATIO_SEAM = 2.2;
const RATIO_SEAMLESS = 1.5;

/** Top view, 270 px for 9 world units at scale 0.5: one tile = 270 / (9 * 0.5) = 60 px exactly, 8 x 4.5 tiles. */
const TOP = `camera=top&dist=9&t=2&${SMALL}`;
const TILE_PX = 60;
const PERSPECTIVE = `t=2&${SMALL}`;
/** The methods that vary the plain repeat: every tiling technique with a variation parameter. */
const METHODS = TILING.filter((t) => t.params.some((p) => p.name === 'variation')).map((t) => t.slug);
/** The tiling technique whose every fetch is one per textured pixel in the top view: the most expensive. */
const HEAVIEST = TILING.reduce((a, b) => (b.fetches > a.fetches ? b : a));
/**
 * Measured here (SwiftShader, 480x270 top view, defaults): repeat 1.000; at variation=1 offset 0.07,
 * voronoi 0.19, virtual 0.30. The bound leaves room for texture or default changes while still
 * meaning "less than half the repeat's correlation".
 */
const MAX_METHOD_PERIODICITY = 0.5;

interface Diff {
  mean: number;
  max: number;
  /** Pixels with a channel off by more than 8 levels. */
  off: number;
}

function diffStats(a: readonly number[], b: readonly number[]): Diff {
  let max = 0;
  let off = 0;
  for (let i = 0; i < a.length; i += 4) {
    let m = 0;
    for (let c = 0; c < 3; c++) m = Math.max(m, Math.abs((a[i + c] ?? 0) - (b[i + c] ?? 0)));
    max = Math.max(max, m);
    if (m > 8) off++;
  }
  return { mean: meanAbsDiff(a, b), max, off };
}

const periodicity = (page: Page) =>
  page.evaluate(() => {
    const p = window.lab?.periodicity();
    if (!p) throw new Error('no lab');
    return p;
  });

test(`every tiling technique costs its registry fetch count on every textured pixel: ${TILING.map((t) => t.fetches).join(', ')}`, async ({ page, consoleErrors }) => {
  await openLab(page, `technique=tiling-repeat&${PERSPECTIVE}`);
  for (const t of TILING) {
    // objects=dominant: one evaluation per pixel, the method's own count on ground and objects alike
    await set(page, t.slug, { objects: 'dominant' });
    const f = await fetches(page);
    const msg = `${t.slug} objects=dominant: ${JSON.stringify(f)}`;
    expect(f?.pixels, msg).toBeGreaterThan(1000);
    expect(f?.mean, msg).toBe(t.fetches);
    expect(f?.max, msg).toBe(t.fetches);
    // lookup-table reads are counted apart (histogram-preserving tiling); none elsewhere
    expect(f?.table, msg).toEqual({ mean: t.tableFetches ?? 0, max: t.tableFetches ?? 0 });
    expect(f?.nonFinite, msg).toBe(0);

    // the default, objects=biplanar: the same count everywhere but in the objects' blend bands, where
    // the method runs on the second plane too (exactly twice); those bands are a small share
    await set(page, t.slug, { objects: 'biplanar' });
    const b = await fetches(page);
    console.log(`${t.slug} objects=biplanar: mean ${b?.mean.toFixed(3)}, max ${b?.max}`);
    expect(b?.max, `${t.slug} objects=biplanar`).toBe(2 * t.fetches);
    expect(b?.mean, `${t.slug} objects=biplanar`).toBeGreaterThan(t.fetches);
    expect(b?.mean, `${t.slug} objects=biplanar`).toBeLessThan(1.1 * t.fetches);

    // parameter values that change the count (blend=variance: one more fetch, the mean), exact too
    for (const w of t.fetchesWhen ?? []) {
      await set(page, t.slug, { objects: 'dominant', ...w.params });
      const fw = await fetches(page);
      const m = `${t.slug} ${JSON.stringify(w.params)}: ${JSON.stringify(fw)}`;
      expect(fw?.mean, m).toBe(w.fetches);
      expect(fw?.max, m).toBe(w.fetches);
      expect(fw?.nonFinite, m).toBe(0);
      await set(page, t.slug, { objects: 'biplanar', ...Object.fromEntries(Object.keys(w.params).map((k) => [k, t.params.find((p) => p.name === k)?.default])) });
    }
  }
  // the top view is all ground: exactly the method's count, whichever way objects are mapped
  await set(page, HEAVIEST.slug, { camera: 'top', dist: 9 });
  expect(await fetches(page)).toMatchObject({ mean: HEAVIEST.fetches, max: HEAVIEST.fetches });
  expect(consoleErrors).toEqual([]);
});

test('objects=biplanar removes the content seam on curved objects that objects=dominant leaves', async ({ page, consoleErrors }) => {
  // close to the sphere and the torus, whose normals sweep through every axis: with one plane per
  // pixel the texture content jumps where the dominant axis switches (a hard edge in the picture);
  // blending two planes turns the jump into a soft transition. Measured: the mean jump across the
  // switch lines against the image's ordinary pixel-to-pixel contrast on the same objects.
  await openLab(page, `technique=tiling-repeat&t=2&${SMALL}&dist=5&yaw=10&pitch=12`);
  const { major, id } = await axes(page);
  const curved = maskOf(id, (v) => v === ID_SPHERE || v === ID_TORUS);
  expect(count(curved), 'sphere and torus in view').toBeGreaterThan(5000);
  for (const slug of ['tiling-repeat', 'tiling-virtual']) {
    const ratio: Record<string, number> = {};
    for (const objects of ['dominant', 'biplanar']) {
      await set(page, slug, { objects });
      const c = pairContrast(await canvas(page), major, curved);
      ratio[objects] = c.across / c.within;
      console.log(`${slug} objects=${objects}: across the axis switch ${c.across.toFixed(1)} over ${c.pairs} pairs, within ${c.within.toFixed(1)}: ratio ${ratio[objects]?.toFixed(2)}`);
      expect(c.pairs, `${slug}: pairs across the switch`).toBeGreaterThan(200);
    }
    expect(ratio.dominant, `${slug}: the dominant plane leaves a seam`).toBeGreaterThan(RATIO_SEAM);
    expect(ratio.biplanar, `${slug}: the biplanar blend has none`).toBeLessThan(RATIO_SEAMLESS);
  }
  expect(consoleErrors).toEqual([]);
});

test('periodicity: the plain repeat repeats, the three methods at full variation do not', async ({ page, consoleErrors }) => {
  await openLab(page, `technique=tiling-repeat&${TOP}`);
  await expectRendered(page);
  const rep = await periodicity(page);
  expect(rep.lag).toBe(TILE_PX);
  expect(rep.value, `tiling-repeat periodicity ${rep.value.toFixed(3)}`).toBeGreaterThanOrEqual(0.95);
  const seen: string[] = [`tiling-repeat ${rep.value.toFixed(3)}`];
  for (const m of METHODS) {
    await set(page, m, { variation: 1 });
    await expectRendered(page);
    const p = await periodicity(page);
    seen.push(`${m} ${p.value.toFixed(3)} (x ${p.x.toFixed(3)}, y ${p.y.toFixed(3)})`);
    expect(p.value, `periodicity at variation=1 must be < ${MAX_METHOD_PERIODICITY}: ${seen.join(', ')}`).toBeLessThan(MAX_METHOD_PERIODICITY);
    await set(page, m, { variation: 0 });
    const p0 = await periodicity(page);
    expect(p0.value, `${m} at variation=0: ${p0.value.toFixed(4)} (repeat ${rep.value.toFixed(4)})`).toBeCloseTo(rep.value, 3);
  }
  console.log(`periodicity at a lag of ${TILE_PX} px: ${seen.join(', ')}`);
  // outside the top view the tile period in pixels is unknown: the metric says so
  await set(page, 'tiling-repeat', { camera: 'orbit' });
  await periodicity(page);
  expect((await page.evaluate(() => window.lab?.warnings()))?.join('\n')).toMatch(/periodicity: .*camera=top/);
  expect(consoleErrors).toEqual([]);
});

for (const [name, query] of [['top', TOP], ['perspective', PERSPECTIVE]] as const) {
  test(`variation=0 gives back the plain repeat image (${name} view)`, async ({ page, consoleErrors }) => {
    test.setTimeout(240_000); // every method under each of its blends: ten renders and captures
    await openLab(page, `technique=tiling-repeat&${query}`);
    await expectRendered(page);
    const rep = await captureCanvas(page);
    for (const m of METHODS) {
      // every blend the method offers: the variance-preserving one fades in with the variation
      const blends = TILING.find((t) => t.slug === m)?.params.find((p) => p.name === 'blend');
      for (const blend of blends?.kind === 'choice' ? blends.options : [undefined]) {
        await set(page, m, { variation: 0, ...(blend ? { blend } : {}) });
        const d = diffStats(rep, await captureCanvas(page));
        const msg = `${m}${blend ? ` blend=${blend}` : ''} variation=0 vs tiling-repeat: mean ${d.mean.toFixed(4)}, max ${d.max}, off ${d.off}`;
        console.log(msg);
        if (TILING.find((t) => t.slug === m)?.derivedChannels) {
          // through its tables (8-bit Gaussianised texture, 256-entry inverse table) the image comes back
          // lossily: measured mean 2.4 (top) and 2.7 (perspective) levels, max 33 and 56 at the rare
          // outlier colours (the white and the red stone), whose quantiles share a table entry
          expect(d.mean, msg).toBeLessThan(3.5);
          continue;
        }
        expect(d.mean, msg).toBeLessThan(0.05);
        expect(d.max, msg).toBeLessThanOrEqual(2);
      }
    }
    expect(consoleErrors).toEqual([]);
  });

  test(`view=mip: no mip seam at tile borders for any method (${name} view)`, async ({ page, consoleErrors }) => {
    // The mip debug texture has one flat colour per level, so view=mip shows the level chosen. The
    // plain repeat samples the continuous uv (no jump anywhere): a method whose derivatives are right
    // chooses the same level at every pixel, tile borders included, so its mip image is the repeat's.
    await openLab(page, `technique=tiling-repeat&view=mip&${query}`);
    const rep = await captureCanvas(page);
    const white = (px: readonly number[]): number => {
      let n = 0;
      for (let i = 0; i < px.length; i += 4) if ((px[i] ?? 0) > 250 && (px[i + 1] ?? 0) > 250 && (px[i + 2] ?? 0) > 250) n++;
      return n;
    };
    if (name === 'top') {
      // orthographic: one footprint everywhere, so one level (not the finest) and a flat image
      expect(white(rep), 'the top view is minified: level 0 (white) nowhere').toBe(0);
      expect(diffStats(rep, rep.map((_, i) => rep[i % 4] ?? 0)).off, 'one mip level over the whole top view').toBe(0);
    }
    for (const m of METHODS) {
      await set(page, m, { variation: 1, grads: 'continuous' });
      const px = await captureCanvas(page);
      const d = diffStats(rep, px);
      const msg = `${m} mip vs repeat mip: mean ${d.mean.toFixed(4)}, max ${d.max}, off ${d.off}, white ${white(px)} (repeat ${white(rep)})`;
      console.log(msg);
      expect(white(px), msg).toBe(white(rep));
      expect(d.off, msg).toBe(0);
      // negative control: texture() takes derivatives of the jumped uv and draws seams
      // (in the top view the index of tiling-virtual reads the flat mip texture too, so it never jumps)
      if (name === 'top' && m === 'tiling-virtual') continue;
      await set(page, m, { grads: 'implicit' });
      const bad = diffStats(rep, await captureCanvas(page));
      console.log(`${m} grads=implicit (negative control): off ${bad.off}, max ${bad.max}`);
      expect(bad.off, `${m} with grads=implicit must show seams: off ${bad.off}`).toBeGreaterThan(500);
    }
    expect(consoleErrors).toEqual([]);
  });
}

for (const t of TILING) {
  const debug = t.params.find((p) => p.name === 'view' && p.kind === 'choice' && (p.options.includes('cells') || p.options.includes('index')));
  const debugView = debug?.kind === 'choice' ? (debug.options.includes('cells') ? 'cells' : 'index') : undefined;
  test(`${t.slug}: baselines of the top view and a high perspective`, async ({ page, consoleErrors }) => {
    await openLab(page, `technique=${t.slug}&${TOP}`);
    await expectRendered(page);
    await expect(page.locator('#view')).toHaveScreenshot(`${t.slug}-top.png`, { stylePath: CANVAS_ONLY });
    if (debugView) {
      await openLab(page, `technique=${t.slug}&view=${debugView}&${TOP}`);
      await expectRendered(page);
      await expect(page.locator('#view')).toHaveScreenshot(`${t.slug}-top-${debugView}.png`, { stylePath: CANVAS_ONLY });
    }
    // looking down the ground toward the horizon: the repeat's grid is plainest here
    await openLab(page, `technique=${t.slug}&yaw=20&pitch=28&dist=16&${PERSPECTIVE}`);
    await expectRendered(page);
    await expect(page.locator('#view')).toHaveScreenshot(`${t.slug}-overview.png`, { stylePath: CANVAS_ONLY });
    expect(consoleErrors).toEqual([]);
  });
}

test('bad tiling parameters from the URL are clamped or defaulted with a visible warning', async ({ page, consoleErrors }) => {
  await openLab(page, `technique=tiling-voronoi&variation=7&falloff=banana&grads=sideways&${TOP}`);
  await expectRendered(page);
  const warnings = page.locator('#warnings');
  await expect(warnings).toBeVisible();
  await expect(warnings).toContainText('variation: 7 is outside 0..1; clamped to 1');
  await expect(warnings).toContainText('falloff: "banana" is not a number; using 5');
  await expect(warnings).toContainText('grads: "sideways"');
  expect((await page.evaluate(() => window.lab?.state()))?.params).toMatchObject({ variation: 1, falloff: 5, grads: 'continuous' });
  const withWarnings = await captureCanvas(page);
  await openLab(page, `technique=tiling-voronoi&${TOP}`);
  expect(meanAbsDiff(withWarnings, await captureCanvas(page)), 'same image as the clean URL').toBeLessThan(0.01);
  expect(consoleErrors).toEqual([]);
});

test('bad tiling parameters from the console are clamped or defaulted with a visible warning', async ({ page, consoleErrors }) => {
  await openLab(page, `technique=tiling-virtual&${TOP}`);
  await page.evaluate(() => window.lab?.set({ params: { variations: 1000, frequency: 'NaN', contrast: -1, variation: '0.5x' } }));
  await expectRendered(page);
  const warnings = page.locator('#warnings');
  await expect(warnings).toBeVisible();
  await expect(warnings).toContainText('variations: 1000 is outside 1..32; clamped to 32');
  await expect(warnings).toContainText('frequency: "NaN" is not a number; using 0.1');
  await expect(warnings).toContainText('contrast: -1 is outside 0..1; clamped to 0');
  await expect(warnings).toContainText('variation: "0.5x" is not a number; using 1');
  expect((await page.evaluate(() => window.lab?.state()))?.params).toMatchObject({ variations: 32, frequency: 0.1, contrast: 0, variation: 1 });
  // a zero-width blend would make smoothstep(e, e, x) undefined: the range stops short of it
  await set(page, 'tiling-offset', { width: 0 });
  await expectRendered(page);
  expect((await page.evaluate(() => window.lab?.state()))?.params.width).toBe(0.02);
  await expect(warnings).toContainText('width: 0 is outside 0.02..1; clamped to 0.02');
  expect(consoleErrors).toEqual([]);
});

test('the structured texture: bricks is a channel option, the plain repeat repeats it, every method renders it', async ({ page, consoleErrors }) => {
  await openLab(page, `technique=tiling-repeat&ch0=bricks&${TOP}`);
  await expectRendered(page);
  const stones = await (async () => {
    await set(page, 'tiling-repeat', { ch0: 'stones' });
    return captureCanvas(page);
  })();
  await set(page, 'tiling-repeat', { ch0: 'bricks' });
  expect(meanAbsDiff(stones, await captureCanvas(page)), 'bricks is another image than stones').toBeGreaterThan(10);
  const rep = await periodicity(page);
  expect(rep.lag).toBe(TILE_PX);
  expect(rep.value, `tiling-repeat on bricks: periodicity ${rep.value.toFixed(3)}`).toBeGreaterThanOrEqual(0.95);
  for (const m of METHODS) {
    await set(page, m, { ch0: 'bricks', variation: 1 });
    await expectRendered(page);
    expect((await fetches(page))?.nonFinite, m).toBe(0);
  }
  expect((await page.evaluate(() => window.lab?.warnings()))?.join('\n') ?? '').not.toMatch(/bricks/);
  expect(consoleErrors).toEqual([]);
});
