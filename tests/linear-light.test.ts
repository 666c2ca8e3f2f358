// The reference's linear-light copy of a colour texture: decode, box-filtered mips, the alpha mark.
import { describe, expect, it } from 'vitest';
import { ALPHA_MARK, DISPLAY_GAMMA, linearLightMips } from '../src/linear-light';
import { mipLevelCount, mipLevelSize } from '../src/mip-levels';

/** An RGBA8 image from a function of the texel. */
function image(w: number, h: number, f: (x: number, y: number) => [number, number, number, number]): Uint8Array {
  const px = new Uint8Array(w * h * 4);
  for (let y = 0; y < h; y++) for (let x = 0; x < w; x++) px.set(f(x, y), (y * w + x) * 4);
  return px;
}

describe('linearLightMips', () => {
  it('decodes level 0 with the shading\'s pow 2.2 and marks alpha', () => {
    const [l0] = linearLightMips(image(2, 1, (x) => (x === 0 ? [0, 128, 255, 255] : [64, 10, 200, 0])), 2, 1);
    expect(l0?.width).toBe(2);
    const d = [...(l0?.data ?? [])];
    expect(d[0]).toBe(0);
    expect(d[1]).toBeCloseTo((128 / 255) ** DISPLAY_GAMMA, 6);
    expect(d[2]).toBeCloseTo(1, 6);
    expect(d[3]).toBeCloseTo(1 + ALPHA_MARK, 6);
    expect(d[4]).toBeCloseTo((64 / 255) ** 2.2, 6);
    expect(d[7]).toBeCloseTo(ALPHA_MARK, 6);
  });

  it('averages each level in linear light: a black and white checker\'s 1x1 level is 0.5 in light, 186 encoded, not 128', () => {
    const levels = linearLightMips(image(4, 4, (x, y) => ((x + y) % 2 ? [255, 255, 255, 255] : [0, 0, 0, 255])), 4, 4);
    expect(levels.map((l) => [l.width, l.height])).toEqual([[4, 4], [2, 2], [1, 1]]);
    const top = levels[2]?.data ?? new Float32Array(4);
    expect(top[0]).toBeCloseTo(0.5, 6);
    expect(Math.round(255 * (top[0] ?? 0) ** (1 / DISPLAY_GAMMA))).toBe(186);
    expect(top[3]).toBeCloseTo(1 + ALPHA_MARK, 6);
  });

  it('a full chain for any size, as the GPU counts it; odd sizes averaged by area, every texel kept', () => {
    for (const [w, h] of [[5, 3], [1, 7], [640, 360]] as const) {
      const levels = linearLightMips(image(w, h, (x, y) => [x % 256, y % 256, 7, 255]), w, h);
      expect(levels.length, `${w}x${h}`).toBe(mipLevelCount(w, h));
      levels.forEach((l, i) => expect([l.width, l.height]).toEqual(mipLevelSize(w, h, i)));
      for (const l of levels) expect(l.data.every((v) => Number.isFinite(v) && v >= 0 && v <= 1 + ALPHA_MARK)).toBe(true);
    }
    // an odd size keeps every texel: a 3x1 row's 1x1 level is its mean, not its first two texels'
    const row = linearLightMips(image(3, 1, (x) => (x === 2 ? [255, 255, 255, 255] : [0, 0, 0, 255])), 3, 1);
    expect(row[1]?.data[0]).toBeCloseTo(1 / 3, 6);
    const sq = linearLightMips(image(3, 3, (x, y) => (x === 2 && y === 2 ? [255, 255, 255, 255] : [0, 0, 0, 255])), 3, 3);
    expect(sq[1]?.data[0]).toBeCloseTo(1 / 9, 6);
    // a flat image stays flat on every level
    const flat = linearLightMips(image(5, 3, () => [100, 100, 100, 255]), 5, 3);
    for (const l of flat) for (let i = 0; i < l.data.length; i += 4) expect(l.data[i]).toBeCloseTo((100 / 255) ** 2.2, 6);
  });
});
