// Compare and measure in the page: the A/B split shows A left and B right exactly as each renders
// alone, the divider moves without recompiling, the difference view, the reference, the GPU timer,
// and bad input (unknown compare slug, N out of range, measuring over a compile error).
import type { Page } from '@playwright/test';
import { PNG } from 'pngjs';
import { REFINE_THRESHOLD, refineThreshold } from '../src/app/reference';
import { psnr as psnrOf } from '../src/metrics/image-metrics';
import { findTechnique } from '../src/techniques';
import { SMALL, captureCanvas, expect, expectRendered, openLab, test } from './fixtures';

const W = 480;
const H = 270;

/** Pixels of columns [x0, x1) of a bottom-up RGBA capture. */
function columns(px: readonly number[], x0: number, x1: number): number[] {
  const out: number[] = [];
  for (let y = 0; y < H; y++) for (let x = x0; x < x1; x++) for (let c = 0; c < 4; c++) out.push(px[(y * W + x) * 4 + c] ?? 0);
  return out;
}
const same = (a: readonly number[], b: readonly number[]): number => a.reduce((n, v, i) => n + (v === b[i] ? 0 : 1), 0);

const alone = async (page: Page, slug: string): Promise<number[]> => {
  await page.evaluate((s) => window.lab?.set({ technique: s, compare: null }), slug);
  return captureCanvas(page);
};

test('A/B split: left of the divider is A alone, right is B alone; dragging recompiles nothing', async ({ page, consoleErrors }) => {
  await openLab(page, `technique=triplanar&compare=tiling-voronoi&split=0.4&t=2&${SMALL}`);
  await expectRendered(page);
  expect(await page.evaluate(() => window.lab?.state())).toMatchObject({ technique: 'triplanar', compare: 'tiling-voronoi', split: 0.4 });
  const split = await captureCanvas(page);
  const x = Math.round(0.4 * W);
  const a = await alone(page, 'triplanar');
  const b = await alone(page, 'tiling-voronoi');
  expect(same(columns(split, 0, x), columns(a, 0, x)), 'left side = A').toBe(0);
  expect(same(columns(split, x, W), columns(b, x, W)), 'right side = B').toBe(0);
  expect(same(columns(a, x, W), columns(b, x, W)), 'A and B differ there').toBeGreaterThan(1000);

  await page.evaluate(() => window.lab?.set({ technique: 'triplanar', compare: 'tiling-voronoi' }));
  const v = await page.evaluate(() => window.lab?.programVersion());
  const labels = page.locator('.ab-label');
  await expect(labels.first()).toContainText('A: Triplanar');
  const divider = page.locator('.ab-divider');
  const box = await divider.boundingBox();
  if (!box) throw new Error('no divider');
  await page.mouse.move(box.x + 3, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + 3 + 96, box.y + box.height / 2, { steps: 4 });
  await page.mouse.up();
  await expect.poll(() => page.evaluate(() => window.lab?.state().split ?? 0)).toBeGreaterThan(0.55);
  expect(await page.evaluate(() => window.lab?.programVersion()), 'no recompile').toBe(v);
  await expect(page).toHaveURL(/compare=tiling-voronoi/);
  expect(consoleErrors).toEqual([]);
});

test('ray-differentials at left=hardware labels its two halves; left=same, one image, no labels', async ({ page, consoleErrors }) => {
  await openLab(page, 'technique=ray-differentials&t=2&size=480x270');
  const labels = page.locator('#ab-labels');
  await expect(labels).toBeVisible();
  await expect(labels.locator('.ab-label.a')).toHaveText('left: hardware dFdx(pos)');
  await expect(labels.locator('.ab-label.b')).toHaveText(/^right: derivatives = /);
  await expect(page.locator('.ab-divider')).toBeHidden(); // the shader draws its own line: nothing to drag
  // each label over its own half of the canvas
  const [cv, a, b] = [await page.locator('#view').boundingBox(), await labels.locator('.ab-label.a').boundingBox(), await labels.locator('.ab-label.b').boundingBox()];
  const mid = (cv?.x ?? 0) + (cv?.width ?? 0) / 2;
  expect((a?.x ?? 0) + (a?.width ?? 0)).toBeLessThanOrEqual(mid + 1);
  expect(b?.x ?? 0).toBeGreaterThanOrEqual(mid - 1);
  await page.evaluate(() => window.lab?.set({ params: { left: 'same' } }));
  await expect(labels).toBeHidden();
  await page.evaluate(() => window.lab?.set({ technique: 'triplanar' }));
  await expect(labels).toBeHidden();
  expect(consoleErrors).toEqual([]);
});

