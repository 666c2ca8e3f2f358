// The mapping techniques measured, not eyeballed: fetch counts, biplanar against a one-fetch
// reference, NaN/Inf at every k, where texture() and textureGrad() differ, and how many silhouette
// pixels each derivative method gets wrong. Numbers go into the assertion messages and the log.
import { MAPPING } from '../src/registry/mapping';
import { CANVAS_ONLY, SMALL, axes, canvas, expect, expectRendered, fetches, openLab, probe, set, test } from './fixtures';
import {
  and,
  channel,
  count,
  diffMask,
  dilate,
  edgeMask,
  levelMismatch,
  maskOf,
  mipLevels,
  not,
  pixelDiff,
  quadMask,
} from './images';

const byslug = (slug: string): (typeof MAPPING)[number] => {
  const t = MAPPING.find((x) => x.slug === slug);
  if (!t) throw new Error(`no ${slug} in the registry`);
  return t;
};
const pct = (a: number, b: number): string => `${((100 * a) / Math.max(b, 1)).toFixed(1)}%`;
const log = (line: string): void => console.log(`[mapping] ${line}`);

test(`fetch counts as the registry says (${MAPPING.map((t) => `${t.slug} ${t.fetchesMin === undefined ? '' : `${t.fetchesMin}..`}${t.fetches}`).join(', ')}), gradients either way, ray-differentials 1 on the ground`, async ({ page, consoleErrors }) => {
  await openLab(page, `technique=triplanar&t=2&${SMALL}`);
  await expectRendered(page);
  for (const t of MAPPING) {
    await set(page, t.slug, {});
    const f = await fetches(page);
    const msg = `${t.slug} (registry says ${t.fetches}): ${JSON.stringify(f)}`;
    log(msg);
    expect(f?.pixels, msg).toBeGreaterThan(50_000);
    expect(f?.max, msg).toBe(t.fetches);
    expect(f?.nonFinite, msg).toBe(0);
    // fetchesMin: the count varies per pixel (ray-differentials' planar ground, biplanar-adaptive's zone)
    if (t.fetchesMin === undefined) expect(f?.mean, msg).toBe(t.fetches);
    else {
      expect(f?.mean, msg).toBeGreaterThan(t.fetchesMin);
      expect(f?.mean, msg).toBeLessThan(t.fetches);
    }
  }

  // parameter-dependent counts (normal maps): every option, exactly
  for (const t of MAPPING) {
    if (!t.fetchesBy) continue;
    for (const [option, n] of Object.entries(t.fetchesBy.counts)) {
      await set(page, t.slug, { [t.fetchesBy.param]: option });
      const f = await fetches(page);
      const msg = `${t.slug} ${t.fetchesBy.param}=${option} (registry says ${n}): ${JSON.stringify(f)}`;
      log(msg);
      expect(f, msg).toMatchObject({ mean: n, max: n, nonFinite: 0 });
    }
  }

  for (const lookup of ['texture', 'grad']) {
    await set(page, 'gradients', { lookup, camera: 'seam' });
    const f = await fetches(page);
    const n = byslug('gradients').fetches;
    expect(f, `gradients lookup=${lookup}: ${JSON.stringify(f)}`).toMatchObject({ mean: n, max: n });
  }
  // ray-differentials: the top view sees only ground (planar: 1), the orbit view mixes in objects
  await set(page, 'ray-differentials', { camera: 'top' });
  const top = await fetches(page);
  expect(top, `ray-differentials, ground only: ${JSON.stringify(top)}`).toMatchObject({ mean: 1, max: 1 });
  await set(page, 'ray-differentials', { camera: 'orbit', mapping: 'triplanar' });
  const tri = await fetches(page);
  log(`ray-differentials orbit, triplanar objects: ${JSON.stringify(tri)}`);
  expect(tri?.max, JSON.stringify(tri)).toBe(byslug('triplanar').fetches);
  expect(tri?.mean, JSON.stringify(tri)).toBeGreaterThan(1);
  expect(consoleErrors).toEqual([]);
});

