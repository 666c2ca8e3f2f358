import { describe, expect, it } from 'vitest';
import { THRESHOLDS, brokenCues, claims } from '../src/report/claims';
import { sampleData } from './report-data';

const verdicts = (d = sampleData()) => claims(d).map((c) => c.verdict);

describe('report claims', () => {
  it('gives all eight claims a verdict, in order; 3 is never measurable on SwiftShader', () => {
    const c = claims(sampleData());
    expect(c.map((x) => x.id)).toEqual([1, 2, 3, 4, 5, 6, 7, 8]);
    expect(verdicts()).toEqual(['confirmed', 'confirmed', 'not measurable here', 'confirmed', 'confirmed', 'confirmed', 'confirmed', 'confirmed']);
    for (const x of c) expect(x.measurement).not.toMatch(/NaN|undefined/);
  });

  it('claim 1: a fetch count that differs from the one the text states contradicts it', () => {
    const d = sampleData();
    const r = d.table.rows.find((x) => x.technique === 'tiling-virtual');
    if (r) r.fetches = { ...r.fetches, mean: 2, max: 2 };
    expect(verdicts(d)[0]).toBe('contradicted');
  });

  it('claim 2: one k >= 8 below the SSIM or PSNR threshold contradicts it; k < 8 does not matter', () => {
    const d = sampleData();
    for (const r of d.blend) if (r.k < 8) r.blend = { ...r.blend, ssim: 0.5, psnr: 10 };
    expect(verdicts(d)[1]).toBe('confirmed');
    const k8 = d.blend.find((r) => r.k === 8 && r.view === 'seam');
    if (k8) k8.blend = { ...k8.blend, psnr: THRESHOLDS.equivalentPsnrDb - 0.1 };
    expect(verdicts(d)[1]).toBe('contradicted');
  });

  it('claim 4: a weight jump across an axis switch contradicts "smooth"', () => {
    const d = sampleData();
    d.weights.jumpsMajor = 3;
    d.weights.stepMajor = 200;
    expect(verdicts(d)[3]).toBe('contradicted');
    expect(claims(d)[3]?.measurement).toContain('200');
  });

  it('claim 4 gets a second row for biplanar-adaptive when the report measured it, by the same jump threshold', () => {
    const steps = (max: number, jumps: number) => ({ max, jumps, pairs: 4329 });
    const region = { pixels: 8225, psnr: 39.8, ssim: 0.9988 };
    const d = sampleData();
    d.adaptive = {
      k: 8,
      zone: 10,
      fetches: { mean: 2.004, max: 3, pixels: 97_363 },
      near: { adaptive: steps(15, 0), biplanar: steps(236, 103), triplanar: steps(9, 0) },
      sphereMax: 20,
      aligned: 89_138,
      alignedPure: 89_138,
      nonFinite: [{ k: 8, pixels: 0 }, { k: 128, pixels: 0 }],
      blendOrbit: region,
      zoneOrbit: region,
      blendSeam: region,
    };
    const c = claims(d);
    expect(c.map((x) => x.id)).toEqual([1, 2, 3, 4, 4, 5, 6, 7, 8]);
    expect(c[4]?.verdict).toBe('confirmed');
    expect(c[4]?.measurement).toContain('adaptive 15, 0 jumps');
    expect(c[4]?.measurement).not.toMatch(/NaN|undefined/);
    d.adaptive.near.adaptive = steps(THRESHOLDS.weightJump, 1);
    expect(claims(d)[4]?.verdict).toBe('contradicted');
  });

  it('claim 5: differences away from the plane changes, or textureGrad no better near the seams, contradict it', () => {
    const d = sampleData();
    d.gradients.differOnSwitch = Math.floor(d.gradients.differ * 0.5);
    expect(verdicts(d)[4]).toBe('contradicted');
    const e = sampleData();
    const grad = e.gradients.rows[2];
    if (grad) grad.seams = { ...grad.seams, psnr: 19 };
    expect(verdicts(e)[4]).toBe('contradicted');
  });

  it('claims 5 and 6: a ranking within the reference\'s noise floor is "not resolved"', () => {
    const d = sampleData();
    // texture() and textureGrad() near the seams 0.5 dB apart with floors of 25 dB: RMSEs 25.8 vs 24.4, floors 14.3 each
    for (const r of d.gradients.rows) r.seams = { ...r.seams, psnr: r.lookup === 'texture' ? 19.9 : 20.4, floor: { psnr: 25, ssim: 0.9 } };
    expect(verdicts(d)[4]).toBe('not resolved');
    const e = sampleData();
    // analytic slightly worse than hardware at the silhouettes, within a coarse floor
    for (const r of e.rayDiff.rows) r.silhouettes = { ...r.silhouettes, psnr: r.derivatives === 'analytic' ? 20.0 : 20.1, floor: { psnr: 30, ssim: 0.95 } };
    expect(verdicts(e)[5]).toBe('not resolved');
    // the same difference with a fine floor: resolved, and against the claim
    for (const r of e.rayDiff.rows) r.silhouettes = { ...r.silhouettes, floor: { psnr: 80, ssim: 1 } }; // floors of 0.03 levels against an RMSE step of 0.3
    expect(verdicts(e)[5]).toBe('contradicted');
  });

  it('claim 6: analytic leaving too many wrong mips contradicts it', () => {
    const d = sampleData();
    const an = d.rayDiff.rows.find((r) => r.derivatives === 'analytic');
    if (an) an.wrongMipNear = 300;
    expect(verdicts(d)[5]).toBe('contradicted');
  });

  it('claim 7: cues broken relative to the plain repeat and chance; identical profiles contradict it', () => {
    const d = sampleData();
    expect(brokenCues(d, 'tiling-offset')).toEqual(['phase']);
    expect(brokenCues(d, 'tiling-voronoi')).toEqual(['phase', 'grid']);
    expect(brokenCues(d, 'tiling-virtual')).toEqual(['phase', 'grid', 'features']);
    const v = d.tiling.rows.find((r) => r.technique === 'tiling-virtual');
    if (v) v.cues = { ...v.cues, features: 0.9 };
    expect(verdicts(d)[6]).toBe('contradicted');
  });

  it('claim 8: the cheapest method that breaks the phase cue and keeps contrast must be Method B', () => {
    const d = sampleData();
    const offset = d.tiling.measurement.rows.find((r) => r.technique === 'tiling-offset');
    if (offset) offset.gpu = { ...offset.gpu, medianMs: 50 };
    expect(verdicts(d)[7]).toBe('contradicted');
    const lowContrast = d.tiling.rows.find((r) => r.technique === 'tiling-offset');
    if (lowContrast) lowContrast.cues = { ...lowContrast.cues, std: 30 };
    expect(verdicts(d)[7]).toBe('confirmed');
  });

  it('missing data is "not measurable here", never a verdict by default', () => {
    const d = sampleData();
    d.tiling.rows = [];
    d.rayDiff.nearPixels = 0;
    d.blend = [];
    const v = verdicts(d);
    expect(v[1]).toBe('not measurable here');
    expect(v[5]).toBe('not measurable here');
    expect(v[6]).toBe('not measurable here');
  });
});
