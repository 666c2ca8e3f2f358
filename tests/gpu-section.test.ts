import { describe, expect, it } from 'vitest';
// @ts-expect-error: plain ES module of the GPU report script, no type declarations
import { END, START, annotateRepetition, cheapestBreaker, gpuSummary, gpuTargets, renderAttempts, renderGpuSection, spliceGpuSection } from '../scripts/gpu/gpu-section.mjs';
// @ts-expect-error: plain ES module of the GPU report script, no type declarations
import { variants } from '../scripts/gpu/variants.mjs';

const head = (w: number, h: number) => ({ renderer: 'GPU X', version: 'ES 3.2', width: w, height: h });
const row = (technique: string, ms: number[]) => ({ technique, ms, lumaStd: 10 });

describe('GPU report section', () => {
  const runs = [
    [head(1920, 1080), row('untextured', [2, 2.2, 1.8]), row('triplanar', [5, 5.1, 4.9]), row('biplanar', [4, 4.1, 3.9]), row('tiling-repeat', [3, 3, 3]), row('tiling-offset', [6, 6, 6]), row('tiling-voronoi', [9, 9, 9]), row('tiling-virtual', [4.5, 4.5, 4.5])],
    [head(3840, 2160), row('untextured', [8]), row('triplanar', [20]), row('biplanar', [21]), row('tiling-repeat', [12]), row('tiling-offset', [30]), row('tiling-voronoi', [40]), row('tiling-virtual', [35])],
  ];
  const s = gpuSummary(runs, 'info');
  it('summarises medians and ratios per size, smallest size first', () => {
    expect(s.sizes.map((x: { width: number }) => x.width)).toEqual([1920, 3840]);
    expect(s.sizes[0].rows.triplanar).toMatchObject({ medianMs: 5, minMs: 4.9, maxMs: 5.1, draws: 3 });
    expect(s.sizes[0].rows.biplanar.vsUntextured).toBeCloseTo(2, 6);
    expect(s.sizes[0].rows.biplanar.vsOneFetch).toBeCloseTo(4 / 3, 6);
  });
  it('gives verdicts from the numbers: mixed sizes are not a confirmation', () => {
    expect(s.claims[0].verdict).toMatch(/not distinguishable/);
    expect(s.claims[1].verdict).toMatch(/^contradicted on cost/); // virtual is not cheapest at 4K here
    const faster = gpuSummary([runs[0]]);
    expect(faster.claims[0].verdict).toMatch(/^confirmed/);
    expect(faster.claims[1].verdict).toMatch(/^confirmed on cost/);
  });
  it('renders and splices idempotently', () => {
    const md = renderGpuSection(s);
    expect(md).toContain('GPU X');
    expect(md).toContain('| biplanar | 4.00 (3.90–4.10) | 3 | 2.00× | 1.33× |');
    const once = spliceGpuSection('# R\n\ntext\n', md);
    const twice = spliceGpuSection(once, md);
    expect(twice).toBe(once);
    expect(once.split(START)).toHaveLength(2);
    expect(once.indexOf(END)).toBeGreaterThan(once.indexOf(START));
  });
});

describe('cost targets and options on the GPU', () => {
  const size = (rows: Record<string, number>) => [head(100, 100), ...Object.entries(rows).map(([t, v]) => row(t, [v]))];
  it('judges each target from the ratio at every size', () => {
    const s = gpuSummary([size({ 'tiling-offset': 2, 'tiling-hex': 2.3, 'tiling-histogram': 2.5, biplanar: 4, 'biplanar-adaptive': 4.1 })]);
    expect(s.targets.map((t: { verdict: string }) => t.verdict)).toEqual(['met', 'missed (1.250×)', 'met']);
    expect(s.targets[0].measurement).toBe('100x100: 2.300 vs 2.000 ms (1.150×)');
    expect(gpuTargets([])[0].verdict).toBe('not measured');
  });
  it('lists options beside their technique, not in the main table', () => {
    const md = renderGpuSection(gpuSummary([size({ untextured: 1, triplanar: 4, 'triplanar+normals=rnm': 6, 'ray-differentials': 2, 'ray-differentials+left=same+derivatives=cone': 3 })]));
    expect(md).toContain('| triplanar | normals=rnm | 6.00 | 1.50× |');
    expect(md).toContain('| ray-differentials | left=same, derivatives=cone | 3.00 | 1.50× |');
    expect(md).not.toContain('| triplanar+normals=rnm |');
  });
  it('prepares the options only for techniques that exist, named slug+param=value', () => {
    const v = variants(['triplanar', 'tiling-hex']);
    expect(v.map((x: { name: string }) => x.name)).toEqual(['triplanar+normals=naive', 'triplanar+normals=udn', 'triplanar+normals=whiteout', 'triplanar+normals=rnm', 'tiling-hex+blend=variance']);
    expect(v[3]).toEqual({ name: 'triplanar+normals=rnm', slug: 'triplanar', params: { normals: 'rnm' } });
  });
});