test('biplanar at the default k equals one planar textureGrad fetch on axis-aligned faces', async ({ page, consoleErrors }) => {
  for (const camera of ['orbit', 'seam']) {
    await openLab(page, `technique=biplanar&t=2&camera=${camera}&${SMALL}`);
    await expectRendered(page);
    expect(await page.evaluate(() => window.lab?.state().params.k)).toBe(8);
    const bip = await canvas(page);
    const ref = await probe(page, 'planar-reference');
    const ax = await probe(page, 'scene-axes');
    const aligned = maskOf(channel(ax, 2), (v) => v > 127);
    const major = Uint8Array.from(channel(ax, 0), (v) => Math.floor(v / 3));
    const perAxis = [0, 0, 0];
    let maxIn = 0;
    let diffOut = 0;
    for (let i = 0; i < aligned.length; i++) {
      const d = pixelDiff(bip, ref, i);
      if (aligned[i]) {
        maxIn = Math.max(maxIn, d);
        const a = major[i] ?? 0;
        perAxis[a] = (perAxis[a] ?? 0) + 1;
      } else if (d > 2) diffOut++;
    }
    const n = count(aligned);
    const msg =
      `camera=${camera}: ${n} axis-aligned pixels (x ${perAxis[0]}, y ${perAxis[1]}, z ${perAxis[2]} faces), largest channel difference there ${maxIn}; ` +
      `elsewhere ${diffOut} of ${aligned.length - n} pixels differ (> 2): the blend regions`;
    log(`biplanar vs planar reference, ${msg}`);
    expect(n, msg).toBeGreaterThan(camera === 'orbit' ? 40_000 : 3_000);
    // the box's x and z faces too, not only the ground's y plane
    if (camera === 'orbit') for (const c of perAxis) expect(c, msg).toBeGreaterThan(1_000);
    expect(maxIn, msg).toBe(0);
  }
  expect(consoleErrors).toEqual([]);
});

test('no NaN or Inf at k = 1, 8, 64, 128: every direction, the exact cube diagonals, the scene', async ({ page, consoleErrors }) => {
  await openLab(page, `technique=biplanar&t=2&${SMALL}`);
  for (const k of [1, 8, 64, 128]) {
    const img = await probe(page, 'biplanar-weights', { k });
    const bad = maskOf(channel(img, 0), (v) => v > 127);
    const ok = maskOf(channel(img, 1), (v) => v > 127);
    const naive = maskOf(channel(img, 2), (v) => v > 127);
    // the 8 exact diagonals are the first 8 pixels of the bottom row (GL order)
    const diag = Array.from({ length: 8 }, (_, x) => ({ bad: bad[x], ok: ok[x], naive: naive[x] }));
    const msg =
      `k=${k}: ${count(bad)} non-finite of ${bad.length} directions, ${bad.length - count(ok)} with weights outside 0..1 or not summing to 1; ` +
      `exact diagonals bad ${diag.filter((d) => d.bad).length}/8, ok ${diag.filter((d) => d.ok).length}/8; ` +
      `the unguarded pow(w, k/8)/(w.x+w.y) is NaN/Inf at ${count(naive)} directions (${diag.filter((d) => d.naive).length}/8 diagonals)`;
    log(msg);
    expect(count(bad), msg).toBe(0);
    expect(count(ok), msg).toBe(bad.length);
    // the check can see a NaN: the unguarded division of texture-mapping-advanced.md does produce one at the diagonal at k=128
    if (k === 128) expect(diag.filter((d) => d.naive).length, msg).toBe(8);
    if (k <= 64) expect(count(naive), msg).toBe(0);

    for (const camera of ['orbit', 'seam']) {
      await set(page, 'biplanar', { k, camera });
      const f = await fetches(page);
      expect(f?.nonFinite, `biplanar scene, k=${k}, camera=${camera}: ${JSON.stringify(f)}`).toBe(0);
    }
  }
  expect(consoleErrors).toEqual([]);
});

