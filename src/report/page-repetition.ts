// In-page measurement of every repetition method and blend on a natural and a structured texture,
// top view: the tiling cues, the contrast kept, the histogram distance to the source, and the cost
// (texture fetches, table reads, SwiftShader time against the plain repeat, interleaved per blend).
import type { Lab } from '../app/lab-api';
import type { Measurement } from '../app/measure';
import { luminance } from '../metrics/periodicity';
import { downsample2, featureRecurrence, gridCue, nearLattice } from './cues';
import { luminanceHistogram, wasserstein1 } from './histogram-distance';
import { contrastGain } from '../registry/tiling';
import { dist } from '../scene-params';
import { show } from './page-common';
import { REPEAT, VIEWS } from './types';
import type { RepetitionData, RepetitionRow, RepetitionWhy } from './repetition-types';
export type { RepetitionData, RepetitionRow } from './repetition-types';

/** The methods and the blends each is measured with (linear is each method's default). */
export const REPETITION_ROWS: readonly { technique: string; blend?: 'linear' | 'variance' }[] = [
  { technique: REPEAT },
  ...['tiling-offset', 'tiling-voronoi', 'tiling-virtual', 'tiling-hex'].flatMap((t) => [
    { technique: t, blend: 'linear' as const },
    { technique: t, blend: 'variance' as const },
  ]),
  { technique: 'tiling-histogram' },
];
export const REPETITION_TEXTURES = ['stones', 'bricks'] as const;
/** Methods that rotate their copies: their features cue searches rotated copies too. */
export const ROTATING = ['tiling-hex'];
/** Rotation steps of that search: every 30 degrees, each also mirrored. */
export const ROTATIONS = 12;
/** The contrast gain the explanation of tiling-hex's contrast tries beside the default. */
export const HEX_GAIN = 0.8;
/** No contrast gain: the weights as Mikkelsen's w^k times luminance alone. */
export const HEX_NO_GAIN = 0.5;

const recurrence = (lag: number) => ({ patch: Math.max(4, Math.round(lag / 4)), cols: 8, rows: 4, threshold: 0.9 });

function std(lum: ArrayLike<number>): number {
  let s = 0;
  let s2 = 0;
  for (let i = 0; i < lum.length; i++) {
    s += lum[i] ?? 0;
    s2 += (lum[i] ?? 0) ** 2;
  }
  const m = s / lum.length;
  return Math.sqrt(Math.max(s2 / lum.length - m * m, 0));
}


export async function repetition(lab: Lab, draws: number): Promise<RepetitionData> {
  const rows: RepetitionRow[] = [];
  const why: RepetitionWhy[] = [];
  let lagPx = NaN;
  for (const texture of REPETITION_TEXTURES) {
    let rep: { std: number; hist: Float64Array } | undefined;
    const chance: Record<string, number> = {};
    const base = { ...VIEWS.top, view: 'shaded', ch0: texture, objects: 'dominant' };
    // cost: one interleaved measurement per blend, each with the plain repeat as its baseline
    const timing = new Map<string, Measurement['rows'][number] & { vs: number }>();
    for (const blend of ['linear', 'variance'] as const) {
      const slugs = [...new Set(REPETITION_ROWS.filter((r) => (r.blend ?? 'linear') === blend || (blend === 'linear' && !r.blend)).map((r) => r.technique))];
      await show(lab, REPEAT, base);
      const params = Object.fromEntries(slugs.map((s) => [s, { objects: 'dominant', ch0: texture, ...(s === REPEAT ? {} : { variation: 1 }), ...(REPETITION_ROWS.some((r) => r.technique === s && r.blend) ? { blend } : {}) }]));
      const m = await lab.measure({ techniques: slugs.includes(REPEAT) ? slugs : [REPEAT, ...slugs], draws, reference: false, params: { ...params, [REPEAT]: { objects: 'dominant', ch0: texture } } });
      const repMs = m.rows.find((r) => r.technique === REPEAT)?.gpu.medianMs ?? NaN;
      for (const r of m.rows) timing.set(`${r.technique}/${blend}`, { ...r, vs: r.gpu.medianMs / repMs });
    }
    for (const r of REPETITION_ROWS) {
      const params = { ...base, ...(r.technique === REPEAT ? {} : { variation: 1 }), ...(r.blend ? { blend: r.blend } : {}) };
      const img = await show(lab, r.technique, params);
      const p = lab.periodicity();
      lagPx = p.lag;
      const lum = luminance(img.data, img.width, img.height);
      const half = downsample2(lum, img.width, img.height);
      const rotations = ROTATING.includes(r.technique) ? ROTATIONS : 0;
      const o = { ...recurrence(p.lag / 2), rotations };
      if (!rep) {
        rep = { std: std(lum), hist: luminanceHistogram(lum) };
      }
      // the chance level of each search: the plain repeat searched away from its own lattice
      const key = String(rotations);
      if (chance[key] === undefined) {
        const repImg = r.technique === REPEAT ? half : downsample2(luminance((await show(lab, REPEAT, base)).data, img.width, img.height), img.width, img.height);
        chance[key] = featureRecurrence(repImg.lum, repImg.width, repImg.height, { ...o, skip: nearLattice(p.lag / 2, o.patch) });
        if (r.technique !== REPEAT) await show(lab, r.technique, params);
      }
      const t = timing.get(`${r.technique}/${r.blend ?? 'linear'}`);
      rows.push({
        texture,
        technique: r.technique,
        blend: r.blend,
        phase: p.value,
        grid: gridCue(lum, img.width, img.height, p.lag),
        features: featureRecurrence(half.lum, half.width, half.height, o),
        featuresChance: chance[key] ?? NaN,
        contrast: std(lum) / rep.std,
        w1: wasserstein1(luminanceHistogram(lum), rep.hist),
        fetches: t?.fetches.mean ?? NaN,
        table: t?.fetches.table?.mean ?? 0,
        ms: t?.gpu.medianMs ?? NaN,
        vsRepeat: t?.vs ?? NaN,
      });
    }
    if (rep) {
      const against = async (technique: string, params: Record<string, unknown>, ref: { std: number; hist: Float64Array }) => {
        const img = await show(lab, technique, params);
        const lum = luminance(img.data, img.width, img.height);
        return { contrast: std(lum) / ref.std, w1: wasserstein1(luminanceHistogram(lum), ref.hist) };
      };
      // the closest the camera goes (a smaller distance is clamped to it, with a warning)
      const close = { ...base, dist: dist.min };
      const ri = await show(lab, REPEAT, close);
      const repClose = luminance(ri.data, ri.width, ri.height);
      const closeRef = { std: std(repClose), hist: luminanceHistogram(repClose) };
      why.push({
        texture,
        histogramAt0: await against('tiling-histogram', { ...base, variation: 0 }, rep),
        histogramMagnified: await against('tiling-histogram', { ...close, variation: 0 }, closeRef),
        hexGain: { gain: HEX_GAIN, ...(await against('tiling-hex', { ...base, variation: 1, blend: 'linear', contrastgain: HEX_GAIN }, rep)) },
        hexNoGain: { gain: HEX_NO_GAIN, ...(await against('tiling-hex', { ...base, variation: 1, blend: 'linear', contrastgain: HEX_NO_GAIN }, rep)) },
      });
      await show(lab, 'tiling-hex', { ...base, contrastgain: contrastGain.default });
    }
  }
  // leave the page as the other sections expect it: a later lab.set carries ch0 over
  await show(lab, REPEAT, { ch0: 'stones' });
  return { lagPx, rows, why };
}