test('view=diff shows |A − B| as a heatmap: dark where equal, bright where not', async ({ page, consoleErrors }) => {
  await openLab(page, `technique=tiling-repeat&compare=tiling-repeat&view=diff&t=2&${SMALL}`);
  const self = await page.evaluate(() => window.lab?.pixels());
  // A against itself: every pixel is the heatmap's zero colour
  const zero = [self?.data[0], self?.data[1], self?.data[2]];
  let off = 0;
  for (let i = 0; self && i < self.data.length; i += 4) if (self.data[i] !== zero[0] || self.data[i + 1] !== zero[1] || self.data[i + 2] !== zero[2]) off++;
  expect(off).toBe(0);
  await page.evaluate(() => window.lab?.set({ compare: 'tiling-voronoi' }));
  await expectRendered(page);
  await expect(page.locator('.ab-label').first()).toContainText('|A − B|');
  await expect(page.locator('#legend')).toContainText('/ 255');
  // without B the view is the shaded image: the legend says what it waits for, not a scale
  await page.evaluate(() => window.lab?.set({ compare: null }));
  await expect(page.locator('#legend')).toContainText('no technique B');
  await expect(page.locator('#legend')).not.toContainText('/ 255');
  // view=noise likewise without quality=reference
  await page.evaluate(() => window.lab?.set({ params: { view: 'noise' } }));
  await expect(page.locator('#legend')).toContainText('shown with quality = reference or brute');
  expect(consoleErrors).toEqual([]);
});

test('the reference of tiling-repeat in the top view is smooth and matches the mip-mapped render', async ({ page, consoleErrors }) => {
  test.setTimeout(180_000);
  await openLab(page, `technique=tiling-repeat&camera=top&dist=12&t=2&samples=8&aniso=1&${SMALL}`);
  const plain = await captureCanvas(page);
  const ref = Array.from(await page.evaluate(async () => (await window.lab?.reference())?.data ?? new Uint8Array(0)));
  // one sample per pixel at the finest level: what the brute-force reference averages
  await page.evaluate(() => window.lab?.set({ params: { samples: 1, quality: 'brute' } }));
  await expect.poll(() => page.evaluate(() => window.lab?.state().params.quality)).toBe('brute');
  const single = Array.from(await page.evaluate(async () => (await window.lab?.reference())?.data ?? new Uint8Array(0)));
  const hf = (px: number[]): number => {
    let e = 0;
    for (let y = 0; y < H; y++)
      for (let x = 1; x < W; x++) {
        const i = (y * W + x) * 4;
        e += Math.abs((px[i] ?? 0) - (px[i - 4] ?? 0));
      }
    return e / (W * H);
  };
  const psnr = psnrOf(Uint8Array.from(ref), Uint8Array.from(plain));
  const eRef = hf(ref);
  const eOne = hf(single);
  expect(eRef, `high-frequency energy: reference ${eRef.toFixed(2)} vs one sample ${eOne.toFixed(2)}`).toBeLessThan(eOne * 0.92); // measured here: 31.9 vs 37.6
  expect(psnr, `reference vs plain mip-mapped render: PSNR ${psnr.toFixed(2)} dB`).toBeGreaterThan(27); // measured here: 28.5 dB
  expect(consoleErrors).toEqual([]);
});

test('the reference converges where brute force does not: its noise in lab.reference, view=noise, and a progress bar', async ({ page, consoleErrors }) => {
  test.setTimeout(300_000);
  const w = 240;
  const h = 136;
  await openLab(page, `technique=triplanar&t=2&samples=4&refine=0&size=${w}x${h}`); // gui on: the bar lives there; the plain N x N (refinement: the next test)
  // N/2 against N, the same view: the filtered reference agrees with itself far better than brute force
  const agree = (quality: 'reference' | 'brute') =>
    page.evaluate(async (q) => {
      const r = await window.lab?.reference({ quality: q });
      return { n: r?.n, half: r?.noise?.n, psnr: r?.noise?.psnr ?? NaN, perPixel: r?.noise?.perPixel.length, max: Math.max(...(r?.noise?.perPixel ?? [])) };
    }, quality);
  const ref = await agree('reference');
  const brute = await agree('brute');
  expect(ref).toMatchObject({ n: 4, half: 2, perPixel: w * h });
  expect(ref.psnr, `self-agreement N=2 vs 4: reference ${ref.psnr.toFixed(2)} dB, brute ${brute.psnr.toFixed(2)} dB`).toBeGreaterThan(brute.psnr + 6);
  expect(ref.max).toBeGreaterThan(0); // silhouettes still differ: the estimate is not blind

  // quality=reference with view=noise: the bar shows strips while it renders, then the heatmap of |R(N/2) - R(N)|
  await page.evaluate(() => window.lab?.set({ params: { quality: 'reference', view: 'noise', gain: 8 } }));
  const bar = page.locator('#reference-progress');
  await expect(bar).toBeVisible();
  await expect(bar).toContainText(/reference, 4×4 rays \+ 2×2 for the noise view: \d+ \/ \d+ strips/);
  await expect(bar).toBeHidden({ timeout: 120_000 });
  const noise = await captureCanvas(page);
  // where the two agree the heatmap shows its cold end (HEAT_STOPS[0] = 0.05, 0.05, 0.3); they differ at edges
  let cold = 0;
  for (let i = 0; i < noise.length; i += 4) if (Math.abs((noise[i] ?? 0) - 13) <= 2 && Math.abs((noise[i + 2] ?? 0) - 77) <= 2) cold++;
  const share = cold / (w * h);
  expect(share, `share of pixels where the reference agrees with itself: ${share.toFixed(3)}`).toBeGreaterThan(0.2); // measured here: 0.35 at 240x136, N = 4
  expect(share).toBeLessThan(1);
  await expect(page.locator('#legend')).toContainText('reference noise');
  // the gain is the display's: the heatmap of the images already drawn, at once (no bar, no strip)
  await page.evaluate(() => window.lab?.set({ params: { gain: 32 } }));
  await expect(bar, 'a gain change draws no reference again').toBeHidden({ timeout: 1 });
  const hotter = await captureCanvas(page);
  let coldAt32 = 0;
  for (let i = 0; i < hotter.length; i += 4) if (Math.abs((hotter[i] ?? 0) - 13) <= 2 && Math.abs((hotter[i + 2] ?? 0) - 77) <= 2) coldAt32++;
  expect(coldAt32, `cold pixels at gain 32: ${coldAt32}, at 8: ${cold}`).toBeLessThan(cold);
  await page.evaluate(() => window.lab?.set({ params: { gain: 8 } }));
  expect(same(await captureCanvas(page), noise), 'back at gain 8: the same heatmap').toBe(0);
  // brute force in the same view is visibly noisier
  await page.evaluate(() => window.lab?.set({ params: { quality: 'brute' } }));
  await expect(bar).toBeVisible();
  await expect(bar).toBeHidden({ timeout: 120_000 });
  const bruteNoise = await captureCanvas(page);
  let coldBrute = 0;
  for (let i = 0; i < bruteNoise.length; i += 4) if (Math.abs((bruteNoise[i] ?? 0) - 13) <= 2 && Math.abs((bruteNoise[i + 2] ?? 0) - 77) <= 2) coldBrute++;
  expect(coldBrute / (w * h), `agreeing pixels: brute ${(coldBrute / (w * h)).toFixed(3)} vs reference ${share.toFixed(3)}`).toBeLessThan(share);
  // bad input never breaks it
  const bad = await page.evaluate(() => window.lab?.reference({ samples: 0 }).then(() => 'rendered', (e: Error) => e.message));
  expect(bad).toMatch(/samples must be/);
  const badCrop = await page.evaluate(() => window.lab?.reference({ crop: [-5, 0, 1e9, 3] }).then(() => 'rendered', (e: Error) => e.message));
  expect(badCrop).toMatch(/crop must be/);
  expect(consoleErrors).toEqual([]);
});

