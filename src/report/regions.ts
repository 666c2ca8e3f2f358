// PSNR and SSIM over a region of the image (a mask), consistent with the whole-image metrics of
// metrics/image-metrics.ts: PSNR over the RGB of the masked pixels; SSIM as the mean of the
// Gaussian-window SSIM map (metrics/ssim.ts) over the windows centred on masked pixels. With an
// all-true mask both equal the whole-image values. Pure code.
import { type Pixels, maskPixels, psnr } from '../metrics/image-metrics';
import { ssimGaussian } from '../metrics/ssim';
import type { Region } from './types';

/** The SSIM map of two RGBA images and the pixel each map entry is centred on. */
export function ssimMap(a: Pixels, b: Pixels, width: number, height: number): { data: ArrayLike<number>; width: number; height: number; scale: number; offset: number } {
  const m = ssimGaussian(a, b, width, height);
  return { data: m.map, width: m.mapWidth, height: m.mapHeight, scale: 1, offset: m.offset };
}

/**
 * PSNR and SSIM of a against b over the pixels where mask is non-zero (NaN when empty); with
 * `half` (b's reference at N/2) also b's noise floor over the same pixels.
 */
export function regionMetrics(a: Pixels, b: Pixels, width: number, height: number, mask?: ArrayLike<number>, half?: Pixels): Region {
  const r = metricsOver(a, b, width, height, mask);
  if (!half || r.pixels === 0) return r;
  const f = metricsOver(half, b, width, height, mask);
  return { ...r, floor: { psnr: f.psnr, ssim: f.ssim } };
}

function metricsOver(a: Pixels, b: Pixels, width: number, height: number, mask?: ArrayLike<number>): Region {
  const inMask = (p: number): boolean => (mask ? Boolean(mask[p]) : true);
  let pixels = 0;
  for (let p = 0; p < width * height; p++) if (inMask(p)) pixels++;
  if (pixels === 0) return { pixels, psnr: NaN, ssim: NaN };
  const pa = mask ? maskPixels(a, inMask) : a;
  const pb = mask ? maskPixels(b, inMask) : b;
  const map = ssimMap(a, b, width, height);
  let sum = 0;
  let n = 0;
  for (let y = 0; y < map.height; y++) {
    for (let x = 0; x < map.width; x++) {
      const cx = Math.min(width - 1, (x + map.offset) * map.scale);
      const cy = Math.min(height - 1, (y + map.offset) * map.scale);
      if (!inMask(cy * width + cx)) continue;
      sum += map.data[y * map.width + x] ?? 0;
      n++;
    }
  }
  return { pixels, psnr: psnr(pa, pb), ssim: n > 0 ? sum / n : NaN };
}
