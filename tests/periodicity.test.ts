import { describe, expect, it } from 'vitest';
import { luminance, periodicity, shiftedCorrelation, tilePeriodPx } from '../src/metrics/periodicity';

/** A deterministic pseudo-random value in [0, 1) per integer pair (no Math.random: tests repeat). */
const noise = (x: number, y: number): number => {
  let h = (Math.imul(x, 374761393) + Math.imul(y, 668265263)) | 0;
  h = Math.imul(h ^ (h >>> 13), 1274126177);
  return ((h ^ (h >>> 16)) >>> 0) / 4294967296;
};

const image = (w: number, h: number, f: (x: number, y: number) => number): Float64Array => {
  const out = new Float64Array(w * h);
  for (let y = 0; y < h; y++) for (let x = 0; x < w; x++) out[y * w + x] = f(x, y);
  return out;
};

describe('periodicity', () => {
  const W = 120;
  const H = 90;
  const P = 30;

  it('is 1 for an image that repeats exactly with the lag', () => {
    const img = image(W, H, (x, y) => noise(x % P, y % P));
    const p = periodicity(img, W, H, P);
    expect(p.value).toBeCloseTo(1, 10);
    expect(p.x).toBeCloseTo(1, 10);
    expect(p.y).toBeCloseTo(1, 10);
    expect(p.lag).toBe(P);
  });

  it('is near 0 for white noise', () => {
    const img = image(W, H, noise);
    expect(Math.abs(periodicity(img, W, H, P).value)).toBeLessThan(0.05);
  });

  it('sees a tiled image with fresh content in every tile as non-periodic', () => {
    // the same structure as the lab's methods: a tile grid, but each tile shows another window
    const img = image(W, H, (x, y) => noise((x % P) + 1000 * Math.floor(x / P), (y % P) + 1000 * Math.floor(y / P)));
    expect(Math.abs(periodicity(img, W, H, P).value)).toBeLessThan(0.05);
  });

  it('is invariant to brightness and contrast', () => {
    const img = image(W, H, (x, y) => noise(x % P, y % P) + 0.3 * noise(x, y));
    const ref = periodicity(img, W, H, P).value;
    const changed = img.map((v) => 40 + 3 * v);
    expect(periodicity(changed, W, H, P).value).toBeCloseTo(ref, 10);
    expect(ref).toBeGreaterThan(0.5);
    expect(ref).toBeLessThan(0.99);
  });

  it('measures each axis on its own', () => {
    // repeats along x only
    const img = image(W, H, (x, y) => noise(x % P, y));
    const p = periodicity(img, W, H, P);
    expect(p.x).toBeCloseTo(1, 10);
    expect(Math.abs(p.y)).toBeLessThan(0.1);
    expect(p.value).toBeCloseTo((p.x + p.y) / 2, 12);
  });

  it('interpolates fractional lags linearly', () => {
    // a smooth periodic signal with a fractional period: exact lag gives ~1, a half-period lag ~ -1
    const period = 25.5;
    const img = image(W, H, (x, y) => Math.sin((2 * Math.PI * x) / period) * Math.sin((2 * Math.PI * y) / period));
    const exact = periodicity(img, W, H, period).value;
    expect(exact).toBeGreaterThan(0.99);
    expect(exact).toBeGreaterThan(periodicity(img, W, H, Math.floor(period)).value); // rounding the lag loses
    expect(periodicity(img, W, H, period / 2).value).toBeLessThan(-0.98);
  });

  it('gives NaN for a flat image or a lag without overlap', () => {
    const flat = image(W, H, () => 7);
    expect(periodicity(flat, W, H, P).value).toBeNaN();
    expect(shiftedCorrelation(image(W, H, noise), W, H, W, 1, 0)).toBeNaN();
    expect(shiftedCorrelation(image(W, H, noise), W, H, -1, 1, 0)).toBeNaN();
  });
});

describe('tilePeriodPx and luminance', () => {
  it('is height / (dist * scale): the lab test setup gives whole pixels', () => {
    expect(tilePeriodPx(270, 9, 0.5)).toBe(60);
    expect(tilePeriodPx(270, 7.5, 0.5)).toBe(72);
    expect(tilePeriodPx(270, 10, 0.4)).toBeCloseTo(67.5, 12);
  });
  it('weights RGB by Rec. 709 and ignores alpha', () => {
    const y = luminance([255, 0, 0, 0, 0, 255, 0, 255, 0, 0, 255, 9], 3, 1);
    expect(y[0]).toBeCloseTo(0.2126 * 255, 9);
    expect(y[1]).toBeCloseTo(0.7152 * 255, 9);
    expect(y[2]).toBeCloseTo(0.0722 * 255, 9);
  });
});