const CROP = { x: 1, y: 1, width: 101, height: 67 };

test('the reference refines where N/2 and N disagree: those pixels drawn again at 2N, the rest untouched, on the page as in lab.reference', async ({ page, consoleErrors }) => {
  test.setTimeout(300_000);
  const [w, h] = [160, 90];
  await openLab(page, `technique=tiling-hex&t=2&samples=4&size=${w}x${h}`);
  const r = await page.evaluate(async ([threshold, threshold2, w]) => {
    const lab = window.lab;
    if (!lab) throw new Error('no lab');
    const plain = await lab.reference({ refine: 0 });
    const one = await lab.reference({ refine: 1 });
    const fine = await lab.reference({ samples: 8, refine: 0, noise: false });
    const two = await lab.reference({ refine: 2 });
    const three = await lab.reference({ refine: 3 });
    const flat = await lab.reference({ refine: 2, thresholds: [1, 1] }); // another rule: the second level at 1 level too
    const quiet = await lab.reference({ noise: false }); // the page's default, refine 3: refined all the same
    // a crop from odd coordinates: drawn over whole quads, so refined as the whole image is; black beside it
    const [cx, cy, cw, ch] = [3, 5, 51, 41];
    const cropped = await lab.reference({ crop: [cx, cy, cw, ch] });
    const none = new Float32Array(0);
    const half = plain.noise?.levels ?? none;
    // the rule: a 2x2 quad (from even x, y) is drawn again where N/2 and N differ by
    // REFINE_THRESHOLD levels or more in a channel at one of its pixels, in unrounded levels; at the
    // next level, among the pixels the first drew, where N and 2N differ by twice that
    const diff = (a: ArrayLike<number>, b: ArrayLike<number>, p: number) => Math.max(...[0, 1, 2].map((c) => Math.abs((a[4 * p + c] ?? 0) - (b[4 * p + c] ?? 0))));
    const quadOf = (p: number) => {
      const [x, y] = [(p % w) & ~1, Math.floor(p / w) & ~1];
      return [0, 1, w, w + 1].map((d) => y * w + x + d);
    };
    let masked = 0;
    let own = 0; // pixels over the threshold themselves
    let wrong = 0;
    const px = plain.data.length / 4;
    // the levels keep fractions of a level, and the bytes are their rounding (the GPU's)
    let fractional = 0;
    let offByMore = 0;
    for (let i = 0; i < plain.levels.length; i++) {
      const v = plain.levels[i] ?? 0;
      if (Math.abs(v - Math.round(v)) > 0.01) fractional++;
      if (!(Math.abs(v - (plain.data[i] ?? 0)) <= 0.5 + 1e-4)) offByMore++; // NaN counts
    }
    for (let p = 0; p < px; p++) {
      const m = quadOf(p).some((q) => diff(half, plain.levels, q) >= threshold);
      if (m) masked++;
      if (diff(half, plain.levels, p) >= threshold) own++;
      // drawn again: the 2N image, and N becomes the estimate's coarser one; elsewhere both as they
      // were: in levels and in bytes
      const [ref, coarser] = m ? [fine.levels, plain.levels] : [plain.levels, half];
      const [refBytes, coarserBytes] = m ? [fine.data, plain.data] : [plain.data, plain.noise?.image ?? none];
      if (diff(one.levels, ref, p) !== 0 || diff(one.noise?.levels ?? none, coarser, p) !== 0) wrong++;
      if (diff(one.data, refBytes, p) !== 0 || diff(one.noise?.image ?? none, coarserBytes, p) !== 0) wrong++;
    }
    const first = (p: number) => quadOf(p).some((q) => diff(half, plain.levels, q) >= threshold);
    let second = 0; // the second level's pixels by its threshold, from the first level's pair
    let under = 0; // of them, quads with a pixel over the first level's threshold only (drawn at 1, 1, 4 levels, the rule before)
    for (let p = 0; p < px; p++) {
      if (!first(p)) continue;
      const over = (t: number) => quadOf(p).some((q) => q < px && first(q) && diff(one.noise?.levels ?? none, one.levels, q) >= t);
      if (over(threshold2)) second++;
      else if (over(threshold)) under++;
    }
    let cropWrong = 0;
    let beside = 0;
    let inCrop = 0;
    for (let p = 0; p < px; p++) {
      const [x, y] = [p % w, Math.floor(p / w)];
      if (x >= cx && x < cx + cw && y >= cy && y < cy + ch) {
        if (diff(cropped.data, three.data, p) !== 0 || diff(cropped.levels, three.levels, p) !== 0) cropWrong++;
        if (quadOf(p).some((q) => diff(half, plain.levels, q) >= threshold)) inCrop++;
      } else if (diff(cropped.data, new Uint8Array(4 * px), p) !== 0 || diff(cropped.levels, new Float32Array(4 * px), p) !== 0) beside++;
    }
    const pair = (x: { levels: Float32Array; noise?: { levels: Float32Array } }) => [Array.from(x.noise?.levels ?? []), Array.from(x.levels)];
    const quietSame = quiet.noise === undefined && quiet.data.every((v, i) => v === three.data[i]);
    return { float: plain.float, fractional, offByMore, values: plain.levels.length, cropWrong, beside, inCrop, cropRefined: cropped.noise?.refined, quietSame, px, masked, own, wrong, second, under, one: one.noise?.refined, two: two.noise?.refined, three: three.noise?.refined, flat: flat.noise?.refined, pairs: [pair(plain), pair(one), pair(two), pair(three)], threeData: Array.from(three.data) };
  }, [REFINE_THRESHOLD, refineThreshold(2), w] as const);
  expect(r.float, 'the reference draws to RGBA32F (EXT_color_buffer_float; SwiftShader has it)').toBe(true);
  expect(r.fractional, `values of ${r.values} off a whole level by more than 0.01`).toBeGreaterThan(r.values / 10);
  expect(r.offByMore, 'bytes more than half a level from their levels').toBe(0);
  expect(r.masked, `${r.masked} of ${r.px} pixels`).toBeGreaterThan(0);
  // a part of the image (the horizon band and the edges: 9500 of 14400 pixels at this small size,
  // from 5856 over the threshold), their quads: up to 4 pixels for one
  expect(r.masked).toBeLessThan(r.px);
  expect(r.masked).toBeGreaterThan(r.own);
  expect(r.masked).toBeLessThanOrEqual(4 * r.own);
  expect(r.wrong, 'pixels that are not what the rule says').toBe(0);
  expect(r.cropWrong, 'pixels of an odd crop that differ from the whole refined image').toBe(0);
  expect(r.beside, 'pixels beside the crop that are not black').toBe(0);
  expect(r.cropRefined?.[0], 'the first level counts the crop\'s own pixels').toEqual({ n: 8, pixels: r.inCrop });
  expect(r.quietSame, 'lab.reference({ noise: false }) is the refined image, without its estimate').toBe(true);
  expect(r.one).toEqual([{ n: 8, pixels: r.masked }]);
  expect(r.two?.[0]).toEqual({ n: 8, pixels: r.masked });
  expect(r.two?.[1]).toEqual({ n: 16, pixels: r.second }); // only where N and 2N still disagree, by twice the first threshold
  expect(r.second).toBeLessThan(r.masked);
  expect(r.under, 'quads the doubled threshold leaves at 2N that the first one would draw again').toBeGreaterThan(0);
  // lab.reference({ thresholds }) draws by the rule asked for: at 1 level the second level takes those too
  expect(r.flat).toEqual([{ n: 8, pixels: r.masked }, { n: 16, pixels: r.second + r.under }]);
  expect(r.three?.slice(0, 2)).toEqual(r.two);
  expect(r.three?.[2]?.n).toBe(32);
  expect(r.three?.[2]?.pixels ?? Infinity).toBeLessThan(r.second);
  // each level lowers the estimate: measured here 36.1, 39.4, 46.1, 49.6 dB (160x90, N = 4, the adaptive grid, thresholds 1, 2, 4; 10372, 5908 and 368 pixels of 14400 refined, on unrounded levels; session 20, 2 levels at each: 36.1, 39.6, 46.1 with 9860 then 5852; N x N: 35.3, 42.3, 47.3)
  const floors = r.pairs.map(([a = [], b = []]) => psnrOf(Float32Array.from(a), Float32Array.from(b)));
  const [f0 = 0, f1 = 0, f2 = 0, f3 = 0] = floors;
  console.log(`refinement, tiling-hex 160x90, N = 4: floors ${floors.map((f) => f.toFixed(1)).join(', ')} dB at 0, 1, 2, 3 levels; ${JSON.stringify(r.three)} refined of ${r.px} (${r.own} over the threshold; ${r.under} pixels left at 2N by the doubled one)`);
  expect(f1, `floors ${floors.map((f) => f.toFixed(1)).join(', ')} dB`).toBeGreaterThan(f0 + 2);
  expect(f2).toBeGreaterThan(f1 + 2);
  expect(f3).toBeGreaterThan(f2);
  // the page's reference view refines alike: its bar says so, and it ends on lab.reference's image
  await page.evaluate(() => window.lab?.set({ params: { quality: 'reference' } }));
  const bar = page.locator('#reference-progress');
  await expect(bar).toContainText(/reference, 4×4 rays \+ 2×2 for where to refine/);
  await expect(bar).toContainText(/refining \d+ pixels at 8×8 rays/, { timeout: 120_000 });
  await expect(bar).toBeHidden({ timeout: 120_000 });
  const shown = await captureCanvas(page);
  expect(same(shown, r.threeData), 'page reference vs lab.reference, refine 3 (the default)').toBe(0);
  // and a PNG of it, in one draw and in tiles of 64 (each refines its own pixels alike)
  const pngs = await page.evaluate(async (crop) => {
    const lab = window.lab;
    if (!lab) throw new Error('no lab');
    const b64 = async (b: Blob) => Buffer64(new Uint8Array(await b.arrayBuffer()));
    const Buffer64 = (u: Uint8Array) => btoa(Array.from(u, (c) => String.fromCharCode(c)).join(''));
    // and a crop from an odd row and column, in tiles of 64 (tiles from odd rows: drawn over whole quads of the image)
    return [await b64(await lab.screenshot()), await b64(await lab.screenshot({ tile: 64 })), await b64(await lab.screenshot({ tile: 64, crop }))];
  }, CROP);
  for (const [i, b] of pngs.entries()) {
    const png = PNG.sync.read(Buffer.from(b, 'base64'));
    const c = i === 2 ? CROP : { x: 0, y: 0, width: w, height: h };
    expect([png.width, png.height]).toEqual([c.width, c.height]);
    let differ = 0;
    for (let y = 0; y < c.height; y++)
      for (let x = 0; x < c.width * 4; x++) if (png.data[y * c.width * 4 + x] !== r.threeData[(h - 1 - (c.y + y)) * w * 4 + c.x * 4 + x]) differ++;
    expect(differ, `bytes of the ${['one-draw', 'tiled', 'cropped and tiled'][i]} PNG that differ from lab.reference`).toBe(0);
  }
  expect(consoleErrors).toEqual([]);
});

