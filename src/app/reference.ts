// The ground-truth reference: N x N sub-pixel rays per pixel, drawn offscreen in strips across
// frames so the page stays live, and its own noise estimate (the same reference at N/2 against N).
//
// Two modes (parameter `quality`):
//   reference  each ray filters the texture over its own share of the pixel (u_footprint = 1/N;
//              the shader scales the pixel's derivatives by its grid's columns and rows;
//              mipmapped sampler at the highest anisotropy), so the shares tile the pixel's
//              footprint and N only has to resolve the geometry (edges) and the filter's shape, not
//              hundreds of texels per pixel. The grid (`refgrid`, REFERENCE_GRID_ASPECT) is N*a by
//              N/a rays, a chosen per 2x2 quad so that a share is about as long as wide on the
//              surface (MAIN_REFERENCE in shaders/prelude.ts);
//   brute      every fetch at the finest mip level (u_footprint = 0): a plain average of N x N
//              point-like samples, unbiased but slow to converge at the horizon. Kept to validate
//              the first against on a crop.
// Why N/2 against N as the noise of the N image: with an error that shrinks at least like 1/N
// (stratified sampling of edges and of the filter's shape), |R(N/2) - R(N)| >= |R(N) - truth|
// wherever the convergence is monotone, so it is a conservative floor, at 1/4 of the cost.
// Every pass draws to an RGBA32F target where the GPU renders to float (gl/targets.ts): the mean of
// N x N rays keeps its fraction of a level (`levels`), so the estimate, the refinement rule and every
// metric against the reference read the reference, not 8-bit rounding (two rounded images differ by
// up to a level where they agree to 0.5; that alone bounded a floor near 56 dB); the bytes (`data`,
// the page, a PNG) are the GPU's rounding of the same levels.
// Refinement (`refine` levels, reference mode only; see refine() below): where that estimate is
// REFINE_THRESHOLD levels or more the pixel's 2x2 quad is drawn again at 2N, then at 4N where N and
// 2N still disagree by twice that, and so on (refineThreshold); the estimate there is the last two levels'. Whole quads: the GPU runs them
// anyway, and a per-pixel rule leaves the pixels whose N/2 and N agreed by chance at N with an
// estimate the selection made small (session 18: against N = 64 on a horizon crop, per pixel
// 37.8 / 41.6 / 43.5 dB for tiling-virtual / hex / histogram with floors of 46.4 / 48.4 / 49.1;
// per quad 42.0 / 46.7 / 48.6 with floors of 44.5 / 47.1 / 48.0). Unlike the footprint rule tried before
// (below), the estimate picks only the pixels whose error is large: the far ground (session 23, N = 8,
// orbit view: at the first level 30% of triplanar's image, 25-37% of the tiling methods', 58% of
// tiling-histogram's; under 2% at the third). Where the error shrinks more slowly than 1/N (tiling methods at the horizon:
// ~N^-0.9, +5.5 dB per doubling, measured in session 14), the last pair's difference understates the
// finer one's error by up to ~0.6 dB.
// The rays are averaged as the encoded colours they return, and that is why the reference stays
// ~3 levels darker than brute force at the horizon (a 64x64 crop there: 37.96 dB against a floor
// of 49.35): the shading (decode, fog, encode) is not affine in the encoded albedo, so filtering the
// albedo first is not averaging shaded texels. Tried in session 6 and not kept: averaging the rays
// in linear light, mips averaged in linear light and a colour filter that splits each footprint into
// near-square taps averaged in linear light. It removed the bias (mean -0.12 levels, 48.8 dB against
// a floor of 48.9) but cost 2.5-4x the render time and lowered the N=4 vs N=8 agreement of
// high-contrast textures (gradients' checker 46.9 dB, voronoi 49.4 away from silhouettes): each
// ray's filter reaches past its share of the pixel by an amount that scales with the share, which
// in linear light moves the encoded mean at edges. Also tried and not kept: tracing a pixel again
// with up to 4x finer rays where a fetch's footprint covered more than 2 texels (the fetches record
// it): triplanar's N=4 vs N=8 agreement rose to 54.2 dB and the horizon crop came to 43.5 dB from
// brute force (floor 48.7), but the reference took 111 s instead of ~10 s at 480x270.
import type { GL } from '../gl/context';
import type { DrawCall, Drawer } from '../gl/draw';
import { MaskTexture } from '../gl/mask-texture';
import { RenderTarget } from '../gl/targets';
import { nextFrame } from '../gl/timer';
import { psnr } from '../metrics/image-metrics';
import { type Rect, evenRect } from './quad-align';
import { refine as refineParam } from '../scene-params';
import type { ParamValues } from '../params';
import { viewNeedsInstrument } from '../shaders/prelude';
import type { DrawCallFor, ProgramRun } from './program-run';
import type { Programs } from './programs';

