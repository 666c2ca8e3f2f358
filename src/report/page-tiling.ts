// In-page measurement of the repetition methods in the top view: the three tiling cues and the cost.
import type { Lab } from '../app/lab-api';
import { luminance } from '../metrics/periodicity';
import { downsample2, featureRecurrence, gridCue, nearLattice } from './cues';
import { show } from './page-common';
import { REPEAT, TILING_METHODS, type TilingData, type ViewName, VIEWS } from './types';

/** Recurrence search settings for a half-resolution image with a tile of `lag` pixels. */
const recurrence = (lag: number) => ({ patch: Math.max(4, Math.round(lag / 4)), cols: 8, rows: 4, threshold: 0.9 });

/** The three tiling cues of every repetition method in the top view, and their cost there. */
export async function tiling(lab: Lab, draws: number): Promise<TilingData> {
  const view: ViewName = 'top';
  const rows = [];
  let lagPx = NaN;
  let featuresChance = NaN;
  for (const technique of [REPEAT, ...TILING_METHODS]) {
    const img = await show(lab, technique, { ...VIEWS[view], view: 'shaded', ...(technique === REPEAT ? {} : { variation: 1 }) });
    const p = lab.periodicity();
    lagPx = p.lag;
    const lum = luminance(img.data, img.width, img.height);
    const half = downsample2(lum, img.width, img.height);
    const o = recurrence(p.lag / 2);
    const features = featureRecurrence(half.lum, half.width, half.height, o);
    if (technique === REPEAT) featuresChance = featureRecurrence(half.lum, half.width, half.height, { ...o, skip: nearLattice(p.lag / 2, o.patch) });
    let s = 0;
    let s2 = 0;
    for (const v of lum) {
      s += v;
      s2 += v * v;
    }
    const mean = s / lum.length;
    rows.push({ technique, cues: { phase: p.value, grid: gridCue(lum, img.width, img.height, p.lag), features, std: Math.sqrt(Math.max(s2 / lum.length - mean * mean, 0)) } });
  }
  const measurement = await lab.measure({ techniques: [REPEAT, ...TILING_METHODS], draws, reference: false });
  return { view, lagPx, rows, featuresChance, measurement };
}