test('reflight=linear: the reference averages and filters in linear light, so at the horizon it meets brute force where the encoded one stays darker; the page shows it alike', async ({ page, consoleErrors }) => {
  test.setTimeout(300_000);
  const [w, h] = [160, 90];
  await openLab(page, `technique=triplanar&t=2&samples=4&size=${w}x${h}`);
  // the horizon band of the orbit view (GL rows from the bottom), where fog makes the shading convex
  // in the albedo: measured there, the encoded reference is 2.9 levels darker than brute force at
  // N = 16, the linear one 0.4 brighter (refine 3; with 2 levels: 3.6 and 0.7; brute force itself
  // still gains ~0.2 from N = 8 to 16)
  const crop = [0, 48, w, 20] as const;
  const r = await page.evaluate(async ([crop, w]) => {
    const lab = window.lab;
    if (!lab) throw new Error('no lab');
    const [x0, y0, cw, ch] = crop;
    const mean = (px: Uint8Array) => {
      let s = 0;
      for (let y = y0; y < y0 + ch; y++) for (let x = x0; x < x0 + cw; x++) for (let c = 0; c < 3; c++) s += px[(y * w + x) * 4 + c] ?? 0;
      return s / (3 * cw * ch);
    };
    const out: Record<string, number> = {};
    for (const light of ['encoded', 'linear']) {
      await lab.set({ params: { reflight: light } });
      const ref = await lab.reference({ crop: [...crop] });
      const brute = await lab.reference({ quality: 'brute', samples: 16, crop: [...crop] });
      out[light] = mean(ref.data) - mean(brute.data);
      out[`${light}-mean`] = mean(ref.data);
    }
    const whole = await lab.reference({});
    return { bias: out, whole: Array.from(whole.data) };
  }, [crop, w] as const);
  const b = r.bias;
  console.log(`horizon band, reference N=4 minus brute force N=16: encoded ${b.encoded?.toFixed(2)} levels, linear ${b.linear?.toFixed(2)}`);
  expect(b.encoded ?? 0, 'the encoded reference is darker than brute force at the horizon').toBeLessThan(-2);
  expect(Math.abs(b.linear ?? Infinity), 'the linear-light reference is within a third of that').toBeLessThan(Math.abs(b.encoded ?? 0) / 3);
  expect(b['linear-mean'] ?? 0, 'and brighter than the encoded one').toBeGreaterThan((b['encoded-mean'] ?? 0) + 2);
  // the page's reference view with reflight=linear ends on lab.reference's image
  await page.evaluate(() => window.lab?.set({ params: { quality: 'reference' } }));
  const bar = page.locator('#reference-progress');
  await expect(bar).toBeVisible();
  await expect(bar).toBeHidden({ timeout: 120_000 });
  expect(same(await captureCanvas(page), r.whole), 'page reference vs lab.reference, reflight=linear').toBe(0);
  expect(consoleErrors).toEqual([]);
});

