import { describe, expect, it } from 'vitest';
import { psnr, ssim } from '../src/metrics/image-metrics';

function pattern(w: number, h: number): Uint8Array {
  const px = new Uint8Array(w * h * 4);
  for (let y = 0; y < h; y++)
    for (let x = 0; x < w; x++) {
      const i = (y * w + x) * 4;
      px[i] = (x * 7 + y * 3) % 256;
      px[i + 1] = ((x ^ y) * 5) % 256;
      px[i + 2] = 128 + 100 * Math.sin(x / 5) * Math.cos(y / 7);
      px[i + 3] = 255;
    }
  return px;
}

describe('image metrics', () => {
  const w = 64;
  const h = 48;
  const a = pattern(w, h);
  it('SSIM of an image with itself is 1 and PSNR is infinite', () => {
    expect(ssim(a, a, w, h)).toBeCloseTo(1, 10);
    expect(psnr(a, a)).toBe(Infinity);
  });
  it('a known perturbation gives the expected PSNR', () => {
    // +10 on every colour channel where it fits, -10 elsewhere: MSE = 100 -> 10 log10(255^2/100)
    const b = a.map((v, i) => (i % 4 === 3 ? v : v <= 245 ? v + 10 : v - 10));
    expect(psnr(a, b)).toBeCloseTo(10 * Math.log10((255 * 255) / 100), 6);
    expect(psnr(a, b)).toBeCloseTo(28.1308, 3);
  });
  it('SSIM drops with structure loss, more for noise than for a small shift in brightness', () => {
    const bright = a.map((v, i) => (i % 4 === 3 ? v : Math.min(255, v + 4)));
    let x = 7;
    const noisy = a.map((v, i) => {
      x = (Math.imul(x, 1103515245) + 12345) >>> 0;
      return i % 4 === 3 ? v : Math.max(0, Math.min(255, v + ((x >>> 24) - 128) * 0.6));
    });
    const sb = ssim(a, bright, w, h);
    const sn = ssim(a, noisy, w, h);
    expect(sb).toBeGreaterThan(0.97);
    expect(sn).toBeLessThan(sb);
    expect(sn).toBeLessThan(0.9);
  });
  it('refuses images of different sizes', () => {
    expect(() => psnr(a, a.slice(4))).toThrow();
    expect(() => ssim(a, a, w + 1, h)).toThrow();
  });
});