export type ReferenceMode = 'reference' | 'brute';

/** What a reference render uses of the page: the program cache and the draw path. */
export interface ReferenceHost {
  gl: GL;
  programs: Pick<Programs, 'compile' | 'pin' | 'pinnedBy'>;
  sources(): ReadonlyMap<string, string>;
  drawCall: DrawCallFor<DrawCall>;
  drawer: Pick<Drawer, 'draw'>;
}

/** Reference strips are sized so one frame costs about this many plain frames. */
const REFERENCE_FRAME_COST = 4;
/**
 * Anisotropy the reference asks for (clamped to what the GPU has): sub-ray footprints at the horizon
 * are long and thin. Session 23, 480x270 orbit view, N = 8, self-agreement away from silhouettes of
 * triplanar / tiling-hex / virtual / histogram: 16, 8, 4 and 2 within 0.04 dB of each other
 * (52.99 / 52.41 / 50.49 / 52.73 at 16), 1 (trilinear) 1.1-1.2 dB lower with twice the refined
 * pixels; the four references' time at 16 / 8 / 4 / 2 / 1: 123 / 119 / 105 / 119 / 115 s, within
 * run-to-run noise: the anisotropic taps are not what a reference costs on SwiftShader.
 */
export const REFERENCE_ANISO = 16;
/**
 * The largest aspect of a reference's grid of rays (MAIN_REFERENCE): N*a columns by N/a rows, a a
 * power of two from 1/4 to 4, chosen per 2x2 quad so that each ray's share is about as long as wide
 * on the surface (1: always N x N, as before session 20). Session 20, 480x270 orbit view, N = 8
 * against N = 4 away from silhouettes, N x N / up to 2 / up to 4: tiling-virtual 48.6 / 49.6 / 49.6 dB
 * in 52 / 30 / 26 s, tiling-hex 51.1 / 51.7 / 51.8 dB in 56 / 30 / 25 s, triplanar 53.6 / 52.7 / 52.5 dB
 * in 17 / 21 / 21 s; triplanar's horizon crop against brute force at N = 64: 38.8 / 41.7 / 42.9 dB,
 * mean -1.76 / -1.08 / -0.91 levels (8: as 4).
 */
export const REFERENCE_GRID_ASPECT = 4;
/** The grid's largest aspect a parameter set asks for (the `refgrid` parameter). */
export const gridAspect = (params: Readonly<ParamValues>): number => (params.refgrid === 'square' ? 1 : REFERENCE_GRID_ASPECT);
/** The grid aspects lab.reference() accepts. */
const GRID_ASPECTS = [1, 2, 4, 8];

/** Rows of one reference strip for an image `height` rows high at N x N rays per pixel. */
// an even number, and strips start on even rows (passStrips): a GPU runs a 2x2 quad's pixels together,
// so a quad cut by a strip's edge would run its rays twice (N = 64 brute force, one row a strip: 2x)
export const referenceStripRows = (height: number, n: number): number => 2 * Math.max(1, Math.round((height * REFERENCE_FRAME_COST) / (2 * n * n)));

/** The reference mode of a parameter set, if its quality asks for one. */
export function referenceMode(params: Readonly<ParamValues>): ReferenceMode | undefined {
  const q = params.quality;
  return q === 'reference' || q === 'brute' ? q : undefined;
}

/** The refinement levels a parameter set asks for (the `refine` parameter, 0..3); brute force is never refined. */
export const refineLevels = (params: Readonly<ParamValues>): number =>
  params.quality === 'brute' ? 0 : Math.min(refineParam.max, Math.max(0, Math.round(Number(params.refine ?? refineParam.default)) || 0));

/** N of the noise estimate's coarser reference. */
export const halfN = (n: number): number => Math.max(1, Math.round(n / 2));

