// In-page measurement of biplanar's blend weights (claim 4): weight 1 on axis-aligned normals, finite
// at the exact cube diagonals, and whether the blend jumps between neighbouring pixels.
import type { Lab } from '../app/lab-api';
import { and, count, dilate, edgeMask, maskOf, not, pixelDiff } from '../../e2e/images';
import { ID_SPHERE, type Img, axes, probe, show } from './page-common';
import { VIEWS, type WeightsData } from './types';

/** Claim 4: weight 1 on axis-aligned normals, finite at the cube diagonals, no jump at the axis switches. */
export async function weights(lab: Lab, jumpLevels: number): Promise<WeightsData> {
  const k = 8;
  const wv = await show(lab, 'biplanar', { ...VIEWS.orbit, view: 'weights', k });
  const ax = axes(lab);
  let alignedPure = 0;
  ax.aligned.forEach((a, i) => {
    if (!a) return;
    const c = [0, 1, 2].map((j) => wv.data[4 * i + j] ?? 0).sort((x, y) => y - x);
    if ((c[0] ?? 0) === 255 && (c[1] ?? 0) === 0 && (c[2] ?? 0) === 0) alignedPure++;
  });
  const shaded = await show(lab, 'biplanar', { view: 'shaded' });
  const planar = probe(lab, 'planar-reference');
  let alignedMaxDiff = 0;
  ax.aligned.forEach((a, i) => {
    if (a) alignedMaxDiff = Math.max(alignedMaxDiff, pixelDiff(shaded, planar, i));
  });
  const diagonals = [8, 128].map((dk) => {
    const img = probe(lab, 'biplanar-weights', { k: dk });
    let ok = 0;
    let bad = 0;
    for (let x = 0; x < 8; x++) {
      // the 8 exact cube diagonals: the first 8 pixels of the bottom row (GL order)
      if ((img.data[4 * x] ?? 0) > 127) bad++;
      if ((img.data[4 * x + 1] ?? 0) > 127) ok++;
    }
    return { k: dk, ok, bad };
  });

  // the seam close-up, sphere only (its normal turns slowly; the box's bevels turn 90 degrees within a
  // pixel): largest step of the weights view between neighbours, by the kind of axis switch between them
  const sv = await show(lab, 'biplanar', { ...VIEWS.seam, view: 'weights', k });
  const tv = await show(lab, 'triplanar', { ...VIEWS.seam, view: 'weights', k });
  // triplanar at k = 1 weighs the planes by |n| / sum |n|: the direction of |n|, to tell how far from
  // the cube diagonal each pixel's normal is
  const t1 = await show(lab, 'triplanar', { ...VIEWS.seam, view: 'weights', k: 1 });
  const fromDiagonal = (p: number): number => {
    const a = [0, 1, 2].map((j) => t1.data[4 * p + j] ?? 0);
    const len = Math.hypot(...a);
    return len > 0 ? (Math.acos(Math.min(1, (a[0]! + a[1]! + a[2]!) / (Math.sqrt(3) * len))) * 180) / Math.PI : NaN;
  };
  const sx = axes(lab);
  const { width: w, height: h } = sv;
  const sphere = and(maskOf(sx.id, (v) => v === ID_SPHERE), not(dilate(edgeMask(sx.id, w, h), w, h, 1)));
  const steps = { major: 0, median: 0, elsewhere: 0, pairsMajor: 0, pairsMedian: 0, triplanar: 0, jumpsMajor: 0, jumpsMedian: 0, jumpsTriplanar: 0, jumpDegMax: 0, switchDegMax: 0 };
  const step = (img: Img, p: number, q: number): number => Math.max(...[0, 1, 2].map((j) => Math.abs((img.data[4 * p + j] ?? 0) - (img.data[4 * q + j] ?? 0))));
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      const p = y * w + x;
      for (const q of [x + 1 < w ? p + 1 : -1, y + 1 < h ? p + w : -1]) {
        if (q < 0 || !sphere[p] || !sphere[q]) continue;
        const d = step(sv, p, q);
        const a = sx.planes[p] ?? 0;
        const b = sx.planes[q] ?? 0;
        const jump = d >= jumpLevels ? 1 : 0;
        if (a !== b) {
          const deg = Math.max(fromDiagonal(p), fromDiagonal(q));
          steps.switchDegMax = Math.max(steps.switchDegMax, deg);
          if (jump) steps.jumpDegMax = Math.max(steps.jumpDegMax, deg);
        }
        if (a !== b) {
          const t = step(tv, p, q);
          steps.triplanar = Math.max(steps.triplanar, t);
          if (t >= jumpLevels) steps.jumpsTriplanar++;
        }
        if (Math.floor(a / 3) !== Math.floor(b / 3)) {
          steps.major = Math.max(steps.major, d);
          steps.pairsMajor++;
          steps.jumpsMajor += jump;
        } else if (a !== b) {
          steps.median = Math.max(steps.median, d);
          steps.pairsMedian++;
          steps.jumpsMedian += jump;
        } else steps.elsewhere = Math.max(steps.elsewhere, d);
      }
    }
  }
  return {
    k,
    aligned: count(ax.aligned),
    alignedPure,
    alignedMaxDiff,
    diagonals,
    stepMajor: steps.major,
    stepMedian: steps.median,
    stepElsewhere: steps.elsewhere,
    pairsMajor: steps.pairsMajor,
    pairsMedian: steps.pairsMedian,
    stepTriplanar: steps.triplanar,
    jumpsMajor: steps.jumpsMajor,
    jumpsMedian: steps.jumpsMedian,
    jumpsTriplanar: steps.jumpsTriplanar,
    jumpDegMax: steps.jumpDegMax,
    switchDegMax: steps.switchDegMax,
  };
}
