import { describe, expect, it } from 'vitest';
import { count, dilate, edgeMask, mipLevelOf, pairContrast, quadMask } from '../e2e/images';
import { MIP_COLORS } from '../src/mip-levels';

describe('masks', () => {
  it('quadMask marks whole 2x2 quads whose keys differ, aligned to even coordinates', () => {
    // 4x2: a key change between x=1 and x=2 is a quad boundary (no mark), x=2/3 inside one
    expect([...quadMask([0, 0, 1, 1, 0, 0, 1, 1], 4, 2)]).toEqual([0, 0, 0, 0, 0, 0, 0, 0]);
    expect([...quadMask([0, 0, 1, 2, 0, 0, 1, 1], 4, 2)]).toEqual([0, 0, 1, 1, 0, 0, 1, 1]);
  });
  it('edgeMask marks both sides of an edge, dilate grows it', () => {
    const e = edgeMask([0, 0, 0, 1, 1, 1], 6, 1);
    expect([...e]).toEqual([0, 0, 1, 1, 0, 0]);
    expect(count(dilate(e, 6, 1, 1))).toBe(4);
  });
});

describe('pairContrast', () => {
  const grey = (values: number[]) => ({ width: values.length, height: 1, data: values.flatMap((v) => [v, v, v, 255]) });
  it('separates the jump across a key edge from the contrast inside the regions', () => {
    // a ramp of 2 per pixel with a jump of 40 where the key changes (between x=2 and x=3)
    const img = grey([0, 2, 4, 44, 46, 48]);
    const key = [0, 0, 0, 1, 1, 1];
    expect(pairContrast(img, key, new Uint8Array(6).fill(1))).toEqual({ across: 40, within: 2, pairs: 1 });
  });
  it('counts only pairs whose both pixels are in the region', () => {
    const img = grey([0, 2, 4, 44, 46, 48]);
    const r = pairContrast(img, [0, 0, 0, 1, 1, 1], Uint8Array.from([1, 1, 1, 0, 1, 1]));
    expect(r).toEqual({ across: 0, within: 2, pairs: 0 });
  });
});

describe('mipLevelOf', () => {
  it('inverts the palette, including trilinear blends of neighbouring levels', () => {
    MIP_COLORS.forEach((c, l) => expect(mipLevelOf(c[0], c[1], c[2])).toBeCloseTo(l, 5));
    const [a, b] = [MIP_COLORS[2]!, MIP_COLORS[3]!];
    const mix = a.map((v, i) => v + 0.25 * (b[i]! - v)) as [number, number, number];
    expect(mipLevelOf(...mix)).toBeCloseTo(2.25, 2);
  });
  it('rejects colours that are not on the palette', () => {
    expect(mipLevelOf(0, 255, 0, 24)).toBeNaN();
  });
});
