// The A/B labels inside their row of the overlay column: each on its side of the divider, inside the
// picture and inside the row, never over each other, whatever the split and the canvas's placement.
import { describe, expect, it } from 'vitest';
import { MIN_LABEL, labelSpans } from '../src/gui/ab-label-spans';

describe('labelSpans', () => {
  it('letterboxed canvas: A from the picture edge to the divider, B from the divider to the far edge', () => {
    // row 8..1122 in a 1130 px column; canvas 1070 px centred (30 px bars)
    const s = labelSpans({ rowLeft: 8, rowWidth: 1114, canvasLeft: 30, canvasWidth: 1070, split: 0.5 });
    expect(s.a).toEqual({ left: 30, width: 535 - 16 });
    expect(s.b).toEqual({ left: 22 + 535 + 8, width: 1070 / 2 - 16 });
  });

  it('canvas at the corner (size=WxH), narrower than the row: B stops at the picture', () => {
    const s = labelSpans({ rowLeft: 8, rowWidth: 784, canvasLeft: 0, canvasWidth: 480, split: 0.4 });
    expect(s.a?.left).toBe(0);
    expect((s.b?.left ?? 0) + (s.b?.width ?? 0)).toBe(480 - 8 - 8);
  });

  it('a side too narrow to name gets no label; split 1 (the diff view) gives A the whole picture', () => {
    expect(labelSpans({ rowLeft: 0, rowWidth: 500, canvasLeft: 0, canvasWidth: 500, split: 0 }).a).toBeUndefined();
    const all = labelSpans({ rowLeft: 0, rowWidth: 500, canvasLeft: 0, canvasWidth: 500, split: 1 });
    expect(all.b).toBeUndefined();
    expect(all.a).toEqual({ left: 8, width: 484 });
  });

  it('for any placement and split the labels stay in the row, apart, each on its side of the divider', () => {
    let seed = 7;
    const rnd = (): number => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);
    for (let n = 0; n < 2000; n++) {
      const rowWidth = 40 + rnd() * 1800;
      const rowLeft = rnd() * 40;
      const canvasWidth = 20 + rnd() * 1900;
      const canvasLeft = rowLeft - 60 + rnd() * 120;
      const split = rnd() * 1.2 - 0.1;
      const { a, b } = labelSpans({ rowLeft, rowWidth, canvasLeft, canvasWidth, split });
      const divider = canvasLeft - rowLeft + Math.min(1, Math.max(0, split)) * canvasWidth;
      for (const s of [a, b]) {
        if (!s) continue;
        expect(s.left).toBeGreaterThanOrEqual(0);
        expect(s.left + s.width).toBeLessThanOrEqual(rowWidth + 1e-9);
        expect(s.width).toBeGreaterThanOrEqual(MIN_LABEL);
      }
      if (a) expect(a.left + a.width).toBeLessThanOrEqual(divider);
      if (b) expect(b.left).toBeGreaterThanOrEqual(divider);
    }
  });
});
