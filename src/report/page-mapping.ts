// In-page measurements of the mapping techniques: biplanar against triplanar over k, the gradients
// lookups near the seams, the ray-differential methods near the silhouettes.
import type { Lab } from '../app/lab-api';
import { and, count, diffMask, dilate, edgeMask, maskOf, mipLevels, not, quadMask, channel } from '../../e2e/images';
import { type Img, axes, levelMismatch, probe, reference, show } from './page-common';
import { regionMetrics } from './regions';
import { type BlendRow, type GradientsData, type RayDiffData, type ViewName, VIEWS } from './types';

/** Biplanar against triplanar at each k, over the whole image and where they can differ at all. */
export async function blendRows(lab: Lab, ks: readonly number[], views: readonly ViewName[]): Promise<BlendRow[]> {
  const rows: BlendRow[] = [];
  for (const view of views) {
    await show(lab, 'biplanar', { ...VIEWS[view], view: 'shaded' });
    const ax = axes(lab);
    const blend = and(ax.textured, not(ax.aligned));
    for (const k of ks) {
      const bip = await show(lab, 'biplanar', { k });
      const tri = await show(lab, 'triplanar', { k });
      const { width: w, height: h } = bip;
      rows.push({ k, view, whole: regionMetrics(bip.data, tri.data, w, h), blend: regionMetrics(bip.data, tri.data, w, h, blend) });
    }
  }
  return rows;
}

/**
 * texture() against textureGrad() in the seam close-up, each against the reference. textureGrad is
 * run twice: with hardware derivatives (dFdx of the position: then the two lookups differ ONLY in
 * the coordinate they differentiate, as in e2e/mapping.spec.ts) and with the analytic footprint.
 */
export async function gradients(lab: Lab): Promise<GradientsData> {
  const view: ViewName = 'seam';
  const base = { ...VIEWS[view], view: 'shaded', k: 8 };
  const variants = [
    { lookup: 'texture', derivatives: 'implicit' },
    { lookup: 'grad', derivatives: 'hardware' },
    { lookup: 'grad', derivatives: 'analytic' },
  ];
  const params = (v: (typeof variants)[number]) => ({ ...base, lookup: v.lookup, derivatives: v.derivatives === 'implicit' ? 'analytic' : v.derivatives });
  await show(lab, 'gradients', params({ lookup: 'grad', derivatives: 'analytic' }));
  const ref = await reference(lab); // the reference takes the seam-free lookup: the same for every variant
  const ax = axes(lab);
  const { width: w, height: h } = lab.pixels();
  // seams: quads where the projection planes change on ONE object (+1 px); silhouettes (object-id
  // edges, +1 px) are left out of both regions, their error is geometric aliasing, not the lookup
  const sil = dilate(edgeMask(ax.id, w, h), w, h, 1);
  const onObject = and(ax.textured, not(sil));
  const seams = and(dilate(and(quadMask(ax.planes, w, h), not(quadMask(ax.id, w, h))), w, h, 1), onObject);
  const elsewhere = and(onObject, not(seams));
  const images: Img[] = [];
  const rows = [];
  for (const v of variants) {
    const img = await show(lab, 'gradients', params(v));
    images.push(img);
    rows.push({
      ...v,
      whole: regionMetrics(img.data, ref.data, w, h, undefined, ref.half),
      seams: regionMetrics(img.data, ref.data, w, h, seams, ref.half),
      elsewhere: regionMetrics(img.data, ref.data, w, h, elsewhere, ref.half),
    });
  }
  const differ = diffMask(images[0] as Img, images[1] as Img, 4);
  // where the two lookups may differ at all: quads whose pixels use different planes, on one object
  // or across a silhouette (+1 px), the mask e2e/mapping.spec.ts checks the same share in
  const switching = dilate(quadMask(ax.planes, w, h), w, h, 1);
  // view=mip: where the major axis flips inside a quad on one object, how much coarser texture() samples
  const majorQuads = and(quadMask(Uint8Array.from(ax.planes, (v) => Math.floor(v / 3)), w, h), not(quadMask(ax.id, w, h)));
  const texMip = mipLevels(await show(lab, 'gradients', { ...params(variants[0] as (typeof variants)[number]), view: 'mip' }));
  const gradMip = mipLevels(await show(lab, 'gradients', { ...params(variants[1] as (typeof variants)[number]), view: 'mip' }));
  let majorSwitch = 0;
  let coarser = 0;
  majorQuads.forEach((m, i) => {
    const a = texMip[i] ?? NaN;
    const b = gradMip[i] ?? NaN;
    if (!m || Number.isNaN(a) || Number.isNaN(b)) return;
    majorSwitch++;
    if (a >= b + 2) coarser++;
  });
  return { view, rows, differ: count(differ), differOnSwitch: count(and(differ, switching)), majorSwitch, coarser };
}

/** Hardware vs quad vs analytic derivatives vs ray cones in the orbit view, against the reference and the footprint reference. */
export async function rayDifferentials(lab: Lab, draws = 9): Promise<RayDiffData> {
  const view: ViewName = 'orbit';
  const base = { ...VIEWS[view], view: 'shaded', left: 'same', mapping: 'biplanar', k: 8 };
  await show(lab, 'ray-differentials', { ...base, derivatives: 'analytic' });
  const ref = await reference(lab); // the table's, when it rendered this very state
  const ax = axes(lab);
  const { width: w, height: h } = lab.pixels();
  const sil = dilate(edgeMask(ax.id, w, h), w, h, 1);
  const near = and(sil, ax.textured);
  const far = and(ax.textured, not(sil));
  // the mip comparison of e2e/mapping.spec.ts: levels against supersampled finite-difference footprints
  await show(lab, 'ray-differentials', { ...base, view: 'mip' });
  const mipRef = probe(lab, 'ray-differentials-reference');
  const valid = maskOf(channel(probe(lab, 'ray-differentials-reference', { out: 'valid' }), 0), (v) => v > 127);
  const rows = [];
  for (const derivatives of ['hardware', 'quad', 'analytic', 'cone']) {
    const img = await show(lab, 'ray-differentials', { ...base, derivatives });
    const wrong = levelMismatch(await show(lab, 'ray-differentials', { ...base, derivatives, view: 'mip' }), mipRef, 1);
    rows.push({
      derivatives,
      whole: regionMetrics(img.data, ref.data, w, h, undefined, ref.half),
      silhouettes: regionMetrics(img.data, ref.data, w, h, near, ref.half),
      elsewhere: regionMetrics(img.data, ref.data, w, h, far, ref.half),
      wrongMipNear: count(and(wrong, and(near, valid))),
      wrongMipElsewhere: count(and(wrong, and(far, valid))),
      cost: await cost(lab, { ...base, derivatives }, draws),
    });
  }
  return { view, rows, nearPixels: count(and(near, valid)), elsewherePixels: count(and(far, valid)) };
}

/** GPU time of ray-differentials with these parameters, and over the untextured scene timed beside it. */
async function cost(lab: Lab, params: Record<string, unknown>, draws: number): Promise<{ medianMs: number; vsUntextured: number }> {
  const m = await lab.measure({ techniques: ['ray-differentials'], draws, reference: false, params: { 'ray-differentials': params } });
  const row = m.rows[0];
  return { medianMs: row?.gpu.medianMs ?? NaN, vsUntextured: row?.vsUntextured ?? NaN };
}
