import { describe, expect, it } from 'vitest';
import { psnr, ssim } from '../src/metrics/image-metrics';
import { regionMetrics } from '../src/report/regions';

function pattern(w: number, h: number): Uint8Array {
  const px = new Uint8Array(w * h * 4);
  for (let i = 0; i < w * h; i++) {
    const x = i % w;
    const y = Math.floor(i / w);
    px.set([(x * 7 + y * 3) % 256, ((x ^ y) * 5) % 256, 128 + 100 * Math.sin(x / 5) * Math.cos(y / 7), 255], i * 4);
  }
  return px;
}

describe('region metrics', () => {
  const w = 64;
  const h = 48;
  const a = pattern(w, h);
  const b = a.map((v, i) => (i % 4 === 3 ? v : Math.min(255, v + ((i >> 2) % 3))));

  it('over every pixel they equal the whole-image PSNR and SSIM', () => {
    const r = regionMetrics(a, b, w, h, new Uint8Array(w * h).fill(1));
    expect(r.pixels).toBe(w * h);
    expect(r.psnr).toBeCloseTo(psnr(a, b), 10);
    expect(r.ssim).toBeCloseTo(ssim(a, b, w, h), 10);
    expect(regionMetrics(a, b, w, h)).toEqual(r);
  });

  it('with the reference at N/2, the floor is the same metric of it against the reference over the same pixels', () => {
    const half = b.map((v, i) => (i % 4 === 3 ? v : Math.max(0, v - ((i >> 2) % 2))));
    const mask = Uint8Array.from({ length: w * h }, (_, p) => (p % w < w / 2 ? 1 : 0));
    const r = regionMetrics(a, b, w, h, mask, half);
    const f = regionMetrics(half, b, w, h, mask);
    expect(r.floor).toEqual({ psnr: f.psnr, ssim: f.ssim });
    expect(r.psnr).toBe(regionMetrics(a, b, w, h, mask).psnr);
    expect(regionMetrics(a, b, w, h, mask).floor).toBeUndefined(); // no reference involved: no floor
  });

  it('identical images: infinite PSNR, SSIM 1', () => {
    expect(regionMetrics(a, a, w, h)).toMatchObject({ psnr: Infinity, ssim: 1 });
  });

  it('only the masked pixels count', () => {
    // differ only on the left half; the right half's mask sees (almost, through the SSIM windows) nothing
    const c = a.map((v, i) => (i % 4 !== 3 && (i >> 2) % w < w / 2 ? 255 - v : v));
    const right = Uint8Array.from({ length: w * h }, (_, p) => (p % w >= w / 2 + 8 ? 1 : 0));
    const left = Uint8Array.from({ length: w * h }, (_, p) => (p % w < w / 2 ? 1 : 0));
    expect(regionMetrics(a, c, w, h, right)).toMatchObject({ psnr: Infinity, ssim: 1 });
    const l = regionMetrics(a, c, w, h, left);
    expect(l.psnr).toBeLessThan(psnr(a, c));
    expect(l.ssim).toBeLessThan(0.5);
  });

  it('an empty mask gives NaN, not a number', () => {
    const r = regionMetrics(a, b, w, h, new Uint8Array(w * h));
    expect(r.pixels).toBe(0);
    expect(r.psnr).toBeNaN();
    expect(r.ssim).toBeNaN();
  });
});