describe('attempts at a GPU machine', () => {
  const tries = ['13:22:00 try 1 nvidia-h100-x1: \'No device machine could be started right now\'', '13:26:00 try 2 | nvidia-h200: \'later\''];
  it('says what did not run and lists every try verbatim (pipes escaped)', () => {
    const md = renderAttempts(tries, { chromium: false, bandwidth: false }).join('\n');
    expect(md).toContain('**not run** (blocked: no GPU machine could be had): the headless-Chromium attempt and the bandwidth sweep');
    expect(md).toContain("- 13:22:00 try 1 nvidia-h100-x1: 'No device machine could be started right now'");
    expect(md).toContain('- 13:26:00 try 2 / nvidia-h200');
    expect(renderAttempts(tries, { chromium: true, bandwidth: true }).join('\n')).not.toContain('not run');
    expect(renderAttempts([], { chromium: false, bandwidth: false })).toEqual([]);
  });
  it('with a run on record lists the runs, counts the refusals and names only what did not run', () => {
    // a refusal whose line goes on to say that a later call ran is still a refusal
    const later = "19:00 try 4: 'no device machine could be started right now'; the call after it ran on an NVIDIA H200";
    const ok = [...tries, later, '2026-12-21 18:40:18 session 13 try 1: ran on an NVIDIA H100 80GB HBM3, wall 61 s'];
    const md = renderAttempts(ok, { chromium: false, bandwidth: true }).join('\n');
    expect(md).toContain('The figures above come from these runs (each line says what it measured); the other 3 tries were refused');
    expect(md).not.toContain('- 19:00 try 4');
    expect(md).toContain('- 2026-12-21 18:40:18 session 13 try 1: ran on an NVIDIA H100 80GB HBM3');
    expect(md).not.toContain('No device machine could be started');
    expect(md).toContain('Prepared but **not run**: the headless-Chromium attempt.');
    expect(md).not.toContain('blocked');
  });
  it('appears in the section only when there were tries', () => {
    const s = gpuSummary([[head(8, 8), row('untextured', [1])]]);
    expect(renderGpuSection(s)).not.toContain('Attempts at a GPU machine');
    expect(renderGpuSection({ ...s, deviceTries: tries })).toContain('### Attempts at a GPU machine');
  });
});

describe('GPU verdicts in the claims table', () => {
  it('annotates rows 3 and 8 of the claims table only, idempotently', async () => {
    // @ts-expect-error: plain ES module
    const { annotateClaims, gpuSummary: summarize } = await import('../scripts/gpu/gpu-section.mjs');
    const s = summarize([[{ renderer: 'GPU Y/PCIe', version: 'v', width: 8, height: 8 }, { technique: 'biplanar', ms: [1] }, { technique: 'triplanar', ms: [2] }]]);
    const report = "## 2. Other\n\n| 8 | not a claim |\n\n## 6. The seed's claims\n\n| 3 | c | m | **x** |\n| 8 | c | m | **y** |\n";
    const once = annotateClaims(report, s);
    expect(once).toContain('| 8 | not a claim |');
    expect(once).toMatch(/\| 3 \| c \| m \| \*\*x\*\* · on the GPU \(GPU Y\): \*\*confirmed on this GPU\*\*/);
    expect(annotateClaims(once, s)).toBe(once);
    // the bandwidth sweep's verdict joins row 3 only, and stays idempotent
    const withBw = annotateClaims(once, { ...s, bandwidth: { claim3: { verdict: 'never memory-limited: at most +3%' } } });
    expect(withBw).toMatch(/\| 3 \|.*\*\*confirmed on this GPU\*\*; with a texture far larger than L2: \*\*never memory-limited\*\* \(see the GPU section\) \|/);
    expect(withBw).not.toMatch(/\| 8 \|.*far larger/);
    expect(annotateClaims(withBw, { ...s, bandwidth: { claim3: { verdict: 'never memory-limited: x' } } })).toBe(withBw);
  });
});

