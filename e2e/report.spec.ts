// `npm run report` at the small CI size: the same driver the script runs, on the test server's page,
// written to a temporary folder (the committed docs/report.md is never touched), and its numbers
// checked for sanity against the registry and each other.
import { createHash } from 'node:crypto';
import { existsSync, mkdtempSync, readFileSync, rmSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { QUICK } from '../src/report/args';
import { claims } from '../src/report/claims';
import { runReport, writeReport } from '../src/report/driver';
import { REPEAT, TILING_METHODS } from '../src/report/types';
import { TECHNIQUES } from '../src/techniques';
import { expect, test } from './fixtures';

const COMMITTED = 'docs/report.md';
const digest = (f: string): string => (existsSync(f) ? createHash('sha256').update(readFileSync(f)).digest('hex') : 'absent');

test('the report runs at the small size and its numbers are sane', async ({ page, consoleErrors }) => {
  test.setTimeout(300_000);
  const before = digest(COMMITTED);
  const out = mkdtempSync(join(tmpdir(), 'lab-report-'));
  try {
    const lines: string[] = [];
    const r = await runReport(page, QUICK, (l) => lines.push(l));
    const d = r.data;
    // the CLI's progress: a start and an end line per step, and in the long cost table a line per
    // technique's reference as it is done (from the page's console)
    expect(lines.filter((l) => /^table \(all techniques, with references\)(:| …)/.test(l))).toHaveLength(2);
    expect(lines).toContainEqual(expect.stringMatching(/^  timed draws: [0-9.]+ s$/));
    for (const [i, t] of TECHNIQUES.entries()) {
      expect(lines, `a progress line for ${t.slug}'s reference`).toContainEqual(expect.stringMatching(new RegExp(`^  reference ${i + 1}/${TECHNIQUES.length}, ${t.slug}: [0-9.]+ s`)));
    }
    const md = readFileSync(writeReport(out, r), 'utf8');
    expect(d.renderer).toMatch(/SwiftShader|ANGLE/);
    expect(d.table.method).toBe('timer-query');
    expect(d.table.size).toEqual({ width: QUICK.width, height: QUICK.height });

    // fetch counts as the registry states them; every textured pixel counted, none non-finite
    expect(d.table.rows.map((x) => x.technique)).toEqual(TECHNIQUES.map((t) => t.slug));
    for (const t of TECHNIQUES) {
      const row = d.table.rows.find((x) => x.technique === t.slug);
      const msg = `${t.slug}: ${JSON.stringify(row?.fetches)}`;
      expect(row?.fetches.max, msg).toBe(t.fetches);
      expect(row?.fetches.nonFinite, msg).toBe(0);
      if (t.fetchesMin !== undefined) expect(row?.fetches.mean, msg).toBeGreaterThan(t.fetchesMin);
      else expect(row?.fetches.mean, msg).toBe(t.fetches);
    }

    // GPU times positive and finite, min <= median <= max; PSNR a number or +inf; SSIM in (0, 1]
    const timed = [...d.table.rows, ...d.tiling.measurement.rows].map((x) => x.gpu);
    for (const g of [d.table.untextured, d.tiling.measurement.untextured, ...timed]) {
      expect(Number.isFinite(g.medianMs) && g.medianMs > 0, JSON.stringify(g)).toBe(true);
      expect(g.minMs).toBeLessThanOrEqual(g.medianMs);
      expect(g.maxMs).toBeGreaterThanOrEqual(g.medianMs);
      expect(g.draws).toBe(QUICK.draws);
    }
    const regions = [
      ...d.table.rows.map((x) => x.reference),
      ...Object.values(d.tableInterior),
      ...d.blend.flatMap((x) => [x.whole, x.blend]),
      ...d.gradients.rows.flatMap((x) => [x.whole, x.seams, x.elsewhere]),
      ...d.rayDiff.rows.flatMap((x) => [x.whole, x.silhouettes, x.elsewhere]),
    ];
    expect(regions.length).toBeGreaterThan(50);
    // every figure against a reference carries that reference's floor over the same pixels (at the
    // quick N = 2 the floor, N = 1 against 2, is coarse: it may lie below the figure, so only its presence is checked)
    const vsRef = [
      ...d.table.rows.map((x) => x.reference),
      ...Object.values(d.tableInterior),
      ...d.gradients.rows.flatMap((x) => [x.whole, x.seams, x.elsewhere]),
      ...d.rayDiff.rows.flatMap((x) => [x.whole, x.silhouettes, x.elsewhere]),
    ];
    for (const m of vsRef) {
      expect(m?.floor?.psnr, JSON.stringify(m)).toBeGreaterThan(5);
      expect(m?.floor?.ssim, JSON.stringify(m)).toBeLessThanOrEqual(1);
    }
    expect(d.referenceConvergence.psnr, 'the reference agrees with itself better than brute force does').toBeGreaterThan(d.referenceConvergence.brute.psnr);
    for (const m of regions) {
      const msg = JSON.stringify(m);
      expect(m, msg).toBeDefined();
      expect(Number.isFinite(m?.psnr) || m?.psnr === Infinity, msg).toBe(true);
      expect(m?.psnr, msg).toBeGreaterThan(5);
      expect(m?.ssim, msg).toBeGreaterThan(0);
      expect(m?.ssim, msg).toBeLessThanOrEqual(1);
    }
    // biplanar approaches triplanar as k grows (each view), and the textured regions were found
    for (const view of ['orbit', 'seam'] as const) {
      const ks = d.blend.filter((x) => x.view === view);
      expect(ks.map((x) => x.k)).toEqual([2, 4, 8, 16, 32]);
      expect(ks[4]?.blend.psnr ?? 0, view).toBeGreaterThan(ks[0]?.blend.psnr ?? Infinity);
    }
    expect(d.gradients.majorSwitch).toBeGreaterThan(0);
    expect(d.rayDiff.nearPixels).toBeGreaterThan(0);

    // periodicity: the plain repeat repeats (>= 0.9), every method less
    const phase = (s: string): number => d.tiling.rows.find((x) => x.technique === s)?.cues.phase ?? NaN;
    expect(d.tiling.lagPx).toBe(QUICK.height / 4.5);
    expect(phase(REPEAT)).toBeGreaterThanOrEqual(0.9);
    for (const m of TILING_METHODS) expect(phase(m), `${m} ${phase(m)} vs repeat ${phase(REPEAT)}`).toBeLessThan(phase(REPEAT));

    // all eight claims (claim 4 twice: biplanar and biplanar-adaptive), each with a verdict, in the data and in the Markdown
    const c = claims(d);
    expect(c.map((x) => x.id)).toEqual([1, 2, 3, 4, 4, 5, 6, 7, 8]);
    for (const x of c) expect(['confirmed', 'contradicted', 'not resolved', 'not measurable here']).toContain(x.verdict);
    expect(c[0]?.verdict, c[0]?.measurement).toBe('confirmed'); // exact counts: no reason to differ at any size
    expect(c[2]?.verdict).toBe('not measurable here');
    for (const x of c) expect(md).toContain(`| ${x.id} | ${x.claim.replace(/\|/g, '\\|')} |`);
    expect(md).not.toMatch(/NaN|undefined/);
    expect(md).toContain(d.renderer);

    // every linked image was written, is a PNG of the render size's order, and they stay small
    const links = [...md.matchAll(/\]\(report\/([^)]+\.png)\)/g)].map((m) => m[1] ?? '');
    expect(links.length).toBeGreaterThanOrEqual(12);
    let bytes = 0;
    for (const f of links) {
      const p = join(out, 'report', f);
      expect(existsSync(p), p).toBe(true);
      expect(readFileSync(p).subarray(1, 4).toString()).toBe('PNG');
      bytes += statSync(p).size;
    }
    expect(bytes).toBeLessThan(1_000_000);
  } finally {
    rmSync(out, { recursive: true, force: true });
  }
  expect(digest(COMMITTED), 'the committed report is left alone').toBe(before);
  expect(consoleErrors).toEqual([]);
});
