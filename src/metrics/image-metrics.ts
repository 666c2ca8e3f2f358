// Image error metrics over RGBA pixel arrays in 8-bit levels (RGBA8 bytes, or a reference's unrounded
// levels, app/reference.ts): PSNR (own code: one line of math) and SSIM
// (ssim.ts: Wang et al. 2004, 11x11 Gaussian window, sigma 1.5, on Rec. 601 luma).
import { ssimGaussian } from './ssim';

/** PSNR cap: identical images report Infinity; callers that need a number use this. */
export const PSNR_CAP_DB = 100;

/** RGBA pixels, rows bottom-up, in 8-bit levels (0..255): bytes, or a reference's unrounded levels. */
export type Pixels = ArrayLike<number>;

/** Peak signal-to-noise ratio in dB over the RGB channels; Infinity for identical images. */
export function psnr(a: Pixels, b: Pixels): number {
  if (a.length !== b.length) throw new Error(`psnr: sizes differ (${a.length} vs ${b.length})`);
  let se = 0;
  let n = 0;
  for (let i = 0; i < a.length; i++) {
    if (i % 4 === 3) continue;
    const d = (a[i] ?? 0) - (b[i] ?? 0);
    se += d * d;
    n++;
  }
  const mse = se / Math.max(n, 1);
  return mse === 0 ? Infinity : 10 * Math.log10((255 * 255) / mse);
}

/** Mean SSIM of two RGBA images of the same size (1 = identical). */
export function ssim(a: Pixels, b: Pixels, width: number, height: number): number {
  return ssimGaussian(a, b, width, height).mssim;
}

/** Keep only the pixels where mask is true (for metrics over a region, e.g. near silhouettes). */
export function maskPixels(px: Pixels, mask: (pixel: number) => boolean): Float32Array {
  const out: number[] = [];
  for (let p = 0; p < px.length / 4; p++) if (mask(p)) out.push(px[p * 4] ?? 0, px[p * 4 + 1] ?? 0, px[p * 4 + 2] ?? 0, 255);
  return Float32Array.from(out);
}

export const formatPsnr = (db: number): string => (Number.isFinite(db) ? db.toFixed(2) : '∞');