test('refgrid=adaptive: where a pixel\'s footprint is long the rays follow it, nearer brute force at the horizon than the N x N grid; the sky keeps N x N; the page shows either alike', async ({ page, consoleErrors }) => {
  test.setTimeout(300_000);
  const [w, h] = [160, 90];
  await openLab(page, `technique=triplanar&t=2&samples=8&size=${w}x${h}`);
  // the horizon band (GL rows from the bottom) as in the reflight test, and the sky above it
  const band = [0, 48, w, 20] as const;
  const sky = [0, 80, w, 10] as const;
  const r = await page.evaluate(async ([band, sky, w]) => {
    const lab = window.lab;
    if (!lab) throw new Error('no lab');
    const pixels = ([x0, y0, cw, ch]: readonly number[]) => {
      const out: number[] = [];
      for (let y = y0 ?? 0; y < (y0 ?? 0) + (ch ?? 0); y++) for (let x = x0 ?? 0; x < (x0 ?? 0) + (cw ?? 0); x++) out.push((y * w + x) * 4);
      return out;
    };
    const mean = (px: Float32Array, at: number[]) => at.reduce((s, i) => s + (px[i] ?? 0) + (px[i + 1] ?? 0) + (px[i + 2] ?? 0), 0) / (3 * at.length);
    const inBand = pixels(band);
    const brute = await lab.reference({ quality: 'brute', samples: 32, crop: [...band] });
    const adaptive = await lab.reference({});
    const square = await lab.reference({ aspect: 1 });
    const differ = (at: number[]) => at.filter((i) => [0, 1, 2].some((c) => Math.abs((adaptive.levels[i + c] ?? 0) - (square.levels[i + c] ?? 0)) > 1e-4)).length;
    await lab.set({ params: { refgrid: 'square' } });
    const asked = await lab.reference({});
    return {
      adaptive: mean(adaptive.levels, inBand) - mean(brute.levels, inBand),
      square: mean(square.levels, inBand) - mean(brute.levels, inBand),
      bandDiffer: differ(inBand),
      bandPixels: inBand.length,
      skyDiffer: differ(pixels(sky)),
      paramSame: asked.levels.every((v, i) => v === square.levels[i]),
      squareData: Array.from(square.data),
    };
  }, [band, sky, w] as const);
  console.log(`horizon band, reference N=8 minus brute force N=32: adaptive grid ${r.adaptive.toFixed(2)} levels, N x N ${r.square.toFixed(2)}; ${r.bandDiffer} of ${r.bandPixels} band pixels differ`);
  expect(r.square, 'the N x N reference is darker than brute force at the horizon (the encoded bias)').toBeLessThan(-2);
  expect(r.adaptive, 'the adaptive grid is darker too').toBeLessThan(0);
  // measured: -2.21 against -2.83 levels at this size, refine 3 (refine 2: -2.52 against -3.20; at 480x270: -0.73 against -1.76, a 64x64 crop)
  expect(Math.abs(r.adaptive), 'but nearer brute force: its shares filter the long footprints right').toBeLessThan(0.9 * Math.abs(r.square));
  expect(r.bandDiffer, 'the grids differ where the footprint is long').toBeGreaterThan(r.bandPixels / 2);
  expect(r.skyDiffer, 'where the pilot ray sees the sky the grid is N x N: the same image').toBe(0);
  expect(r.paramSame, 'refgrid=square is lab.reference({ aspect: 1 })').toBe(true);
  // the page's view with refgrid=square draws the same
  await page.evaluate(() => window.lab?.set({ params: { quality: 'reference' } }));
  const bar = page.locator('#reference-progress');
  await expect(bar).toBeVisible();
  await expect(bar).toBeHidden({ timeout: 120_000 });
  expect(same(await captureCanvas(page), r.squareData), 'page reference vs lab.reference, refgrid=square').toBe(0);
  expect(consoleErrors).toEqual([]);
});