test('the objects lie inside the bounding box where the scene\'s marches stop: every point m outside it is at least m from every object', async ({ page, consoleErrors }) => {
  await openLab(page, `technique=triplanar&t=2&${SMALL}`);
  const img = await probe(page, 'scene-box');
  const ok = channel(img, 0);
  const beyond = channel(img, 1);
  const margin = channel(img, 2);
  // per margin (the probe writes each pixel's cell row in b): the points checked and how close an object comes
  const rows = [0, 1, 2].map((level) => ({ level, points: 0, failed: 0, closest: 255 }));
  for (let i = 0; i < ok.length; i++) {
    const r = rows[margin[i] ?? 0];
    if (!r) throw new Error(`scene-box: margin index ${margin[i]} at pixel ${i}`);
    r.points++;
    if ((ok[i] ?? 0) < 128) r.failed++;
    r.closest = Math.min(r.closest, beyond[i] ?? 255);
  }
  const msg = rows.map((r) => `margin ${['0.002', '0.05', '0.17'][r.level]}: ${r.failed} of ${r.points} points nearer an object than the margin, the nearest ${r.closest / 100} beyond it`).join('; ');
  log(msg);
  for (const r of rows) {
    expect(r.points, msg).toBeGreaterThan(0);
    expect(r.failed, msg).toBe(0);
  }
  // the box is tight: the sphere touches its +z face, so somewhere an object is within 0.005 of the margin
  expect(Math.min(...rows.map((r) => r.closest)), msg).toBe(0);
  expect(consoleErrors).toEqual([]);
});

test('gradients: texture() differs from textureGrad() on the axis-switch lines and nearly nowhere else', async ({ page, consoleErrors }) => {
  // hardware derivatives for the grad lookup: then both differentiate in screen space and differ
  // ONLY in the coordinate they differentiate (jumping vs continuous), so silhouettes cancel out
  await openLab(page, `technique=gradients&t=2&camera=seam&derivatives=hardware&lookup=texture&${SMALL}`);
  await expectRendered(page);
  const tex = await canvas(page);
  await set(page, 'gradients', { lookup: 'grad' });
  const grad = await canvas(page);
  const { planes, major, id, width, height } = await axes(page);
  const switchQuads = quadMask(planes, width, height); // major or median axis differs inside the quad
  const majorQuads = and(quadMask(major, width, height), not(quadMask(id, width, height))); // on one object
  const textured = maskOf(id, (v) => v > 0);

  const diff = diffMask(tex, grad, 4);
  const nDiff = count(diff);
  const inLines = count(and(diff, dilate(switchQuads, width, height, 1)));
  const linesHit = count(and(majorQuads, diff));
  const msg =
    `${nDiff} pixels differ (> 4) of ${count(textured)} textured; ${inLines} (${pct(inLines, nDiff)}) lie on the axis-switch quads (+1 px); ` +
    `${count(majorQuads)} pixels lie in quads where the major axis flips on one object, ${linesHit} (${pct(linesHit, count(majorQuads))}) of them differ`;
  log(`gradients texture vs grad, derivatives=hardware: ${msg}`);
  expect(nDiff, msg).toBeGreaterThan(300);
  expect(inLines / nDiff, msg).toBeGreaterThan(0.97);
  expect(linesHit / count(majorQuads), msg).toBeGreaterThan(0.6);
  expect(nDiff / count(textured), msg).toBeLessThan(0.05);

  // view=mip: along those lines texture() takes a far coarser level than textureGrad()
  await set(page, 'gradients', { view: 'mip', lookup: 'texture' });
  const texMip = mipLevels(await canvas(page));
  await set(page, 'gradients', { lookup: 'grad' });
  const gradMip = mipLevels(await canvas(page));
  let n = 0;
  let coarser = 0;
  let finest = 0;
  let sumTex = 0;
  let sumGrad = 0;
  majorQuads.forEach((m, i) => {
    const a = texMip[i] ?? NaN;
    const b = gradMip[i] ?? NaN;
    if (!m || Number.isNaN(a) || Number.isNaN(b)) return;
    n++;
    sumTex += a;
    sumGrad += b;
    if (a >= b + 2) coarser++;
    if (a < 0.5) finest++;
  });
  const mipMsg =
    `on ${n} major-switch pixels: mean level texture() ${(sumTex / n).toFixed(2)}, textureGrad ${(sumGrad / n).toFixed(2)}; ` +
    `${coarser} (${pct(coarser, n)}) at least 2 levels coarser, ${finest} at the finest level (the issue expected the finest ` +
    `colour there; measured: the jump makes the derivative huge, so the sampler takes a COARSE level)`;
  log(`gradients view=mip: ${mipMsg}`);
  expect(n, mipMsg).toBeGreaterThan(200);
  expect(coarser / n, mipMsg).toBeGreaterThan(0.6);

  // for the record: with the default analytic derivatives grad also differs at silhouettes
  await set(page, 'gradients', { view: 'shaded', derivatives: 'analytic', lookup: 'texture' });
  const texA = await canvas(page);
  await set(page, 'gradients', { lookup: 'grad' });
  const diffA = diffMask(texA, await canvas(page), 4);
  const sil = dilate(edgeMask(id, width, height), width, height, 1);
  log(
    `gradients texture vs grad, derivatives=analytic: ${count(diffA)} differ; ${count(and(diffA, dilate(switchQuads, width, height, 1)))} on switch lines, ` +
      `${count(and(and(diffA, sil), not(dilate(switchQuads, width, height, 1))))} on silhouettes only, rest ${count(and(diffA, and(not(sil), not(dilate(switchQuads, width, height, 1)))))}`,
  );
  expect(consoleErrors).toEqual([]);
});