/**
 * Uniforms of a reference draw at N x N rays; `masked`: a refinement pass, only the pixels of its
 * mask; `aspect`: the grid's largest aspect (brute force's grid is always N x N); `everyFetch`: blend
 * terms of weight 0 read their texel too (ReferenceOptions.everyFetch). Always every one of them: a
 * program keeps a uniform's last value, and the page's view, capture and lab.reference share programs.
 */
export function referenceUniforms(mode: ReferenceMode, n: number, masked: boolean, aspect: number, everyFetch = false): Record<string, number | boolean> {
  return { u_footprint: mode === 'brute' ? 0 : 1 / n, u_refN: n, u_refMasked: masked, u_refAspect: mode === 'brute' ? 1 : aspect, u_refEveryFetch: everyFetch };
}

/** The parameters a reference draws with: the shaded image, and for `reference` the best sampler. */
export function referenceParams(mode: ReferenceMode, params: Readonly<ParamValues>): ParamValues {
  const view = params.view === 'noise' || params.view === undefined ? 'shaded' : params.view;
  return mode === 'brute' ? { ...params, view } : { ...params, view, filter: 'mipmap', aniso: REFERENCE_ANISO };
}

/** The reference variant of a technique; instrumented only where its view reads the instrumentation. */
export function compileReference(host: { programs: Pick<Programs, 'compile'>; sources(): ReadonlyMap<string, string> }, tech: ProgramRun['tech'], view: unknown) {
  return host.programs.compile(tech, host.sources(), { reference: true, instrument: viewNeedsInstrument(view) });
}

/** Where a reference render stands: strips drawn, strips in all, and a time estimate. */
export interface ReferenceProgress {
  active: boolean;
  label: string;
  strip: number;
  strips: number;
  startedMs: number;
  /** Seconds left, from the mean time per strip so far (NaN before the first strip). */
  etaS: number;
}

/** Shared by the page's progressive view and lab.reference(): the progress bar reads it. */
export const referenceProgress: ReferenceProgress = { active: false, label: '', strip: 0, strips: 0, startedMs: 0, etaS: NaN };

/**
 * Who the bar is about: the last render that started one. The others' steps, levels and ends leave
 * it alone (the page's view keeps drawing while a lab.reference() runs, and the other way round).
 */
let barOwner: object | undefined;

export function startProgress(label: string, strips: number, owner: object): void {
  barOwner = owner;
  Object.assign(referenceProgress, { active: true, label, strip: 0, strips, startedMs: performance.now(), etaS: NaN });
}

/** More strips than the bar was started with (a refinement level, known only once the estimate is). */
export function extendProgress(strips: number, label: string, owner: object): void {
  if (owner !== barOwner) return;
  referenceProgress.strips += strips;
  referenceProgress.label = label;
}

export function stepProgress(strip: number, owner: object): void {
  if (owner !== barOwner) return;
  const p = referenceProgress;
  p.strip = strip;
  const per = (performance.now() - p.startedMs) / 1000 / Math.max(1, strip);
  p.etaS = strip > 0 ? per * (p.strips - strip) : NaN;
}

/** The image is done (all its passes and refinement levels, known only at the end): its bar goes. */
export function endProgress(owner: object): void {
  if (owner !== barOwner) return;
  referenceProgress.active = false;
  barOwner = undefined;
}

export interface ReferenceNoise {
  /** N of the coarser reference. */
  n: number;
  /** That reference's pixels (RGBA8, bottom-up). */
  image: Uint8Array;
  /** The same unrounded (ReferenceImage.levels): the floor of any region is a metric against it over the region. */
  levels: Float32Array;
  /** Per pixel: the largest channel difference |R(N/2) - R(N)| of the levels, rounded (0..255). */
  perPixel: Uint8Array;
  /** The same over the whole image as PSNR (dB) and RMSE (8-bit levels), of the levels. */
  psnr: number;
  rmse: number;
  /** The refinement levels drawn: at each, the pixels drawn again and at what N (there, `image` is the previous level's). */
  refined: Refinement[];
}

