// A measurement as table rows, and as Markdown for "copy as Markdown". Pure code.
import type { Measurement } from '../app/measure';
import { formatPsnr } from './image-metrics';

export const MEASURE_HEADER = ['technique', 'fetches mean / max', 'GPU ms median (min–max)', '× untextured', '× 1-fetch repeat', 'PSNR vs ref (dB)', 'SSIM vs ref', 'ref noise floor PSNR / SSIM'];

/** One Markdown table row; `|` inside a cell is escaped. */
export const line = (cells: readonly (string | number)[]): string => `| ${cells.map((c) => String(c).replace(/\|/g, '\\|')).join(' | ')} |`;
/** A Markdown table: header, separator, rows. */
export const table = (head: readonly string[], rows: readonly (readonly (string | number)[])[]): string[] => [line(head), line(head.map(() => '---')), ...rows.map(line)];

const ms = (v: number): string => (v < 1 ? v.toFixed(3) : v.toFixed(2));

export function measureRows(m: Measurement): string[][] {
  const rows = m.rows.map((r) => [
    r.technique,
    `${r.fetches.mean.toFixed(2)} / ${r.fetches.max}`,
    `${ms(r.gpu.medianMs)} (${ms(r.gpu.minMs)}–${ms(r.gpu.maxMs)})`,
    r.vsUntextured.toFixed(2),
    r.vsOneFetch === undefined ? '—' : r.vsOneFetch.toFixed(2),
    r.reference ? formatPsnr(r.reference.psnr) : '—',
    r.reference ? r.reference.ssim.toFixed(4) : '—',
    r.reference?.floor ? `${formatPsnr(r.reference.floor.psnr)} / ${r.reference.floor.ssim.toFixed(4)}` : '—',
  ]);
  rows.push(['(untextured scene)', '0 / 0', `${ms(m.untextured.medianMs)} (${ms(m.untextured.minMs)}–${ms(m.untextured.maxMs)})`, '1.00', '—', '—', '—', '—']);
  return rows;
}

export function measureNotes(m: Measurement): string[] {
  const notes = [
    `renderer: ${m.renderer}`,
    `${m.size.width}×${m.size.height}, view ${m.view}, t = ${m.time.toFixed(2)} s; GPU time by ${m.method === 'timer-query' ? 'EXT_disjoint_timer_query_webgl2' : 'N draws + 1-pixel readPixels'}, ${m.untextured.draws} interleaved draws each after warm-up; reference: ${m.referenceN}×${m.referenceN} rays per pixel, each filtering its 1/${m.referenceN} share of the pixel; its noise floor: the same reference at ${Math.max(1, Math.round(m.referenceN / 2))}×${Math.max(1, Math.round(m.referenceN / 2))} against it (a PSNR at or above the floor is within the reference's own error)`,
  ];
  if (m.ab) notes.push(`A (${m.ab.a}) vs B (${m.ab.b}): PSNR ${formatPsnr(m.ab.psnr)} dB, SSIM ${m.ab.ssim.toFixed(4)}`);
  return notes;
}

export function measureMarkdown(m: Measurement): string {
  return [...table(MEASURE_HEADER, measureRows(m)), '', ...measureNotes(m).map((n) => `- ${n}`), ''].join('\n');
}