describe('claim 8 with the cues of the repetition table', () => {
  const sizes = [
    { width: 1920, height: 1080, rows: { 'tiling-offset': { medianMs: 6 }, 'tiling-offset+blend=variance': { medianMs: 6.5 }, 'tiling-hex': { medianMs: 5.5 }, 'tiling-virtual': { medianMs: 5 }, 'tiling-voronoi': { medianMs: 12 } } },
    { width: 3840, height: 2160, rows: { 'tiling-offset': { medianMs: 24 }, 'tiling-offset+blend=variance': { medianMs: 24.5 }, 'tiling-hex': { medianMs: 21 }, 'tiling-virtual': { medianMs: 19 }, 'tiling-voronoi': { medianMs: 43 } } },
  ];
  it('orders the methods that break every cue by GPU time and names the cheapest, and what is cheaper outside them', () => {
    const c = cheapestBreaker(sizes, ['tiling-offset blend=linear', 'tiling-offset blend=variance', 'tiling-hex blend=linear']);
    expect(c.text).toBe('1920x1080: hex blend=linear 5.500 ms < offset blend=linear 6.000 ms < offset blend=variance 6.500 ms; 3840x2160: hex blend=linear 21.000 ms < offset blend=linear 24.000 ms < offset blend=variance 24.500 ms');
    expect(c.cheapest).toBe('tiling-hex blend=linear');
    expect(c.cheaperOutside).toEqual(['tiling-virtual']);
    expect(cheapestBreaker(sizes, [])).toBeNull();
    // a size where none of them was timed: no ranking "at every size" from the other alone
    expect(cheapestBreaker([sizes[0], { width: 3840, height: 2160, rows: {} }], ['tiling-hex blend=linear'])).toBeNull();
  });
  it('names no cheapest when the order differs between sizes', () => {
    const mixed = [sizes[0], { ...sizes[1]!, rows: { ...sizes[1]!.rows, 'tiling-offset': { medianMs: 20 } } }];
    expect(cheapestBreaker(mixed, ['tiling-offset blend=linear', 'tiling-hex blend=linear']).cheapest).toBeNull();
  });
});

describe('GPU cost in the repetition table', () => {
  const table = [
    '## 5. Repetition',
    '',
    '| texture | method | fetches (texture + table) | × repeat (SwiftShader) | phase | cues broken |',
    '| --- | --- | --- | --- | --- | --- |',
    '| stones | tiling-repeat | 1.00 + 0.00 | 1.00 | 1.000 | — |',
    '| stones | tiling-hex blend=variance | 4.00 + 0.00 | 2.51 | 0.005 | phase |',
    '| bricks | tiling-hex blend=linear | 3.00 + 0.00 | 2.33 | 0.004 | phase |',
    '',
    'after',
  ].join('\n');
  const summary = { renderer: 'GPU X/PCIe', sizes: [{ width: 1920, height: 1080, rows: { 'tiling-repeat': { medianMs: 4 }, 'tiling-hex+blend=variance': { medianMs: 6 }, 'tiling-hex': { medianMs: 5 } } }] };
  it('adds a column after the SwiftShader cost, stones rows only, and replaces it on a second run', () => {
    const once = annotateRepetition(table, summary);
    expect(once).toContain('| texture | method | fetches (texture + table) | × repeat (SwiftShader) | × repeat (GPU: GPU X, 1920×1080, orbit view, stones) | phase | cues broken |');
    expect(once).toContain('| --- | --- | --- | --- | --- | --- | --- |');
    expect(once).toContain('| stones | tiling-repeat | 1.00 + 0.00 | 1.00 | 1.00 | 1.000 | — |');
    expect(once).toContain('| stones | tiling-hex blend=variance | 4.00 + 0.00 | 2.51 | 1.50 | 0.005 | phase |');
    expect(once).toContain('| bricks | tiling-hex blend=linear | 3.00 + 0.00 | 2.33 | — | 0.004 | phase |');
    expect(once).toContain('\n\nafter');
    const faster = { ...summary, sizes: [{ ...summary.sizes[0]!, rows: { ...summary.sizes[0]!.rows, 'tiling-hex+blend=variance': { medianMs: 8 } } }] };
    expect(annotateRepetition(once, faster)).toBe(annotateRepetition(table, faster));
    expect(annotateRepetition(table, { renderer: 'x', sizes: [] })).toBe(table);
  });
});