export interface ReferenceImage {
  width: number;
  height: number;
  mode: ReferenceMode;
  n: number;
  /** RGBA8, bottom-up, as the page and a PNG show it (the GPU's rounding of `levels`). */
  data: Uint8Array;
  /**
   * The same in 8-bit levels before rounding (0..255; drawn to RGBA32F where the GPU renders float,
   * else the bytes): the N x N rays' mean keeps its fraction of a level, so metrics against the
   * reference, its noise estimate and its refinement rule see the reference and not 8-bit rounding.
   */
  levels: Float32Array;
  /** Whether `levels` are unrounded (the GPU renders to RGBA32F); false: they are the bytes. */
  float: boolean;
  noise?: ReferenceNoise;
}

/** An image of a pass: its bytes and its levels. */
type Drawn = Pick<ReferenceImage, 'data' | 'levels' | 'float'>;

/** [x, y, width, height] in pixels, y from the bottom (GL): a region rendered alone. */
export type Crop = readonly [number, number, number, number];

/** Strips of an image `height` rows high (or of its crop) at N x N rays. */
const stripCount = (height: number, n: number, crop?: Crop): number => passStrips(0, height, n, crop?.[1] ?? 0, crop?.[3] ?? height).length;

interface Pass {
  mode: ReferenceMode;
  n: number;
  /** Strips drawn before this pass (of one progress bar over both passes). */
  base: number;
  crop?: Crop;
  /** Uniforms that hold the scene still (iTime): both passes of one reference see the same instant. */
  at: Record<string, unknown>;
  /** A refinement pass: only these pixels are drawn. */
  mask?: PixelMask;
  /** The progress bar's owner token for this reference. */
  bar: object;
  /** The grid's largest aspect (ReferenceOptions.aspect). */
  aspect: number;
  /** ReferenceOptions.everyFetch. */
  everyFetch: boolean;
}

/** Pixels of an image to draw again: 1 byte each (0 or 255, bottom-up rows), and how many per row. */
export interface PixelMask {
  bytes: Uint8Array;
  perRow: Uint32Array;
  count: number;
}

/** The mask of pixels where `include` holds. */
export function pixelMask(width: number, height: number, include: (p: number) => boolean): PixelMask {
  const bytes = new Uint8Array(width * height);
  const perRow = new Uint32Array(height);
  let count = 0;
  for (let p = 0; p < bytes.length; p++) {
    if (!include(p)) continue;
    bytes[p] = 255;
    const y = Math.floor(p / width);
    perRow[y] = (perRow[y] ?? 0) + 1;
    count++;
  }
  return { bytes, perRow, count };
}

/**
 * Row ranges [y, rows] of the strips of a pass: of plain rows, or for a mask strips of about the
 * same number of rays, each from a row with a masked pixel to the last such row it takes (rows
 * without one cost nothing: their pixels run no ray), split only above an odd row, so that no 2x2
 * quad is drawn in two strips (each would run all four of its pixels' rays).
 */
export function passStrips(width: number, height: number, n: number, y0: number, rows: number, mask?: PixelMask): [number, number][] {
  const step = referenceStripRows(height, n);
  const out: [number, number][] = [];
  if (!mask) {
    // boundaries at multiples of the (even) step: a crop from an odd row starts with a short strip
    for (let y = y0; y < y0 + rows; ) {
      const end = Math.min(y0 + rows, (Math.floor(y / step) + 1) * step);
      out.push([y, end - y]);
      y = end;
    }
    return out;
  }
  const budget = step * width; // pixels of a plain strip
  let start = -1;
  let last = -1;
  let load = 0;
  for (let y = y0; y < y0 + rows; y++) {
    const c = mask.perRow[y] ?? 0;
    if (c === 0) continue;
    if (start >= 0 && load + c > budget && y % 2 === 0) {
      out.push([start, last + 1 - start]);
      start = -1;
    }
    if (start < 0) [start, load] = [y, 0];
    load += c;
    last = y;
  }
  if (start >= 0) out.push([start, last + 1 - start]);
  return out;
}

/**
 * One reference image of a run at N x N rays, drawn offscreen strip by strip; with `crop` only that
 * region is drawn (the rest of the image is left black). `pinOwner` keeps the reference program
 * from eviction while it draws, beside that owner's own pins.
 */
