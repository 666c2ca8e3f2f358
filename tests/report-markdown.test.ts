import { describe, expect, it } from 'vitest';
// @ts-expect-error: a plain ES module of the GPU report, no type declarations
import { END, START, spliceGpuSection } from '../scripts/gpu/gpu-section.mjs';
import { GPU_END, GPU_START, keepGpuSection, reportMarkdown } from '../src/report/markdown';
import { sampleData } from './report-data';
import { REFINE_THRESHOLD } from '../src/app/reference';

describe('report markdown', () => {
  const d = sampleData();
  const md = reportMarkdown(d);

  it('is a pure function of the data', () => {
    expect(reportMarkdown(sampleData())).toBe(md);
  });

  it('states renderer, machine, Chromium, date, size, N and runtime', () => {
    for (const s of ['ANGLE (test renderer)', 'Test CPU 9000', '2 cores', '23.5 GiB', 'Chromium 156.0.1', '2030-01-02 03:04 UTC', '480×270', '8×8 rays', 'in 123 s', 'load average 1.50']) {
      expect(md).toContain(s);
    }
  });

  it('has the method intro and every section the issue lists, then the claims', () => {
    const heads = md.split('\n').filter((l) => l.startsWith('## '));
    expect(heads).toEqual([
      '## How it was measured',
      '## 1. Cost and error of every technique',
      '## 2. Biplanar against triplanar, k = 2 … 32',
      '## 3. `gradients`: texture() against textureGrad(), near the seams',
      '## 4. `ray-differentials`: hardware against quad against analytic, near the silhouettes',
      '## 5. Repetition: periodicity and cost in the top view',
      "## 6. The seed's claims",
      '## Reproducing',
    ]);
    for (const s of ['SwiftShader', 'EXT_disjoint_timer_query_webgl2', 'interleaved', 'finest mip level', 'Gaussian window (σ = 1.5', 'not resolved']) expect(md).toContain(s);
  });

  it('prints the measured numbers, not made-up ones', () => {
    // table row: fetches, GPU median (min–max), ratios, PSNR/SSIM vs ref, and away from silhouettes
    // ... with the reference's noise floor beside every figure against it, and whether the error is resolved
    expect(md).toContain('| triplanar | 3.00 / 3 | 70.00 (63.00–84.00) | 3.50 | 1.75 | 32.05 | 0.9500 | 49.50 / 0.9991 | 30.50 / 0.9412 (floor 51.20 / 0.9990) | yes / yes |');
    expect(md).toContain('| (untextured scene) | 0 / 0 |');
    // reference convergence, and the brute-force mode's beside it
    expect(md).toContain('4×4 against 8×8 rays (refined: 1705 px at 16×16, 182 px at 32×32): reference PSNR 49.83 dB (away from silhouettes 51.17 dB) / SSIM 0.9987, 20 s for all; brute force 31.77 dB (31.90 dB) / SSIM 0.9436, 15 s');
    expect(md).toContain(`(\`refine\` levels, 3 by default): the 2×2 quad of a pixel where the reference at N/2 and at N differ by ${REFINE_THRESHOLD} level or more in a channel is drawn again at 2N, at 4N where N and 2N still differ by 2, at 8N by 4`);
    expect(md).toContain('The rays\' mean is kept unrounded (an RGBA32F target)');
    expect(md).toContain('| 8 | 38.00 / 0.9900 | 38.00 / 0.9900 (8225) |');
    expect(md).toContain('| texture | implicit | 22.00 / 0.8800 (floor 48.00 / 0.9990) | 19.90 / 0.8860 (floor 48.00 / 0.9990) | 22.70 / 0.8840 (floor 48.00 / 0.9990) |');
    expect(md).toContain('| hardware | 22.30 / 0.7800 (floor 48.00 / 0.9990) | 20.10 / 0.6560 (floor 48.00 / 0.9990) | 21.30 / 0.7580 (floor 48.00 / 0.9990) | 337 (17.8%) / 6 |');
    expect(md).toContain('| tiling-virtual | 3.00 / 3 | 55.0 (49.5–66.0) | 1.38 | 0.300 | 0.200 | 0.10 | 0.99 | phase, grid, features |');
    expect(md).not.toMatch(/NaN|undefined|\[object/);
  });

  it('says "not resolved" where an error is within twice its floor', () => {
    const e = sampleData();
    const inner = e.tableInterior.biplanar;
    if (inner) e.tableInterior.biplanar = { ...inner, psnr: 47, floor: { psnr: 48, ssim: 0.999 } };
    expect(reportMarkdown(e)).toMatch(/\| biplanar \|.*\| yes \/ not resolved \|$/m);
  });

  it('has one claims row per claim, each with a bold verdict', () => {
    const rows = md.split('\n').filter((l) => /^\| [1-8] \| /.test(l) && /\*\*(confirmed|contradicted|not resolved|not measurable here)\*\* \|$/.test(l));
    expect(rows.map((l) => l.slice(2, 3))).toEqual(['1', '2', '3', '4', '5', '6', '7', '8']);
  });

  it('shows infinite PSNR as ∞ and links every image under report/', () => {
    const e = sampleData();
    const r = e.table.rows[0];
    if (r) r.reference = { psnr: Infinity, ssim: 1 };
    expect(reportMarkdown(e)).toContain('| ∞ | 1.0000 | — |');
    const images = [...md.matchAll(/!\[[^\]]*\]\(report\/([^)]+\.png)\)/g)].map((m) => m[1]);
    expect(images).toContain('reference-triplanar.png');
    expect(images.length).toBeGreaterThanOrEqual(12);
  });

  it('keeps the GPU section npm run report:gpu spliced into the previous report, with its markers', () => {
    expect([GPU_START, GPU_END]).toEqual([START, END]);
    const gpu = `${START}\n## GPU figures (NVIDIA)\n\n| technique | ms |\n${END}\n`;
    const previous = spliceGpuSection(reportMarkdown(sampleData()), gpu) as string;
    const next = keepGpuSection(md, previous);
    expect(next.startsWith(md.trimEnd())).toBe(true);
    expect(next).toContain('## GPU figures (NVIDIA)');
    expect(spliceGpuSection(next, gpu)).toBe(next); // report:gpu finds its section in place
    expect(keepGpuSection(md, '# an older report without one\n')).toBe(md);
  });
});
