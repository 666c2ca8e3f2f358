// Number and table formatting for the report's Markdown. Pure.
import type { Region } from './types';

export { line, table } from '../metrics/measure-table';
export const db = (v: number): string => (Number.isFinite(v) ? v.toFixed(2) : v > 0 ? '∞' : '—');
export const f2 = (v: number): string => (Number.isFinite(v) ? v.toFixed(2) : '—');
export const f3 = (v: number): string => (Number.isFinite(v) ? v.toFixed(3) : '—');
export const f4 = (v: number): string => (Number.isFinite(v) ? v.toFixed(4) : '—');
export const ms = (v: number): string => (v < 10 ? v.toFixed(2) : v.toFixed(1));
export const pct = (a: number, b: number): string => (b > 0 ? `${((100 * a) / b).toFixed(1)}%` : '—');
/** PSNR / SSIM, and against a reference its noise floor over the same pixels. */
export const region = (r: Region): string =>
  r.pixels > 0 ? `${db(r.psnr)} / ${f4(r.ssim)}${r.floor ? ` (floor ${db(r.floor.psnr)} / ${f4(r.floor.ssim)})` : ''}` : '—';
export const params = (p: Record<string, unknown>): string => Object.entries(p).map(([k, v]) => `${k}=${String(v)}`).join(' ');