async function render(host: ReferenceHost, run: ProgramRun, pass: Pass, pinOwner: object): Promise<Drawn> {
  const built = compileReference(host, run.tech, run.params.view);
  if (!built.info) throw new Error(`the reference of ${run.tech.slug} does not compile`);
  const call = host.drawCall({ ...pass.at, ...referenceUniforms(pass.mode, pass.n, pass.mask !== undefined, pass.aspect, pass.everyFetch) }, { info: built.info, tech: run.tech, params: referenceParams(pass.mode, run.params) });
  if (!call) throw new Error('nothing to draw');
  const target = new RenderTarget(host.gl, { float: true });
  let mask: MaskTexture | undefined;
  const before = host.programs.pinnedBy(pinOwner);
  host.programs.pin(pinOwner, [...before, built.info]);
  try {
    target.ensure(call.width, call.height);
    const [x0, y0, cw, ch] = pass.crop ?? [0, 0, call.width, call.height];
    if (pass.crop || pass.mask) target.clear();
    if (pass.mask) {
      mask = new MaskTexture(host.gl, call.width, call.height, pass.mask.bytes);
      call.mask = mask.texture;
    }
    let s = pass.base;
    for (const [y, rows] of passStrips(call.width, call.height, pass.n, y0, ch, pass.mask)) {
      host.drawer.draw(call, target.framebuffer, [x0, y, cw, rows]);
      stepProgress(++s, pass.bar);
      await nextFrame();
    }
    return { data: target.read(), levels: target.readLevels(), float: target.float };
  } finally {
    host.programs.pin(pinOwner, before);
    target.dispose();
    mask?.dispose();
  }
}

const rectOfCrop = ([x, y, width, height]: Crop): Rect => ({ x, y, width, height });
const cropOfRect = (r: Rect): Crop => [r.x, r.y, r.width, r.height];

/** In place: the pixels of the drawn crop beside the one asked for cleared (opaque black), as outside both. */
function keepCrop(px: Uint8Array | Float32Array, width: number, [x0, y0, cw, ch]: Crop, [dx, dy, dw, dh]: Crop): void {
  for (let y = dy; y < dy + dh; y++)
    for (let x = dx; x < dx + dw; x++) if (x < x0 || x >= x0 + cw || y < y0 || y >= y0 + ch) px.set([0, 0, 0, 255], 4 * (y * width + x));
}

/** Masked pixels inside a crop. */
function countIn(mask: PixelMask, width: number, [x0, y0, cw, ch]: Crop): number {
  let c = 0;
  for (let y = y0; y < y0 + ch; y++) for (let x = x0; x < x0 + cw; x++) if (mask.bytes[y * width + x] !== 0) c++;
  return c;
}

/** Per pixel the largest channel difference of two RGBA images (8-bit levels), rounded. */
export function noiseMap(a: ArrayLike<number>, b: ArrayLike<number>): Uint8Array {
  const out = new Uint8Array(a.length / 4);
  for (let p = 0; p < out.length; p++) out[p] = Math.min(255, Math.round(maxDiff(a, b, p)));
  return out;
}

const rmseOf = (db: number): number => (Number.isFinite(db) ? 255 / 10 ** (db / 20) : 0);

export interface ReferenceOptions {
  n: number;
  mode?: ReferenceMode;
  /** Also return the N/2 image and the difference (default true); without it the image is still refined (N/2 is drawn for that). */
  noise?: boolean;
  crop?: Crop;
  /** Who pins the reference programs while they draw (a measurement passes its own owner). */
  pinOwner?: object;
  /** The scene time to render at: the page's time when the reference starts (it may keep running meanwhile). */
  time: number;
  /** Refinement levels (0 = none); N/2 is drawn for them also without `noise`. */
  refine: number;
  /** Each level's threshold in levels (default refineThresholds: 1, 2, 4); other rules for comparing them (the bench). */
  thresholds?: readonly number[];
  /** The grid's largest aspect (1 = N x N everywhere): gridAspect() of the page's parameters, as the page's view and capture draw. */
  aspect: number;
  /**
   * Blend terms of weight 0 read their texel too (default false: they read none, fetchGradWeighted in
   * shaders/lib/sample/fetch.glsl). The same image (bit for bit on SwiftShader; see there); for timing what the skip saves.
   */
  everyFetch?: boolean;
}

/** Uniform overrides that hold Shadertoy's clock at `time`: every draw of one measurement sees the same instant. */
export function frozenAt(time: number): Record<string, unknown> {
  return { iTime: time, iChannelTime: [time, time, time, time] };
}