test('a reference reads no texel for a blend term of weight 0 (two of triplanar\'s planes on the ground, tiling-offset\'s points outside its band): the same levels and noise as when every fetch is read', async ({ page, consoleErrors }) => {
  test.setTimeout(180_000);
  // the values the page gives the shader's switch, by uniform name: the comparison below means
  // something only if lab.reference({ everyFetch: true }) reaches it (twgl ignores an unknown name)
  await page.addInitScript(() => {
    const names = new WeakMap<WebGLUniformLocation, string>();
    const seen: number[] = [];
    (window as unknown as { __everyFetch: number[] }).__everyFetch = seen;
    const P = WebGL2RenderingContext.prototype;
    const locate = P.getUniformLocation;
    P.getUniformLocation = function (program, name) {
      const l = locate.call(this, program, name);
      if (l) names.set(l, name);
      return l;
    };
    const set1i = P.uniform1i;
    P.uniform1i = function (l, v) {
      if (l && names.get(l) === 'u_refEveryFetch') seen.push(Number(v));
      set1i.call(this, l, v);
    };
    const set1iv = P.uniform1iv;
    P.uniform1iv = function (l: WebGLUniformLocation | null, v: Int32List, ...rest: number[]) {
      if (l && names.get(l) === 'u_refEveryFetch') seen.push(Number(v[0]));
      set1iv.call(this, l, v, ...rest);
    };
  });
  await openLab(page, 'technique=triplanar&t=2&samples=4&size=160x90');
  const r = await page.evaluate(async () => {
    const lab = window.lab;
    if (!lab) throw new Error('no lab');
    const seen = (window as unknown as { __everyFetch: number[] }).__everyFetch;
    const out: { technique: string; levels: number; noise: number; refined: string; refinedEvery: string; switchSkip: number[]; switchEvery: number[] }[] = [];
    for (const technique of ['triplanar', 'biplanar', 'biplanar-adaptive', 'tiling-offset']) {
      await lab.set({ technique });
      seen.length = 0;
      const skip = await lab.reference({});
      const switchSkip = [...new Set(seen)];
      seen.length = 0;
      const every = await lab.reference({ everyFetch: true });
      const switchEvery = [...new Set(seen)];
      const differ = (a: Float32Array | undefined, b: Float32Array | undefined) => (a && b && a.length === b.length ? a.reduce((n, v, i) => n + (v === b[i] ? 0 : 1), 0) : -1);
      const levels = (x: typeof skip) => (x.noise?.refined ?? []).map((l) => `${l.pixels}@${l.n}`).join(' ');
      out.push({ technique, levels: differ(skip.levels, every.levels), noise: differ(skip.noise?.levels, every.noise?.levels), refined: levels(skip), refinedEvery: levels(every), switchSkip, switchEvery });
    }
    return out;
  });
  for (const t of r) {
    expect(t.levels, `${t.technique}: reference levels that differ when weight-0 terms are read too`).toBe(0);
    expect(t.noise, `${t.technique}: noise-estimate levels that differ`).toBe(0);
    expect(t.refined, `${t.technique}: the same pixels refined`).toBe(t.refinedEvery);
    expect(t.refined, `${t.technique}: refinement ran (the comparison covers the refined levels too)`).not.toBe('');
    expect(t.switchSkip, `${t.technique}: every draw of the default reference set u_refEveryFetch to false`).toEqual([0]);
    expect(t.switchEvery, `${t.technique}: every draw with everyFetch set it to true`).toEqual([1]);
  }
  await expect(page.evaluate(() => window.lab?.reference({ everyFetch: 1 as unknown as boolean }))).rejects.toThrow('everyFetch must be true or false');
  expect(consoleErrors).toEqual([]);
});

