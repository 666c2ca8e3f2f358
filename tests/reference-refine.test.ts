// The reference's adaptive refinement (src/app/reference.ts): which pixels a level draws again,
// the strips it draws them in, and how a level's image replaces the reference and its estimate.
import { describe, expect, it } from 'vitest';
import {
  REFERENCE_GRID_ASPECT,
  REFINE_THRESHOLD,
  refineThreshold,
  refineThresholds,
  applyRefinement,
  checkReferenceRequest,
  endProgress,
  extendProgress,
  passStrips,
  pixelMask,
  referenceProgress,
  referenceStripRows,
  referenceUniforms,
  refinementMask,
  startProgress,
  stepProgress,
} from '../src/app/reference';
import { refine } from '../src/scene-params';

const rgba = (w: number, h: number, v: number) => new Uint8Array(w * h * 4).fill(v);
const set = (px: Uint8Array, w: number, x: number, y: number, c: number, v: number) => void (px[4 * (y * w + x) + c] = v);
const masked = (m: { bytes: Uint8Array }) => [...m.bytes.keys()].filter((p) => m.bytes[p] !== 0);

describe('reference refinement', () => {
  it('masks the 2x2 quads holding a pixel whose estimate reaches the threshold in any channel, only among the pixels the last level drew', () => {
    const [w, h] = [8, 4];
    const data = rgba(w, h, 50);
    const coarser = rgba(w, h, 50);
    const t = 2; // a later level's threshold (refineThreshold(2))
    set(coarser, w, 1, 0, 0, 50 + t); // red at the threshold: in
    set(coarser, w, 2, 1, 2, 50 - t - 3); // blue, darker: in
    set(coarser, w, 3, 2, 1, 50 + t - 1); // below: out
    set(coarser, w, 4, 3, 3, 0); // alpha is not colour: out
    const first = refinementMask(w, h, data, coarser, t);
    expect(masked(refinementMask(w, h, data, coarser, t - 1))).toContain(2 * w + 3); // a lower threshold takes the third
    // (1, 0) brings its quad at (0, 0), (2, 1) the one at (2, 0): all four pixels of each
    expect(masked(first)).toEqual([0, 1, 2, 3, w, w + 1, w + 2, w + 3]);
    expect(first.count).toBe(8);
    expect([...first.perRow]).toEqual([4, 4, 0, 0]);
    // the next level: only pixels the first drew, however much the others disagree; a quad-mate
    // the last level did not draw stays out (its N/2 and N would not be the pair of its estimate)
    const eligible = new Uint8Array(w * h);
    eligible[w + 2] = eligible[3] = eligible[6] = 255;
    expect(masked(refinementMask(w, h, data, coarser, t, eligible))).toEqual([3, w + 2]);
    // an odd size: the last column and row are quads of their own
    const [ow, oh] = [3, 3];
    const od = rgba(ow, oh, 9);
    const oc = rgba(ow, oh, 9);
    set(oc, ow, 2, 2, 0, 90);
    expect(masked(refinementMask(ow, oh, od, oc, t))).toEqual([8]);
    set(oc, ow, 1, 0, 0, 90);
    expect(masked(refinementMask(ow, oh, od, oc, t))).toEqual([0, 1, 3, 4, 8]);
  });

  it('decides on unrounded levels: just below the threshold stays out, though its bytes would round up to it', () => {
    const [w, h] = [4, 2];
    const data = new Float32Array(w * h * 4).fill(120.2);
    const coarser = data.slice();
    coarser[0] = 120.2 + REFINE_THRESHOLD - 0.05; // rounds to 121 against 120: 1 level in bytes, out in levels
    coarser[4 * 2 + 1] = 120.2 - REFINE_THRESHOLD; // at it: in
    expect(Math.round(coarser[0] ?? 0) - Math.round(data[0] ?? 0)).toBe(REFINE_THRESHOLD);
    expect(masked(refinementMask(w, h, data, coarser, REFINE_THRESHOLD))).toEqual([2, 3, w + 2, w + 3]);
  });

  it('applies a level: where drawn again, the reference so far becomes the coarser image and the finer one the reference', () => {
    const [w, h] = [3, 1];
    const data = new Uint8Array([10, 10, 10, 255, 20, 20, 20, 255, 30, 30, 30, 255]);
    const coarser = new Uint8Array([11, 11, 11, 255, 25, 25, 25, 255, 33, 33, 33, 255]);
    const fine = new Uint8Array([0, 0, 0, 255, 21, 22, 23, 255, 0, 0, 0, 255]);
    applyRefinement(pixelMask(w, h, (p) => p === 1), data, coarser, fine);
    expect([...data]).toEqual([10, 10, 10, 255, 21, 22, 23, 255, 30, 30, 30, 255]);
    expect([...coarser]).toEqual([11, 11, 11, 255, 20, 20, 20, 255, 33, 33, 33, 255]);
  });

  it('draws a level in strips of about a plain strip\'s rays, skipping rows with nothing to draw', () => {
    const [w, h, n] = [100, 200, 16];
    const step = referenceStripRows(h, n); // rows of a plain strip at this N
    expect(passStrips(w, h, n, 0, h).map(([, r]) => r).reduce((a, b) => a + b, 0)).toBe(h);
    // nothing masked: nothing drawn
    expect(passStrips(w, h, n, 0, h, pixelMask(w, h, () => false))).toEqual([]);
    // a full band of rows 50..99: as many strips as plain ones over those rows, together covering it
    const band = passStrips(w, h, n, 0, h, pixelMask(w, h, (p) => p >= 50 * w && p < 100 * w));
    expect(band.length).toBe(Math.ceil(50 / step));
    expect(band[0]?.[0]).toBe(50);
    expect(band.map(([, r]) => r).reduce((a, b) => a + b, 0)).toBe(50);
    // one pixel in every tenth row: few pixels, so one strip from the first such row to the last
    expect(passStrips(w, h, n, 0, h, pixelMask(w, h, (p) => p % (10 * w) === 7))).toEqual([[0, 191]]);
    // a strip of a mask ends only below an even row: no 2x2 quad drawn in two strips
    const full = passStrips(w, h, 32, 0, h, pixelMask(w, h, () => true));
    expect(full.length).toBeGreaterThan(10);
    expect(full.every(([y]) => y % 2 === 0)).toBe(true);
    // plain strips: an even number of rows, from even rows, a crop from an odd row first to the next
    expect(step % 2).toBe(0);
    const crop = passStrips(w, h, n, 7, 50);
    expect(crop[0]).toEqual([7, step - 7 % step]);
    expect(crop.slice(1).every(([y]) => y % step === 0)).toBe(true);
    expect(crop.map(([, r]) => r).reduce((a, b) => a + b, 0)).toBe(50);
  });

  it('the threshold doubles with each level, as its rays cost 4x the level before: 1, 2, 4 levels', () => {
    expect(REFINE_THRESHOLD).toBe(1);
    expect([1, 2, 3].map(refineThreshold)).toEqual([1, 2, 4]);
    expect(refineThresholds(3)).toEqual([1, 2, 4]);
    expect(refineThresholds(0)).toEqual([]);
    expect(refine.default).toBe(3);
  });

  it('the refine parameter\'s help states the thresholds the rule applies', () => {
    expect(refine.help).toContain(`disagree by ${REFINE_THRESHOLD} level or more`);
    expect(refine.help).toContain(`still disagree by ${refineThreshold(2)}, at 8N by ${refineThreshold(3)}`);
  });

  it('checks the levels asked for: 0..3, the page\'s `refine` by default', () => {
    expect(checkReferenceRequest({}, { refine: 1 }, 10, 10, 0).refine).toBe(1);
    expect(checkReferenceRequest({ refine: 0 }, { refine: 3 }, 10, 10, 0).refine).toBe(0);
    expect(checkReferenceRequest({}, {}, 10, 10, 0).refine).toBe(3);
    expect(() => checkReferenceRequest({ refine: 4 }, {}, 10, 10, 0)).toThrow('refine must be 0..3');
    expect(() => checkReferenceRequest({ refine: 1.5 }, {}, 10, 10, 0)).toThrow('refine must be 0..3');
    // brute force is the plain average it validates against: never refined
    expect(checkReferenceRequest({ quality: 'brute' }, { refine: 2 }, 10, 10, 0).refine).toBe(0);
    expect(checkReferenceRequest({}, { quality: 'brute', refine: 2 }, 10, 10, 0).refine).toBe(0);
    expect(() => checkReferenceRequest({ quality: 'brute', refine: 1 }, {}, 10, 10, 0)).toThrow('never refined');
  });

  it('takes other thresholds per level only as one positive number per level (the bench compares rules); none by default', () => {
    expect(checkReferenceRequest({}, {}, 10, 10, 0).thresholds).toBeUndefined();
    expect(checkReferenceRequest({ refine: 2, thresholds: [2, 2] }, {}, 10, 10, 0).thresholds).toEqual([2, 2]);
    expect(checkReferenceRequest({ refine: 0, thresholds: [] }, {}, 10, 10, 0).thresholds).toEqual([]);
    for (const bad of [[2], [2, 0, 4], [2, Number.NaN, 4], '2,2,4', [2, '2', 4], [1, , 4]]) {
      expect(() => checkReferenceRequest({ thresholds: bad as number[] }, {}, 10, 10, 0)).toThrow('thresholds must be 3 or more positive numbers');
    }
    expect(() => checkReferenceRequest({ quality: 'brute', thresholds: [1] }, {}, 10, 10, 0)).toThrow('never refined');
    const mine = [2, 2, 2];
    const o = checkReferenceRequest({ thresholds: mine }, {}, 10, 10, 0);
    mine[0] = 9;
    expect(o.thresholds, 'a copy: the caller may change its array while the reference renders').toEqual([2, 2, 2]);
  });

  it('lays the rays out on the adaptive grid unless refgrid=square or the request says otherwise; brute force always N x N', () => {
    expect(REFERENCE_GRID_ASPECT).toBe(4);
    expect(checkReferenceRequest({}, {}, 10, 10, 0).aspect).toBe(REFERENCE_GRID_ASPECT);
    expect(checkReferenceRequest({}, { refgrid: 'square' }, 10, 10, 0).aspect).toBe(1);
    expect(checkReferenceRequest({ aspect: 2 }, { refgrid: 'square' }, 10, 10, 0).aspect).toBe(2);
    expect(() => checkReferenceRequest({ aspect: 3 }, {}, 10, 10, 0)).toThrow('aspect must be one of 1, 2, 4, 8');
    expect(referenceUniforms('reference', 8, false, REFERENCE_GRID_ASPECT)).toEqual({ u_footprint: 1 / 8, u_refN: 8, u_refMasked: false, u_refAspect: REFERENCE_GRID_ASPECT, u_refEveryFetch: false });
    expect(referenceUniforms('reference', 8, true, 1)).toMatchObject({ u_refMasked: true, u_refAspect: 1 });
    expect(referenceUniforms('brute', 8, false, 4)).toEqual({ u_footprint: 0, u_refN: 8, u_refMasked: false, u_refAspect: 1, u_refEveryFetch: false });
  });

  it('skips the texels of blend terms of weight 0 unless the request says everyFetch; the switch is set on every draw', () => {
    expect(checkReferenceRequest({}, {}, 10, 10, 0).everyFetch).toBeUndefined();
    expect(checkReferenceRequest({ everyFetch: true }, {}, 10, 10, 0).everyFetch).toBe(true);
    expect(checkReferenceRequest({ everyFetch: false }, {}, 10, 10, 0).everyFetch).toBe(false);
    expect(() => checkReferenceRequest({ everyFetch: 'yes' as unknown as boolean }, {}, 10, 10, 0)).toThrow('everyFetch must be true or false');
    // a program keeps a uniform's last value: a draw that did not set it would inherit a timing run's true
    expect(referenceUniforms('reference', 8, false, 4)).toHaveProperty('u_refEveryFetch', false);
    expect(referenceUniforms('reference', 8, true, 4, true)).toHaveProperty('u_refEveryFetch', true);
  });

  it('the bar is its last starter\'s: another render\'s steps, levels and end leave it alone', () => {
    const page = {};
    const lab = {};
    startProgress('the page', 10, page);
    startProgress('lab.reference', 4, lab); // lab.reference() starts while the page's view draws on
    stepProgress(7, page);
    extendProgress(5, 'refining (page)', page);
    endProgress(page);
    expect(referenceProgress).toMatchObject({ active: true, label: 'lab.reference', strip: 0, strips: 4 });
    stepProgress(2, lab);
    extendProgress(3, 'refining 9 pixels at 16×16 rays', lab);
    expect(referenceProgress).toMatchObject({ active: true, label: 'refining 9 pixels at 16×16 rays', strip: 2, strips: 7 });
    endProgress(lab);
    expect(referenceProgress.active).toBe(false);
  });
});