/** The reference of a run; with `noise` (default) also the N/2 one and the difference between them. */
export async function referenceImage(host: ReferenceHost, run: ProgramRun, size: { width: number; height: number }, opts: ReferenceOptions): Promise<ReferenceImage> {
  const mode = opts.mode ?? 'reference';
  const n = Math.max(1, Math.round(opts.n));
  const { width, height } = size;
  const withNoise = opts.noise !== false;
  const levels = mode === 'brute' ? 0 : opts.refine;
  // refinement needs the N/2 image to decide where: it is drawn for it even without `noise`, so
  // the image is the page's and the PNG's whatever is asked for
  const withHalf = withNoise || levels > 0;
  const h = halfN(n);
  const owner = opts.pinOwner ?? {};
  const bar = {};
  const aspect = opts.aspect;
  const everyFetch = opts.everyFetch === true;
  // a crop is drawn over whole 2x2 quads of the image (quad-align.ts) and what lies beside it is
  // cleared again at the end: its pixels are refined as in the whole image
  const crop = opts.crop && cropOfRect(evenRect(size, rectOfCrop(opts.crop)));
  const first = stripCount(height, n, crop);
  const strips = first + (withHalf ? stripCount(height, h, crop) : 0);
  startProgress(`${mode} of ${run.tech.slug}, ${n}×${n} rays${withHalf ? ` + ${h}×${h} for its ${withNoise ? 'noise' : 'refinement'}` : ''}`, strips, bar);
  try {
    // with time running the page's clock moves on between strips: both passes render the instant
    // the reference started at, or N/2 against N would measure the sun's motion, not the noise
    const at = frozenAt(opts.time);
    const full = await render(host, run, { mode, n, base: 0, crop, at, bar, aspect, everyFetch }, owner);
    const only = (d: Drawn): Drawn => {
      if (opts.crop && crop) for (const px of [d.data, d.levels]) keepCrop(px, width, opts.crop, crop);
      return d;
    };
    if (!withHalf) return { width, height, mode, n, ...only(full) };
    const half = await render(host, run, { mode, n: h, base: first, crop, at, bar, aspect, everyFetch }, owner);
    const refined = await refine(host, run, { width, height }, { mode, n, crop, counted: opts.crop, at, owner, bar, levels, thresholds: opts.thresholds ?? refineThresholds(levels), base: strips, aspect, everyFetch }, full, half);
    const { data, levels: exact, float } = only(full);
    if (!withNoise) return { width, height, mode, n, data, levels: exact, float };
    const coarser = only(half);
    const db = psnr(coarser.levels, exact);
    const noise = { n: h, image: coarser.data, levels: coarser.levels, perPixel: noiseMap(coarser.levels, exact), psnr: db, rmse: rmseOf(db), refined };
    return { width, height, mode, n, data, levels: exact, float, noise };
  } finally {
    endProgress(bar); // also when a draw failed: the bar must not stay up
  }
}

/**
 * Refinement: at the first level, pixels whose noise estimate is at least this many levels (0..255,
 * any channel, of the unrounded levels) are drawn again at 2N; at each further level the threshold
 * doubles (refineThreshold). Why doubling: a level draws 4x the rays of the one before, so a pixel
 * is worth drawing again when its estimated squared error per ray it would cost is above one rate,
 * e^2 / 4^level >= c, that is e >= sqrt(c) 2^level; and 1 level at the first because the >= 50 dB
 * the reference aims at allows an error of 0.8 levels. Session 21, orbit view 480x270, N = 4
 * against 8 away from silhouettes, the rule before (2 levels at every level, refine 2) against
 * this one (1, 2, 4, refine 3): tiling-virtual 49.57 / 50.49 dB, tiling-hex 51.75 / 52.41,
 * tiling-histogram 51.64 / 52.73, triplanar 52.48 / 52.99, in 1.31x the time over all techniques
 * (2, 2, 4: virtual 50.24; a level capped at the plain pass's rays: 49.12). Session 19: float
 * images instead of 8-bit ones; rounding alone makes a difference of 0.4 levels read 1 or 0.
 */
export const REFINE_THRESHOLD = 1;

/** The threshold of refinement level `level` (1 = N to 2N): REFINE_THRESHOLD doubled at each level after the first. */
export const refineThreshold = (level: number): number => REFINE_THRESHOLD * 2 ** Math.max(0, level - 1);

