import { describe, expect, it } from 'vitest';
import { contrastRadius, downsample2, featureRecurrence, gridCue, localContrast, nearLattice } from '../src/report/cues';

/** A deterministic pseudo-random value in [0, 255) per integer pair. */
const noise = (x: number, y: number): number => {
  let h = (Math.imul(x, 374761393) + Math.imul(y, 668265263)) | 0;
  h = Math.imul(h ^ (h >>> 13), 1274126177);
  return (((h ^ (h >>> 16)) >>> 0) / 4294967296) * 255;
};
/** Slightly smoothed noise (a 2x2 box): features about two pixels wide, like a minified texture. */
const blobs = (x: number, y: number, seed = 0): number => {
  let s = 0;
  for (let dy = 0; dy <= 1; dy++) for (let dx = 0; dx <= 1; dx++) s += noise(x + dx + seed, y + dy);
  return s / 4;
};
const image = (w: number, h: number, f: (x: number, y: number) => number): Float64Array => {
  const out = new Float64Array(w * h);
  for (let y = 0; y < h; y++) for (let x = 0; x < w; x++) out[y * w + x] = f(x, y);
  return out;
};

const W = 120;
const H = 60;
const L = 20;
const opts = { patch: 8, cols: 6, rows: 3, threshold: 0.9 };

describe('tiling cues', () => {
  it('local contrast is 0 on a flat image and the window std elsewhere', () => {
    expect(Math.max(...localContrast(image(10, 10, () => 7), 10, 10, 1))).toBeCloseTo(0, 10);
    const c = localContrast(image(3, 1, (x) => (x === 1 ? 10 : 0)), 3, 1, 1);
    expect(c[1]).toBeCloseTo(Math.sqrt(100 / 3 - (10 / 3) ** 2), 10);
    expect(contrastRadius(60)).toBe(6);
    expect(contrastRadius(5)).toBe(1);
  });

  it('a plain repeat has every cue: grid 1, every feature recurs; off the lattice only chance matches', () => {
    const rep = image(W, H, (x, y) => blobs(x % L, y % L));
    expect(gridCue(rep, W, H, L)).toBeGreaterThan(0.9);
    expect(featureRecurrence(rep, W, H, opts)).toBe(1);
    expect(featureRecurrence(rep, W, H, { ...opts, skip: nearLattice(L, opts.patch) })).toBeLessThan(0.2);
  });

  it('fresh content per tile breaks grid and features', () => {
    const fresh = image(W, H, (x, y) => blobs(x, y, 7919));
    expect(Math.abs(gridCue(fresh, W, H, L))).toBeLessThan(0.3);
    expect(featureRecurrence(fresh, W, H, opts)).toBeLessThan(0.2);
  });

  it('finds a feature again when it reappears mirrored at an arbitrary offset', () => {
    // left half fresh content, right half the left half mirrored in x: every left patch recurs
    const img = image(W, H, (x, y) => (x < W / 2 ? blobs(x, y, 3) : blobs(W - 1 - x, y, 3)));
    expect(featureRecurrence(img, W, H, { ...opts, cols: 4 })).toBeGreaterThan(0.9);
  });

  it('a contrast dip on the tile borders is a grid cue even with fresh content in every tile', () => {
    const dip = (v: number): number => Math.min(v % L, L - (v % L)) / (L / 2); // 0 on the border, 1 mid-tile
    const img = image(W, H, (x, y) => 128 + (blobs(x, y, 11) - 128) * (0.1 + 0.9 * Math.min(dip(x), dip(y))));
    expect(gridCue(img, W, H, L)).toBeGreaterThan(0.5);
  });

  it('downsample2 averages 2x2 blocks; nearLattice skips offsets near (m L, n L)', () => {
    const d = downsample2(Float64Array.from([1, 3, 5, 7, 1, 3, 5, 7]), 4, 2);
    expect(d).toMatchObject({ width: 2, height: 1 });
    expect(Array.from(d.lum)).toEqual([2, 6]);
    const near = nearLattice(20, 2);
    expect(near(20, 0)).toBe(true);
    expect(near(41, -19)).toBe(true);
    expect(near(10, 0)).toBe(false);
  });
});