/** The derivative methods, as the registry offers them. */
const METHODS = (() => {
  const p = byslug('ray-differentials').params.find((x) => x.name === 'derivatives');
  return p?.kind === 'choice' ? p.options : [];
})();

test('ray-differentials: analytic gets markedly fewer silhouette pixels wrong than hardware (vs a supersampled reference)', async ({ page, consoleErrors }) => {
  test.setTimeout(180_000);
  await openLab(page, `technique=ray-differentials&t=2&left=same&view=mip&${SMALL}`);
  await expectRendered(page);
  const ref = await probe(page, 'ray-differentials-reference');
  const valid = maskOf(channel(await probe(page, 'ray-differentials-reference', { out: 'valid' }), 0), (v) => v > 127);
  const { id, width, height } = await axes(page);
  const near = and(and(dilate(edgeMask(id, width, height), width, height, 1), maskOf(id, (v) => v > 0)), valid);
  const far = and(and(not(dilate(edgeMask(id, width, height), width, height, 1)), maskOf(id, (v) => v > 0)), valid);
  const result: Record<string, { near: number; far: number }> = {};
  for (const derivatives of METHODS) {
    await set(page, 'ray-differentials', { derivatives });
    const wrong = levelMismatch(await canvas(page), ref, 1);
    result[derivatives] = { near: count(and(wrong, near)), far: count(and(wrong, far)) };
  }
  const r = (m: string): { near: number; far: number } => result[m] ?? { near: NaN, far: NaN };
  const msg =
    `pixels whose mip level differs by > 1 from the supersampled reference, of ${count(near)} textured pixels within 2 px of a silhouette ` +
    `(${count(far)} elsewhere; ${count(maskOf(id, (v) => v > 0)) - count(valid)} textured pixels unmeasurable): ` +
    METHODS.map((m) => `${m} ${r(m).near} near / ${r(m).far} elsewhere`).join(', ');
  log(`ray-differentials: ${msg}`);
  expect(count(near), msg).toBeGreaterThan(2_000);
  expect(r('hardware').near, msg).toBeGreaterThan(300);
  expect(r('analytic').near * 4, msg).toBeLessThan(r('hardware').near);
  expect(r('quad').near * 2, msg).toBeLessThan(r('hardware').near);
  // the cone needs no neighbour: no quad straddles a silhouette in it, like analytic
  expect(r('cone').near * 4, msg).toBeLessThan(r('hardware').near);

  // grazing: the camera almost level with the ground, so dot(rdx, nor) is near 0 toward the horizon
  await set(page, 'ray-differentials', { pitch: 2, dist: 14 });
  const gref = await probe(page, 'ray-differentials-reference');
  const gvalid = maskOf(channel(await probe(page, 'ray-differentials-reference', { out: 'valid' }), 0), (v) => v > 127);
  const gid = (await axes(page)).id;
  const gnear = and(dilate(edgeMask(gid, width, height), width, height, 1), maskOf(gid, (v) => v > 0));
  const gall = and(maskOf(gid, (v) => v > 0), gvalid);
  const grazing: string[] = [];
  for (const derivatives of METHODS) {
    await set(page, 'ray-differentials', { derivatives });
    const wrong = and(levelMismatch(await canvas(page), gref, 1), gall);
    const f = await fetches(page);
    grazing.push(`${derivatives} ${count(and(wrong, gnear))} near / ${count(wrong)} of ${count(gall)} (nonFinite ${f?.nonFinite})`);
    expect(f?.nonFinite, `grazing, ${derivatives}`).toBe(0);
    if (derivatives === 'analytic' || derivatives === 'cone') expect(count(and(wrong, not(gnear))), `grazing: ${grazing.join(', ')}`).toBeLessThan(0.005 * count(gall));
  }
  log(`ray-differentials grazing (pitch 2, dist 14), level > 1 off the reference: ${grazing.join(', ')}`);
  expect(consoleErrors).toEqual([]);
});

