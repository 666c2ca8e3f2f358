// How good the ground truth is, measured in the lab page (scripts/reference-check.mjs and the
// report): its self-agreement (the reference at N/2 against N, over the whole image and over
// textured pixels away from silhouettes) per technique, and its bias against the brute-force mode
// at a high ray count on small crops.
import type { Lab } from '../app/lab-api';
import type { Crop } from '../app/reference';
import { cutRect } from '../app/quad-align';
import { psnr } from '../metrics/image-metrics';
import { interiorMask, show } from './page-common';
import { regionMetrics } from './regions';
import { TABLE_PARAMS, VIEWS } from './types';

export interface SelfAgreement {
  technique: string;
  n: number;
  half: number;
  /** PSNR of the reference at N/2 against N, whole image and away from silhouettes. */
  whole: number;
  interior: number;
  seconds: number;
  /** The refinement levels: pixels drawn again, at what N. */
  refined: { n: number; pixels: number }[];
}

/** Self-agreement of each technique's reference, orbit view, at the canvas size. */
export async function selfAgreement(lab: Lab, slugs: string[], n: number, params: Record<string, Record<string, unknown>> = {}): Promise<SelfAgreement[]> {
  const { width: w, height: h } = await show(lab, 'triplanar', { ...VIEWS.orbit, view: 'shaded' });
  const interior = interiorMask(lab, w, h);
  const out: SelfAgreement[] = [];
  for (const slug of slugs) {
    await show(lab, slug, { ...VIEWS.orbit, view: 'shaded', ...(params[slug] ?? {}) });
    const t0 = performance.now();
    const r = await lab.reference({ samples: n });
    const half = r.noise?.levels ?? r.levels;
    out.push({ technique: slug, n, half: r.noise?.n ?? n, whole: psnr(half, r.levels), interior: regionMetrics(half, r.levels, w, h, interior).psnr, seconds: (performance.now() - t0) / 1000, refined: r.noise?.refined ?? [] });
  }
  return out;
}

/** Pixels of a crop out of a full RGBA image (bottom-up rows). */
const cropOf = (px: Float32Array, width: number, [x, y, cw, ch]: Crop): Float32Array =>
  cutRect(px, { x: 0, y: 0, width, height: px.length / (4 * width) }, { x, y, width: cw, height: ch });

export interface Bias {
  technique: string;
  crop: Crop;
  n: number;
  bruteN: number;
  /** The reference at N against brute force at bruteN: the bias plus both noises. */
  vsBrute: number;
  /** The reference's own floor (N/2 against N) and brute force's (bruteN/2 against bruteN) on the crop. */
  floor: number;
  bruteFloor: number;
  /** The reference's mean minus brute force's over the crop (8-bit levels, RGB): the bias proper, noise averaged out. */
  meanDiff: number;
}

/** The mean of an RGBA image's RGB values. */
function meanRgb(px: Float32Array): number {
  let s = 0;
  for (let i = 0; i < px.length; i += 4) s += (px[i] ?? 0) + (px[i + 1] ?? 0) + (px[i + 2] ?? 0);
  return s / Math.max(1, (3 * px.length) / 4);
}

/** The reference against brute force on a crop (orbit view; `params` on top, e.g. reflight). */
export async function bias(lab: Lab, technique: string, crop: Crop, n: number, bruteN: number, params: Record<string, unknown> = {}): Promise<Bias> {
  const { width: w } = await show(lab, technique, { ...VIEWS.orbit, view: 'shaded', ...params });
  const ref = await lab.reference({ samples: n, crop });
  const brute = await lab.reference({ samples: bruteN, quality: 'brute', crop });
  const c = (px: Float32Array | undefined): Float32Array => cropOf(px ?? new Float32Array(0), w, crop);
  return {
    technique,
    crop,
    n,
    bruteN,
    vsBrute: psnr(c(ref.levels), c(brute.levels)),
    floor: psnr(c(ref.noise?.levels), c(ref.levels)),
    bruteFloor: psnr(c(brute.noise?.levels), c(brute.levels)),
    meanDiff: meanRgb(c(ref.levels)) - meanRgb(c(brute.levels)),
  };
}

export interface ReferenceTime {
  technique: string;
  /** Seconds for brute force at N x N without an estimate, every fetch read: the reference the report drew before the refined one. */
  brute: number;
  /** Seconds for the reference as the report draws it now: N x N and N/2, refined. */
  refined: number;
  refinedPixels: { n: number; pixels: number }[];
}

/**
 * What the cost table's references cost, before and after the refined reference: each technique
 * with the table's parameters (TABLE_PARAMS), orbit view, brute force without an estimate against
 * the default reference, one after the other in one page. `channels`: each technique's own channel
 * defaults (a switch carries same-named values over).
 */
export async function referenceTimes(lab: Lab, slugs: string[], n: number, channels: Record<string, Record<string, unknown>> = {}): Promise<ReferenceTime[]> {
  const out: ReferenceTime[] = [];
  for (const slug of slugs) {
    await show(lab, slug, { ...VIEWS.orbit, view: 'shaded', samples: n, ...(channels[slug] ?? {}), ...(TABLE_PARAMS[slug] ?? {}) });
    const t0 = performance.now();
    // everyFetch: as it was drawn then, before weight-0 blend terms read no texel (session 23)
    await lab.reference({ samples: n, quality: 'brute', noise: false, everyFetch: true });
    const t1 = performance.now();
    const r = await lab.reference({ samples: n });
    out.push({ technique: slug, brute: (t1 - t0) / 1000, refined: (performance.now() - t1) / 1000, refinedPixels: r.noise?.refined ?? [] });
  }
  return out;
}

export interface TruthError {
  technique: string;
  crop: Crop;
  n: number;
  truthN: number;
  /** The reference at N (refined as the page's `refine` says) against the same reference at truthN, plain, on the crop. */
  vsTruth: number;
  /** What the reference's own floor (its last two levels) claims on the crop. */
  floor: number;
  /** The same two for the plain N x N reference (refine 0). */
  plain: number;
  plainFloor: number;
  refined: { n: number; pixels: number }[];
}

/**
 * How far the reference at N is from a converged one of the same mode (truthN x truthN rays, each
 * filtering its own share of the pixel, on a crop), against what its floor says: where the floor is
 * conservative, vsTruth >= floor (orbit view; `params` on top).
 */
export async function truthError(lab: Lab, technique: string, crop: Crop, n: number, truthN: number, params: Record<string, unknown> = {}): Promise<TruthError> {
  const { width: w } = await show(lab, technique, { ...VIEWS.orbit, view: 'shaded', ...params });
  const c = (px: Float32Array | undefined): Float32Array => cropOf(px ?? new Float32Array(0), w, crop);
  const truth = c((await lab.reference({ samples: truthN, refine: 0, crop, noise: false })).levels);
  const ref = await lab.reference({ samples: n, crop });
  const plain = await lab.reference({ samples: n, refine: 0, crop });
  return {
    technique,
    crop,
    n,
    truthN,
    vsTruth: psnr(c(ref.levels), truth),
    floor: psnr(c(ref.noise?.levels), c(ref.levels)),
    plain: psnr(c(plain.levels), truth),
    plainFloor: psnr(c(plain.noise?.levels), c(plain.levels)),
    refined: ref.noise?.refined ?? [],
  };
}
