import { describe, expect, it } from 'vitest';
import { differenceResolved, errorResolved, rmseOf } from '../src/report/resolution';

const r = (psnr: number, floor?: number) => ({ pixels: 100, psnr, ssim: 0.9, ...(floor === undefined ? {} : { floor: { psnr: floor, ssim: 0.99 } }) });

describe('resolution against the reference noise floor', () => {
  it('converts PSNR to RMSE in 8-bit levels', () => {
    expect(rmseOf(20 * Math.log10(255 / 4))).toBeCloseTo(4, 10);
    expect(rmseOf(Infinity)).toBe(0);
  });
  it('an error is resolved from twice its floor (6.02 dB below it) on', () => {
    expect(errorResolved(r(30, 36.1))).toBe(true);
    expect(errorResolved(r(30, 35.9))).toBe(false);
    expect(errorResolved(r(30))).toBeUndefined();
  });
  it('a ranking is resolved when the RMSEs differ by more than the two floors together', () => {
    // RMSE 8.06 vs 7.19 (0.88 apart); floors of 0.405 each (56 dB) resolve it, floors of 0.453 (55 dB) do not
    expect(differenceResolved(r(30, 56), r(31, 56))).toBe(true);
    expect(differenceResolved(r(30, 55), r(31, 55))).toBe(false);
    expect(differenceResolved(r(30, 36), r(31, 36))).toBe(false); // each error resolved, their ranking not
    expect(differenceResolved(r(30), r(31, 40))).toBeUndefined();
  });
});