test('bad k, view, derivatives and choices from the URL or the console are clamped or defaulted, with a visible warning', async ({ page, consoleErrors }) => {
  await openLab(page, `technique=biplanar&t=2&k=500&view=sideways&derivatives=magic&camera=nowhere&${SMALL}`);
  await expectRendered(page);
  const warnings = page.locator('#warnings');
  await expect(warnings).toBeVisible();
  await expect(warnings).toContainText('k: 500 is outside 1..128; clamped to 128');
  await expect(warnings).toContainText(/view: "sideways" is not one of shaded \| mip \| fetches \| weights.*; using "shaded"/);
  await expect(warnings).toContainText('derivatives: "magic" is not one of hardware | quad | analytic | cone; using "analytic"');
  await expect(warnings).toContainText('camera: "nowhere"');
  expect(await page.evaluate(() => window.lab?.state().params)).toMatchObject({ k: 128, view: 'shaded', derivatives: 'analytic', camera: 'orbit' });

  // the seam preset exists only where there is an axis switch to frame
  await openLab(page, `technique=ray-differentials&t=2&camera=seam&left=both&mapping=cubic&${SMALL}`);
  await expect(warnings).toContainText('camera: "seam" is not one of orbit | top');
  await expect(warnings).toContainText('left: "both" is not one of hardware | same; using "hardware"');
  await expect(warnings).toContainText('mapping: "cubic"');
  expect(await page.evaluate(() => window.lab?.state().params)).toMatchObject({ camera: 'orbit', left: 'hardware', mapping: 'biplanar' });

  // the console: lab.set validates the same way
  await openLab(page, `technique=gradients&t=2&${SMALL}`);
  await page.evaluate(() => window.lab?.set({ params: { k: -3, view: 'x-ray', derivatives: 42, lookup: 'magic' } }));
  await expect(warnings).toContainText('k: -3 is outside 1..128; clamped to 1');
  await expect(warnings).toContainText('view: "x-ray"');
  await expect(warnings).toContainText('derivatives: "42"');
  await expect(warnings).toContainText('lookup: "magic" is not one of texture | grad; using "texture"');
  expect(await page.evaluate(() => window.lab?.state().params)).toMatchObject({ k: 1, view: 'shaded', derivatives: 'analytic', lookup: 'texture' });
  await page.evaluate(() => window.lab?.set({ params: { k: 'Infinity' } }));
  await expect(warnings).toContainText('k: "Infinity" is not a number; using 8');
  await expectRendered(page);
  expect((await fetches(page))?.nonFinite).toBe(0);
  expect(consoleErrors).toEqual([]);
});

