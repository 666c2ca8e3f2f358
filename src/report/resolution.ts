// When a figure against the reference says something about the technique and not about the
// reference's own error. Pure code.
//
// Over one set of pixels RMSE is a (scaled) Euclidean norm, so for technique A, reference R and the
// unknown truth T the triangle inequality bounds the measured error m = |A - R| against the true one
// t = |A - T|:  |m - t| <= |R - T| <= f,  where f, the floor, is estimated conservatively by the
// reference at N/2 against N (src/app/reference.ts). Hence:
//   an error is resolved when m >= 2 f: then t lies within m +- f, at least half of m;
//   a ranking of A over B is resolved when |m_A - m_B| > f_A + f_B: their intervals do not overlap.
import type { Region } from './types';

/** RMSE in 8-bit levels from a PSNR in dB (0 for identical images). */
export const rmseOf = (db: number): number => (Number.isFinite(db) ? 255 / 10 ** (db / 20) : db > 0 ? 0 : NaN);

/** A measured error this many times its floor is resolved. */
export const RESOLVE_FACTOR = 2;

/** Is this error against the reference larger than the reference's own? undefined without a floor. */
export function errorResolved(r: Region): boolean | undefined {
  if (!r.floor || r.pixels === 0) return undefined;
  return rmseOf(r.psnr) >= RESOLVE_FACTOR * rmseOf(r.floor.psnr);
}

/** Can the reference tell a's error from b's over these pixels? undefined without floors. */
export function differenceResolved(a: Region, b: Region): boolean | undefined {
  if (!a.floor || !b.floor || a.pixels === 0 || b.pixels === 0) return undefined;
  return Math.abs(rmseOf(a.psnr) - rmseOf(b.psnr)) > rmseOf(a.floor.psnr) + rmseOf(b.floor.psnr);
}

/** "yes" / "not resolved" / "—" for a table cell. */
export const resolvedCell = (v: boolean | undefined): string => (v === undefined ? '—' : v ? 'yes' : 'not resolved');
