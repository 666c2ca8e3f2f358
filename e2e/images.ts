// Pure image measurements for the e2e specs (RGBA8, rows bottom-up as GL reads them): masks built
// from probe images, per-pixel differences, and the inverse of the mip-level palette. No browser,
// no DOM: unit-tested in tests/images.test.ts.
import { MIP_COLORS } from '../src/mip-levels';

export interface Rgba {
  width: number;
  height: number;
  data: ArrayLike<number>;
}

export type Mask = Uint8Array;

/** Channel `c` of every pixel. */
export function channel(img: Rgba, c: number): Uint8Array {
  const out = new Uint8Array(img.width * img.height);
  for (let i = 0; i < out.length; i++) out[i] = img.data[i * 4 + c] ?? 0;
  return out;
}

/**
 * 1 on every pixel of a 2x2 quad (aligned to even coordinates, as the GPU shades them) whose four
 * pixels do not all have the same key: where screen-space derivatives mix two different things.
 */
export function quadMask(key: ArrayLike<number>, width: number, height: number): Mask {
  const m = new Uint8Array(width * height);
  for (let y = 0; y + 1 < height; y += 2) {
    for (let x = 0; x + 1 < width; x += 2) {
      const i = y * width + x;
      const q = [i, i + 1, i + width, i + width + 1];
      const k0 = key[i];
      if (q.some((j) => key[j] !== k0)) for (const j of q) m[j] = 1;
    }
  }
  return m;
}

/** 1 where any of the 8 neighbours has a different key (both sides of every edge). */
export function edgeMask(key: ArrayLike<number>, width: number, height: number): Mask {
  const m = new Uint8Array(width * height);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const k0 = key[y * width + x];
      for (let dy = -1; dy <= 1 && !m[y * width + x]; dy++) {
        for (let dx = -1; dx <= 1; dx++) {
          const u = x + dx;
          const v = y + dy;
          if (u < 0 || v < 0 || u >= width || v >= height) continue;
          if (key[v * width + u] !== k0) {
            m[y * width + x] = 1;
            break;
          }
        }
      }
    }
  }
  return m;
}

/** Grow a mask by `r` pixels (square neighbourhood). */
export function dilate(mask: Mask, width: number, height: number, r: number): Mask {
  const m = new Uint8Array(mask.length);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      if (!mask[y * width + x]) continue;
      for (let v = Math.max(0, y - r); v <= Math.min(height - 1, y + r); v++) {
        for (let u = Math.max(0, x - r); u <= Math.min(width - 1, x + r); u++) m[v * width + u] = 1;
      }
    }
  }
  return m;
}

export const and = (a: Mask, b: Mask): Mask => a.map((v, i) => (v && b[i] ? 1 : 0));
export const not = (a: Mask): Mask => a.map((v) => (v ? 0 : 1));
export const count = (a: Mask): number => a.reduce((s, v) => s + (v ? 1 : 0), 0);
export const maskOf = (values: ArrayLike<number>, test: (v: number) => boolean): Mask =>
  Uint8Array.from({ length: values.length }, (_, i) => (test(values[i] ?? 0) ? 1 : 0));

/** Largest per-channel (rgb) difference of pixel i between two images. */
export function pixelDiff(a: Rgba, b: Rgba, i: number): number {
  let d = 0;
  for (let c = 0; c < 3; c++) d = Math.max(d, Math.abs((a.data[i * 4 + c] ?? 0) - (b.data[i * 4 + c] ?? 0)));
  return d;
}

/** 1 where the two images differ by more than `threshold` in some channel. */
export function diffMask(a: Rgba, b: Rgba, threshold: number): Mask {
  const m = new Uint8Array(a.width * a.height);
  for (let i = 0; i < m.length; i++) m[i] = pixelDiff(a, b, i) > threshold ? 1 : 0;
  return m;
}

/**
 * The mip level a colour of the mip-debug texture stands for, fractional where trilinear filtering
 * blended two neighbouring levels: the nearest point on the palette's polyline. NaN when the colour
 * is further than `tolerance` from it (not a mip colour, e.g. two planes at different levels).
 */
export function mipLevelOf(r: number, g: number, b: number, tolerance = 24): number {
  let best = Infinity;
  let level = NaN;
  for (let l = 0; l + 1 < MIP_COLORS.length; l++) {
    const p = MIP_COLORS[l] as readonly number[];
    const q = MIP_COLORS[l + 1] as readonly number[];
    const d = [0, 1, 2].map((c) => (q[c] ?? 0) - (p[c] ?? 0));
    const v = [r - (p[0] ?? 0), g - (p[1] ?? 0), b - (p[2] ?? 0)];
    const dd = d.reduce((s, x) => s + x * x, 0);
    const f = dd > 0 ? Math.min(1, Math.max(0, (v[0]! * d[0]! + v[1]! * d[1]! + v[2]! * d[2]!) / dd)) : 0;
    const e = Math.hypot(v[0]! - f * d[0]!, v[1]! - f * d[1]!, v[2]! - f * d[2]!);
    if (e < best) {
      best = e;
      level = l + f;
    }
  }
  return best <= tolerance ? level : NaN;
}

/** Mip level of every pixel of a view=mip image (NaN where it is not a mip colour). */
export function mipLevels(img: Rgba): Float32Array {
  const out = new Float32Array(img.width * img.height);
  for (let i = 0; i < out.length; i++) out[i] = mipLevelOf(img.data[i * 4] ?? 0, img.data[i * 4 + 1] ?? 0, img.data[i * 4 + 2] ?? 0);
  return out;
}

/** Pixels where two view=mip images disagree on the level by more than `tol` levels (a colour jump where a level can't be read). */
export function levelMismatch(a: Rgba, b: Rgba, tol: number): Mask {
  const la = mipLevels(a);
  const lb = mipLevels(b);
  return Uint8Array.from(la, (x, i) => {
    const y = lb[i] ?? NaN;
    if (Number.isNaN(x) || Number.isNaN(y)) return pixelDiff(a, b, i) > 64 ? 1 : 0;
    return Math.abs(x - y) > tol ? 1 : 0;
  });
}

export interface PairContrast {
  /** Mean largest-channel difference over neighbour pairs whose keys differ (across a key edge). */
  across: number;
  /** The same over neighbour pairs with equal keys (the image's own texture contrast). */
  within: number;
  /** How many pairs went into `across`. */
  pairs: number;
}

/**
 * How much the image jumps across the edges of `key` compared with its ordinary pixel-to-pixel
 * contrast, over the horizontal and vertical neighbour pairs whose both pixels are in `region`.
 * A content seam along the key's edges gives across >> within; a seamless blend, across ~ within.
 */
export function pairContrast(img: Rgba, key: ArrayLike<number>, region: Mask): PairContrast {
  const { width, height } = img;
  let sa = 0;
  let na = 0;
  let sw = 0;
  let nw = 0;
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const i = y * width + x;
      if (!region[i]) continue;
      for (const j of [x + 1 < width ? i + 1 : -1, y + 1 < height ? i + width : -1]) {
        if (j < 0 || !region[j]) continue;
        const d = Math.max(...[0, 1, 2].map((c) => Math.abs((img.data[i * 4 + c] ?? 0) - (img.data[j * 4 + c] ?? 0))));
        if (key[i] !== key[j]) {
          sa += d;
          na++;
        } else {
          sw += d;
          nw++;
        }
      }
    }
  }
  return { across: na > 0 ? sa / na : 0, within: nw > 0 ? sw / nw : 0, pairs: na };
}
