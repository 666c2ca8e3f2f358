import { describe, expect, it } from 'vitest';
import { gaussianTaps, luma601, ssimGaussian } from '../src/metrics/ssim';

const W = 32;
const H = 24;
/** Integer-only pattern pair, so an independent implementation rebuilds exactly the same pixels. */
function pair(): [Uint8Array, Uint8Array] {
  const a = new Uint8Array(W * H * 4);
  const b = new Uint8Array(W * H * 4);
  for (let y = 0; y < H; y++)
    for (let x = 0; x < W; x++) {
      const i = (y * W + x) * 4;
      const r = (x * 7 + y * 3) % 256;
      const g = ((x ^ y) * 5) % 256;
      const bl = (x * x + 3 * y) % 256;
      a.set([r, g, bl, 255], i);
      b.set([Math.min(255, r + ((x * y) % 17)), Math.max(0, g - ((x + 2 * y) % 11)), (bl + 40) % 256, 255], i);
    }
  return [a, b];
}

describe('SSIM, Wang et al. 2004 (11x11 Gaussian window, sigma 1.5, Rec. 601 luma, valid windows)', () => {
  const [a, b] = pair();
  // expected values from an independent implementation (plain Python, direct 2-D window sums, no
  // separable filtering), run once on this pair
  it('matches the independent values for one image pair', () => {
    const r = ssimGaussian(a, b, W, H);
    expect(r.mapWidth).toBe(W - 10);
    expect(r.mapHeight).toBe(H - 10);
    expect(r.offset).toBe(5);
    expect(r.mssim).toBeCloseTo(0.8864603494, 8);
    expect(r.map[0]).toBeCloseTo(0.9742817635, 8);
    expect(r.map[r.map.length - 1]).toBeCloseTo(0.8457403234, 8);
    expect(r.map[5 * (W - 10) + 3]).toBeCloseTo(0.9838689848, 8);
  });
  it('is 1 for identical images and symmetric', () => {
    expect(ssimGaussian(a, a, W, H).mssim).toBeCloseTo(1, 12);
    expect(ssimGaussian(b, a, W, H).mssim).toBeCloseTo(ssimGaussian(a, b, W, H).mssim, 12);
  });
  it('uses a normalised Gaussian window and Rec. 601 luma', () => {
    const t = gaussianTaps();
    expect(t.reduce((s, v) => s + v, 0)).toBeCloseTo(1, 12);
    expect((t[5] ?? 0) / (t[0] ?? 1)).toBeCloseTo(Math.exp(25 / 4.5), 6); // exp(5² / (2 · 1.5²))
    expect(luma601([100, 200, 50, 255], 1, 1)[0]).toBeCloseTo(0.299 * 100 + 0.587 * 200 + 0.114 * 50, 10);
  });
  it('is NaN below one window and refuses mismatched sizes', () => {
    expect(ssimGaussian(new Uint8Array(40), new Uint8Array(40), 10, 1).mssim).toBeNaN();
    expect(() => ssimGaussian(a, b.slice(4), W, H)).toThrow();
  });
});
