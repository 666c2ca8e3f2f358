import { describe, expect, it } from 'vitest';
import { count, dilate, edgeMask, mipLevelOf, quadMask } from '../e2e/images';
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