/** Each level's threshold up to `levels`, by the rule (refineThreshold). */
export const refineThresholds = (levels: number): number[] => Array.from({ length: levels }, (_, i) => refineThreshold(i + 1));

/** One refinement level: the N its pixels were drawn again at, and how many. */
export interface Refinement {
  n: number;
  pixels: number;
}

/**
 * The pixels of the next refinement level: every pixel of each 2x2 quad (even x and y at its
 * corner) that holds one whose estimate |coarser - data| is `threshold` or more, among the
 * pixels the previous level drew (`eligible`; all at the first). Whole quads, because a GPU runs a
 * quad's four pixels together (MAIN_REFERENCE runs the rays in all four for their derivatives): its
 * other three pixels come at no cost, and drawn again at 2N their estimate is that of N against 2N.
 */
export function refinementMask(width: number, height: number, data: ArrayLike<number>, coarser: ArrayLike<number>, threshold: number, eligible?: Uint8Array): PixelMask {
  const may = (p: number): boolean => eligible === undefined || eligible[p] !== 0;
  const qw = Math.ceil(width / 2);
  const quad = (p: number): number => (Math.floor(p / width) >> 1) * qw + ((p % width) >> 1);
  const hit = new Uint8Array(qw * Math.ceil(height / 2));
  for (let p = 0; p < width * height; p++) if (may(p) && maxDiff(coarser, data, p) >= threshold) hit[quad(p)] = 1;
  return pixelMask(width, height, (p) => hit[quad(p)] === 1 && may(p));
}

/** A level drawn: at its pixels the reference so far becomes the coarser image, and `fine` the reference (bytes or levels alike). */
export function applyRefinement<T extends Uint8Array | Float32Array>(mask: PixelMask, data: T, coarser: T, fine: T): void {
  for (let p = 0; p < mask.bytes.length; p++) {
    if (mask.bytes[p] === 0) continue;
    coarser.set(data.subarray(4 * p, 4 * p + 4), 4 * p);
    data.set(fine.subarray(4 * p, 4 * p + 4), 4 * p);
  }
}

/**
 * Adaptive refinement, in place: where N/2 and N disagree, the pixel is drawn again at 2N (its N
 * image becomes the coarser one, the 2N image the reference); then at 4N where that pair still
 * disagrees by the level's threshold (o.thresholds, by default refineThreshold: doubling), up to `levels`. Why: a reference's error is not spread evenly. Where each ray's share
 * of the pixel covers several cells of a tiling method (offsets, rotations and blend weights that
 * jump within the share) or an edge, N only converges like ~1/N, and those pixels, about a tenth
 * of the image at the horizon, hold nearly all of the error; everywhere else the shares' filters
 * tile the pixel and N x N is already exact to a level.
 */
async function refine(
  host: ReferenceHost,
  run: ProgramRun,
  size: { width: number; height: number },
  // counted: where the refined pixels are counted (the crop asked for; its grown border is cleared)
  o: { mode: ReferenceMode; n: number; crop?: Crop; counted?: Crop; at: Record<string, unknown>; owner: object; bar: object; levels: number; thresholds: readonly number[]; base: number; aspect: number; everyFetch: boolean },
  data: Drawn,
  coarser: Drawn,
): Promise<Refinement[]> {
  const { width, height } = size;
  const done: Refinement[] = [];
  let eligible: Uint8Array | undefined;
  let base = o.base;
  for (let level = 1; level <= o.levels; level++) {
    const mask = refinementMask(width, height, data.levels, coarser.levels, o.thresholds[level - 1] ?? refineThreshold(level), eligible);
    if (mask.count === 0) break;
    const n = o.n * 2 ** level;
    const strips = passStrips(width, height, n, 0, height, mask).length;
    extendProgress(strips, refiningLabel(mask.count, n), o.bar);
    const fine = await render(host, run, { mode: o.mode, n, base, crop: o.crop, at: o.at, mask, bar: o.bar, aspect: o.aspect, everyFetch: o.everyFetch }, o.owner);
    base += strips;
    applyRefinement(mask, data.data, coarser.data, fine.data);
    applyRefinement(mask, data.levels, coarser.levels, fine.levels);
    eligible = mask.bytes;
    done.push({ n, pixels: o.counted ? countIn(mask, width, o.counted) : mask.count });
  }
  return done;
}