test('baselines of the comparisons that matter: the seam fixed, hardware derivatives, ray cones, the gradients fetch view, every normal-map option', async ({ page, consoleErrors }) => {
  test.setTimeout(240_000);
  for (const [name, query] of [
    ['gradients-grad-mip', 'technique=gradients&lookup=grad&view=mip'],
    ['ray-differentials-hardware-mip', 'technique=ray-differentials&left=same&derivatives=hardware&view=mip'],
    ['ray-differentials-cone-mip', 'technique=ray-differentials&left=same&derivatives=cone&view=mip'],
    ['ray-differentials-cone-top', 'technique=ray-differentials&derivatives=cone&camera=top'],
    ['gradients-fetches-orbit', 'technique=gradients&camera=orbit&view=fetches'],
    // every normal-map option: lit on triplanar (seen from the side with the negative faces), as colour on biplanar
    ...(['naive', 'udn', 'whiteout', 'rnm'] as const).flatMap((m) => [
      [`triplanar-normals-${m}`, `technique=triplanar&normals=${m}&yaw=-145`],
      [`biplanar-normals-${m}-view`, `technique=biplanar&normals=${m}&view=normals&yaw=-145`],
    ]),
  ] as const) {
    await openLab(page, `${query}&t=2&${SMALL}`);
    await expectRendered(page);
    await expect(page.locator('#view')).toHaveScreenshot(`${name}.png`, { stylePath: CANVAS_ONLY });
  }
  expect(consoleErrors).toEqual([]);
});

test('biplanar-adaptive: few third-plane fetches, no weight jump near the cube diagonal, triplanar\'s image there', async ({ page, consoleErrors }) => {
  test.setTimeout(180_000);
  await openLab(page, `technique=biplanar-adaptive&t=2&${SMALL}`);
  await expectRendered(page);
  // the report's own in-page measurement (src/report/page-adaptive.ts), so test and report agree
  await page.evaluate("import('/src/report/page.ts').then((m) => { window.__report = m; })");
  const a = await page.evaluate(() => {
    const w = window as unknown as { __report: { adaptive: (lab: unknown, jump: number) => Promise<unknown> }; lab: unknown };
    return w.__report.adaptive(w.lab, 32);
  }) as import('../src/report/types').AdaptiveData;
  const msg = JSON.stringify(a);
  log(`biplanar-adaptive: ${msg}`);
  const t = byslug('biplanar-adaptive');
  expect(a.fetches.max, msg).toBe(t.fetches);
  expect(a.fetches.mean, msg).toBeGreaterThan(t.fetchesMin ?? 0);
  expect(a.fetches.mean, msg).toBeLessThanOrEqual(2.1);
  // the measurement can see a jump: biplanar has them over the same pairs
  expect(a.near.biplanar.max, msg).toBeGreaterThan(100);
  expect(a.near.adaptive.pairs, msg).toBeGreaterThan(200);
  expect(a.near.adaptive.max, msg).toBeLessThanOrEqual(32);
  expect(a.blendOrbit.ssim, msg).toBeGreaterThanOrEqual(0.995);
  // in the seam close-up (most of the sphere near a diagonal) closer to triplanar than biplanar is (0.986 in the report)
  expect(a.blendSeam.ssim, msg).toBeGreaterThan(0.99);
  // zone = 0 is plain biplanar: two fetches everywhere, the same pixels
  for (const camera of ['orbit', 'seam']) {
    await set(page, 'biplanar', { camera, k: 8, view: 'shaded' });
    const bip = await canvas(page);
    await set(page, 'biplanar-adaptive', { camera, k: 8, view: 'shaded', zone: 0 });
    const z0 = await canvas(page);
    let maxDiff = 0;
    for (let i = 0; i < bip.width * bip.height; i++) maxDiff = Math.max(maxDiff, pixelDiff(bip, z0, i));
    expect(maxDiff, `zone=0 vs biplanar, camera=${camera}`).toBe(0);
    expect(await fetches(page), `zone=0, camera=${camera}`).toMatchObject({ mean: 2, max: 2, nonFinite: 0 });
  }
  expect(consoleErrors).toEqual([]);
});

