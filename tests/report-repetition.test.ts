// The repetition section's markdown: targets judged from the rows, and the lines that explain the
// missed ones from the page's own extra measurements (absent from older data).
import { describe, expect, it } from 'vitest';
import { breakingAllCues, claim8Again, repetitionSection } from '../src/report/markdown-repetition';
import type { RepetitionData, RepetitionRow } from '../src/report/repetition-types';

const row = (technique: string, blend: string | undefined, o: Partial<RepetitionRow>): RepetitionRow => ({
  texture: 'bricks', technique, blend, phase: 0, grid: 0, features: 0, featuresChance: 0.6, contrast: 1, w1: 1, fetches: 3, table: 0, ms: 2, vsRepeat: 2, ...o,
});

/** The same row on the stones texture. */
const stones = (r: RepetitionRow): RepetitionRow => ({ ...r, texture: 'stones' });

const data: RepetitionData = {
  lagPx: 60,
  rows: [
    row('tiling-repeat', undefined, { phase: 1, grid: 0.98, features: 1, w1: 0, vsRepeat: 1 }),
    row('tiling-hex', 'linear', { contrast: 0.924, w1: 1.69 }),
    row('tiling-hex', 'variance', { contrast: 0.981, w1: 0.65 }),
    row('tiling-histogram', undefined, { contrast: 0.974, w1: 2.03, table: 3 }),
  ],
};

describe('repetition section', () => {
  it('judges the targets from the rows', () => {
    const md = repetitionSection(data).join('\n');
    expect(md).toContain('- bricks: **missed**: tiling-hex keeps contrast >= 0.95 (0.924)');
    expect(md).toContain('- bricks: **missed**: tiling-histogram has the smallest histogram distance of the blending methods (2.03 levels; smallest: tiling-hex blend=variance 0.65)');
    expect(md).toContain('- bricks: met: tiling-histogram keeps contrast >= 0.97 (0.974)');
    expect(md).not.toContain('Why the histogram');
  });
  it('explains the misses with the measured variation = 0, magnified and gain figures', () => {
    const why = [{ texture: 'bricks', histogramAt0: { contrast: 0.97, w1: 1.81 }, histogramMagnified: { contrast: 1.007, w1: 0.54 }, hexGain: { gain: 0.8, contrast: 0.966, w1: 0.84 } }];
    const md = repetitionSection({ ...data, why }).join('\n');
    expect(md).toContain('At variation = 0 (three identical copies: only the tables act) it already has contrast bricks 0.970 and W1 bricks 1.81');
    expect(md).toContain('magnified (distance 1.5, level 0) bricks 1.007 / W1 0.54');
    expect(md).toContain("at its default contrast gain (0.7, the default of Mikkelsen's demo for colour) is bricks 0.924; with gain 0.8 it is bricks 0.966 (W1 bricks 0.84)");
    expect(md).not.toContain('without the gain');
  });
  it('gives tiling-hex without the gain where it was measured', () => {
    const why = [{ texture: 'bricks', histogramAt0: { contrast: 0.97, w1: 1.81 }, histogramMagnified: { contrast: 1.007, w1: 0.54 }, hexGain: { gain: 0.8, contrast: 0.954, w1: 1.09 }, hexNoGain: { gain: 0.5, contrast: 0.924, w1: 1.69 } }];
    const md = repetitionSection({ ...data, why }).join('\n');
    expect(md).toContain("without the gain (0.5: the weights as Mikkelsen's w^k times luminance alone) bricks 0.924 (W1 1.69); with gain 0.8 it is bricks 0.954");
  });
});

describe('claim 8 judged again', () => {
  it('ranks by the ratio to the repeat of the same interleaved measurement, not by milliseconds of different ones', () => {
    const d: RepetitionData = {
      lagPx: 60,
      rows: [
        stones(row('tiling-repeat', undefined, { phase: 1, grid: 0.98, features: 1, w1: 0, vsRepeat: 1 })),
        // the variance blend's measurement ran in a quieter minute: fewer milliseconds, a larger ratio
        stones(row('tiling-virtual', 'linear', { ms: 99.6, vsRepeat: 1.65, contrast: 0.968 })),
        stones(row('tiling-virtual', 'variance', { ms: 95.1, vsRepeat: 1.73, contrast: 1.032 })),
        stones(row('tiling-hex', 'linear', { ms: 90, vsRepeat: 2.5, contrast: 0.95 })),
      ],
    };
    const r = claim8Again(d);
    expect(r.best).toMatchObject({ technique: 'tiling-virtual', blend: 'linear' });
    expect(r.text).toContain('best = the cheapest that passes: **tiling-virtual blend=linear** (1.65x the repeat)');
    expect(r.text).toContain('Verdict: confirmed');
  });
});

describe('the methods that break every cue on every texture', () => {
  it('keeps a method only where it breaks all three on each texture, labelled as the table labels it', () => {
    const both: RepetitionData = {
      lagPx: 60,
      rows: [
        ...data.rows,
        ...data.rows.map(stones).map((r) => (r.technique === 'tiling-hex' && r.blend === 'variance' ? { ...r, phase: 0.9 } : r)),
      ],
    };
    expect(breakingAllCues(data)).toEqual(['tiling-hex blend=linear', 'tiling-hex blend=variance', 'tiling-histogram']);
    // hex with the variance blend keeps the phase cue on stones: out
    expect(breakingAllCues(both)).toEqual(['tiling-hex blend=linear', 'tiling-histogram']);
  });
});