/** The progress bar's label while a refinement level draws. */
export const refiningLabel = (pixels: number, n: number): string => `refining ${pixels} pixels at ${n}×${n} rays`;

/** The largest channel difference of two RGBA images at pixel p. */
const maxDiff = (a: ArrayLike<number>, b: ArrayLike<number>, p: number): number =>
  Math.max(Math.abs((a[4 * p] ?? 0) - (b[4 * p] ?? 0)), Math.abs((a[4 * p + 1] ?? 0) - (b[4 * p + 1] ?? 0)), Math.abs((a[4 * p + 2] ?? 0) - (b[4 * p + 2] ?? 0)));

/**
 * What lab.reference() accepts: N (default `samples`), the mode (default the page's), the noise
 * estimate, a crop, refinement levels (default `refine`), the grid's largest aspect (default
 * the page's `refgrid`: REFERENCE_GRID_ASPECT, or 1 = N x N everywhere), each level's threshold
 * (default refineThresholds), whether blend terms of weight 0 read their texel (default false).
 */
export interface ReferenceRequest {
  samples?: number;
  refine?: number;
  quality?: ReferenceMode;
  noise?: boolean;
  crop?: Crop;
  aspect?: number;
  /** Each refinement level's threshold in levels (default 1, 2, 4: refineThreshold); lab.reference only, the page's view and capture take the default. */
  thresholds?: number[];
  /** Blend terms of weight 0 read their texel too (ReferenceOptions.everyFetch); lab.reference only. */
  everyFetch?: boolean;
}

/** A request checked against the canvas size: bad input throws a message that says what is allowed. */
export function checkReferenceRequest(r: ReferenceRequest, params: Readonly<ParamValues>, width: number, height: number, time: number): ReferenceOptions {
  const n = Number(r.samples ?? params.samples ?? 8);
  if (!Number.isFinite(n) || n < 1 || n > 64) throw new Error('lab.reference: samples must be 1..64');
  const mode = r.quality ?? (params.quality === 'brute' ? 'brute' : 'reference');
  if (mode !== 'reference' && mode !== 'brute') throw new Error('lab.reference: quality must be reference or brute');
  const c: unknown = r.crop;
  const inside = (v: unknown[]): boolean => {
    if (!v.every(Number.isInteger)) return false;
    const [x = -1, y = -1, w = 0, h = 0] = v as number[];
    return x >= 0 && y >= 0 && w > 0 && h > 0 && x + w <= width && y + h <= height;
  };
  if (c !== undefined && !(Array.isArray(c) && c.length === 4 && inside(c))) {
    throw new Error(`lab.reference: crop must be [x, y, width, height] in whole pixels inside ${width}x${height}`);
  }
  const refine = r.refine === undefined ? refineLevels({ ...params, quality: mode }) : Number(r.refine);
  if (!Number.isInteger(refine) || refine < 0 || refine > refineParam.max) throw new Error(`lab.reference: refine must be 0..${refineParam.max} (levels)`);
  if (mode === 'brute' && refine > 0 && r.refine !== undefined) throw new Error('lab.reference: brute force is never refined (refine: 0)');
  const aspect = r.aspect ?? gridAspect(params);
  if (!GRID_ASPECTS.includes(aspect)) throw new Error(`lab.reference: aspect must be one of ${GRID_ASPECTS.join(', ')} (the grid's largest aspect; 1 = N x N)`);
  const t: unknown = r.thresholds;
  let thresholds: number[] | undefined;
  if (t !== undefined) {
    if (mode === 'brute') throw new Error('lab.reference: brute force is never refined (no thresholds)');
    // Array.from, not every() on the array itself: a sparse array's holes read undefined and fail
    const ok = Array.isArray(t) && t.length >= refine && Array.from(t as unknown[]).every((v) => typeof v === 'number' && Number.isFinite(v) && v > 0);
    if (!ok) throw new Error(`lab.reference: thresholds must be ${refine} or more positive numbers (levels), one per refinement level`);
    thresholds = (t as number[]).slice(); // a copy: the caller's array may change while it renders
  }
  const everyFetch: unknown = r.everyFetch;
  if (everyFetch !== undefined && typeof everyFetch !== 'boolean') throw new Error('lab.reference: everyFetch must be true or false');
  return { n, mode, noise: r.noise, crop: c as Crop | undefined, time, refine, aspect, thresholds, everyFetch };
}