test('normal maps: planar on every visible axis face (naive wrong on the negative ones), unit length, relief kept or flattened per method', async ({ page, consoleErrors }) => {
  test.setTimeout(300_000);
  await openLab(page, `technique=triplanar&t=2&${SMALL}`);
  await expectRendered(page);
  await page.evaluate("import('/src/report/page.ts').then((m) => { window.__report = m; })");
  const d = (await page.evaluate(() => {
    const w = window as unknown as { __report: { normals: (lab: unknown) => Promise<unknown> }; lab: unknown };
    return w.__report.normals(w.lab);
  })) as import('../src/report/types').NormalsData;
  for (const r of d.rows) {
    const msg = JSON.stringify(r);
    log(`normals ${r.technique} ${r.method}: ${msg}`);
    // the faces both views see: +x, -x, +y, +z, -z (the scene shows no -y face)
    for (const f of [0, 1, 2, 4, 5]) expect(r.facePixels[f], msg).toBeGreaterThan(300);
    // all six directions without the scene (probe normal-faces), -y included
    expect(r.axisPixels, msg).toBeGreaterThan(1000);
    if (r.method === 'naive') {
      expect(r.negWrongShare, msg).toBeGreaterThan(0.5);
      expect(r.posWrongShare, msg).toBeLessThan(0.01);
      for (const f of [0, 2, 4]) expect(r.faceMaxDiff[f], msg).toBeLessThanOrEqual(1);
      for (const f of [0, 2, 4]) expect(r.axisMaxDiff[f], msg).toBeLessThanOrEqual(1);
      for (const f of [1, 3, 5]) expect(r.axisMaxDiff[f], msg).toBeGreaterThan(32);
      continue;
    }
    // to 1/255 on every exactly aligned pixel of every face
    for (const f of [0, 1, 2, 4, 5]) expect(r.faceMaxDiff[f], `${msg}: face ${f}`).toBeLessThanOrEqual(1);
    for (const f of [0, 1, 2, 3, 4, 5]) expect(r.axisMaxDiff[f], `${msg}: six faces, face ${f}`).toBeLessThanOrEqual(1);
    // against RNM: UDN's flatter normal crosses the light's horizon on a few pixels, the sign bug on most
    expect(r.negWrongShare, msg).toBeLessThan(0.05);
    expect(r.unitShare, msg).toBeGreaterThanOrEqual(0.999);
    expect(r.hemisphereShare, msg).toBeGreaterThanOrEqual(0.999);
  }
  for (const t of ['triplanar', 'biplanar']) {
    const row = (m: string) => d.rows.find((r) => r.technique === t && r.method === m);
    const planar = row('whiteout')?.flatDeg ?? NaN; // on the axis faces whiteout is planar mapping
    const kept = (m: string): number => (row(m)?.steepDeg ?? NaN) / planar;
    const msg = `${t}: relief away from the axes relative to planar on axis faces: udn ${kept('udn').toFixed(2)}, whiteout ${kept('whiteout').toFixed(2)}, rnm ${kept('rnm').toFixed(2)}`;
    log(msg);
    expect(kept('udn'), msg).toBeLessThan(kept('whiteout'));
    expect(kept('udn'), msg).toBeLessThan(kept('rnm'));
  }
  expect(consoleErrors).toEqual([]);
});