test('quality=reference with view=fetches: each ray counts its own fetches, so the reference shows the heat of the plain view where every pixel runs the same count', async ({ page, consoleErrors }) => {
  // triplanar: 3 fetches in every pixel (section 1 of the report), so every ray's heat is the plain
  // pixel's and the mean of N x N of them too, but at the silhouettes (rays on two sides); a count
  // summed over the rays would read N x N times 3, the top of the heatmap
  const [w, h] = [160, 90];
  await openLab(page, `technique=triplanar&t=2&view=fetches&size=${w}x${h}`);
  const plain = await captureCanvas(page);
  const r = await page.evaluate(async () => {
    const lab = window.lab;
    if (!lab) throw new Error('no lab');
    return Array.from((await lab.reference({ samples: 2, refine: 0, noise: false })).data);
  });
  let equal = 0;
  for (let p = 0; p < w * h; p++) if ([0, 1, 2].every((c) => Math.abs((r[4 * p + c] ?? 0) - (plain[4 * p + c] ?? 0)) <= 2)) equal++;
  expect(equal, `pixels of the reference's fetch view within 2 levels of the plain one, of ${w * h}`).toBeGreaterThan(0.9 * w * h);
  expect(consoleErrors).toEqual([]);
});

test('lab.measure: fetches, GPU time by timer query growing with a heavier shader, error vs reference, A vs B', async ({ page, consoleErrors }) => {
  test.setTimeout(240_000);
  // objects=dominant: one evaluation per pixel, each method's own fetch count on the objects too
  await openLab(page, `technique=tiling-repeat&compare=tiling-voronoi&objects=dominant&t=2&samples=2&size=240x135&gui=0`);
  const m = await page.evaluate(() => window.lab?.measure({ draws: 9 })); // B carries objects over from A
  if (!m) throw new Error('no measurement');
  expect(m.method).toBe('timer-query');
  expect(m.rows.map((r) => r.technique)).toEqual(['tiling-repeat', 'tiling-voronoi']);
  const [rep, vor] = m.rows;
  for (const [row, slug] of [[rep, 'tiling-repeat'], [vor, 'tiling-voronoi']] as const) {
    const n = findTechnique(slug)?.fetches;
    expect(row?.fetches, slug).toMatchObject({ mean: n, max: n });
  }
  for (const r of m.rows) {
    expect(r.gpu.medianMs).toBeGreaterThan(0);
    expect(r.gpu.minMs).toBeLessThanOrEqual(r.gpu.medianMs);
    expect(r.gpu.maxMs).toBeGreaterThanOrEqual(r.gpu.medianMs);
    expect(r.reference?.ssim).toBeGreaterThan(0);
    expect(r.reference?.ssim).toBeLessThanOrEqual(1);
    // the reference's own noise over the same pixels: finer than the technique's error against it
    expect(r.reference?.floor?.psnr ?? 0, JSON.stringify(r.reference)).toBeGreaterThan(r.reference?.psnr ?? Infinity);
  }
  expect(vor?.gpu.medianMs ?? 0, `voronoi ${vor?.gpu.medianMs} ms vs repeat ${rep?.gpu.medianMs} ms`).toBeGreaterThan((rep?.gpu.medianMs ?? 0) * 1.2);
  expect(rep?.vsUntextured ?? 0).toBeGreaterThan(1);
  expect(m.ab?.psnr).toBeGreaterThan(5);
  expect(m.ab?.ssim).toBeLessThan(1);

  // the page's Measure button shows the same kind of table, with copy as Markdown
  await openLab(page, 'technique=tiling-repeat&t=2&samples=2&size=240x135');
  await page.getByText('Measure', { exact: true }).click();
  await expect(page.locator('#measure table')).toContainText('tiling-repeat', { timeout: 120_000 });
  await expect(page.locator('#measure')).toContainText('copy as Markdown');
  await expect(page.locator('#measure table')).toContainText('ref noise floor');
  expect(consoleErrors).toEqual([]);
});

test('with time running a measurement renders one instant: its figures equal those of the page paused at that time', async ({ page, consoleErrors }) => {
  test.setTimeout(180_000);
  // biplanar: the sun moves with iTime, so images drawn at two times differ
  await openLab(page, 'technique=biplanar&samples=2&size=240x135&gui=0');
  await expect.poll(() => page.evaluate(() => window.lab?.state().time ?? 0)).toBeGreaterThan(0.3);
  const figures = () => page.evaluate(async () => {
    const m = await window.lab?.measure({ draws: 3 });
    if (!m) throw new Error('no measurement');
    const r = m.rows[0]?.reference;
    return { time: m.time, psnr: r?.psnr, floor: r?.floor?.psnr, fetches: m.rows[0]?.fetches.mean, after: window.lab?.state().time ?? 0 };
  });
  const running = await figures();
  expect(running.after, 'the page ran on during the measurement').toBeGreaterThan(running.time);
  await page.evaluate((t) => window.lab?.set({ paused: true, time: t }), running.time);
  const paused = await figures();
  expect(paused.time).toBe(running.time);
  // the same instant, the same numbers: the N/2 pass of the floor and the image were not drawn later
  expect(running).toMatchObject({ psnr: paused.psnr, floor: paused.floor, fetches: paused.fetches });
  expect(running.floor ?? 0).toBeGreaterThan(running.psnr ?? Infinity);
  expect(consoleErrors).toEqual([]);
});

test('bad input: unknown compare slug, N out of range, measuring over a compile error', async ({ page, consoleErrors }) => {
  await openLab(page, `technique=triplanar&compare=nope&samples=99&t=2&${SMALL}`);
  await expectRendered(page);
  await expect(page.locator('#warnings')).toContainText('compare: "nope" does not exist');
  await expect(page.locator('#warnings')).toContainText('samples: 99 is outside 1..16; clamped to 16');
  expect(await page.evaluate(() => window.lab?.state().compare)).toBeNull();
  await page.evaluate(() => window.lab?.set({ compare: 'also-nope' }));
  await expect(page.locator('#warnings')).toContainText('also-nope');
  await expectRendered(page);

  // a compile error on screen: measuring says so clearly, and the view keeps running
  const good = await captureCanvas(page);
  await page.evaluate(() => window.lab?.edit('techniques/triplanar.glsl', 'void mainImage(out vec4 c, in vec2 p) { c = oops; }'));
  await expect(page.locator('#errors')).toContainText('techniques/triplanar.glsl:1');
  const msg = await page.evaluate(() => window.lab?.measure().then(() => 'measured', (e: Error) => e.message));
  expect(msg).toMatch(/Fix the compile error first \(techniques\/triplanar\.glsl:1/);
  await page.evaluate(() => window.lab?.set({}));
  expect(same(good, await captureCanvas(page))).toBe(0);
  await page.evaluate(() => window.lab?.revert('techniques/triplanar.glsl'));
  expect(await page.evaluate(() => window.lab?.errors())).toEqual([]);
  // the same through the Measure button: its refusal goes away once the error is fixed
  await openLab(page, 'technique=triplanar&t=2&samples=2&size=240x135');
  await page.evaluate(() => window.lab?.edit('techniques/triplanar.glsl', 'void mainImage(out vec4 c, in vec2 p) { c = oops; }'));
  await page.getByText('Measure', { exact: true }).click();
  await expect(page.locator('#measure')).toContainText('Fix the compile error first');
  await page.evaluate(() => window.lab?.revert('techniques/triplanar.glsl'));
  await expect(page.locator('#measure')).toBeHidden();
  expect(consoleErrors).toEqual([]);
});
