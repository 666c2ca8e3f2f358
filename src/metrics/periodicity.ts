// How strongly an image repeats with a known period: the tiling metric behind lab.periodicity().
// Pure code: no DOM, no WebGL.
//
// The measure is the normalised autocorrelation of the luminance Y at a lag of exactly one tile
// period L, along x and along y: the Pearson correlation between the image and its copy shifted by
// L pixels, over the region where the two overlap,
//
//   r(L) = Σ (Y(p) - ma)(Y(p + L) - mb) / sqrt(Σ (Y(p) - ma)² · Σ (Y(p + L) - mb)²)
//
// with ma, mb the means of the two overlapping windows. 1.0 = every tile identical to its
// neighbour (plain repeat), about 0 = a tile says nothing about the next one (no visible
// repetition), negative = anti-correlated. Using the windows' own means and energies (not the
// whole image's) keeps r within [-1, 1] and unaffected by a brightness drift across the image.
// The result is the mean of r along x and r along y; both are returned too.
//
// In the lab's top view (orthographic, dist world units tall, scale tiles per world unit) one tile
// period is L = height / (dist * scale) pixels: tilePeriodPx(). A fractional L is handled by
// linear interpolation between the pixels floor(L) and floor(L) + 1 away, so any dist and scale
// work; a size where L is a whole number avoids the interpolation's slight smoothing.

export interface Periodicity {
  /** Mean of x and y: 1 = identical tiles, ~0 = no visible repetition. */
  value: number;
  x: number;
  y: number;
  /** The lag used, in pixels (one tile period). */
  lag: number;
}

/** One tile period in pixels in the top view: pixels per world unit over tiles per world unit. */
export function tilePeriodPx(heightPx: number, dist: number, scale: number): number {
  return heightPx / (dist * scale);
}

/** Rec. 709 luminance of RGBA bytes, one value per pixel. */
export function luminance(rgba: ArrayLike<number>, width: number, height: number): Float64Array {
  const y = new Float64Array(width * height);
  for (let i = 0; i < y.length; i++) {
    y[i] = 0.2126 * (rgba[4 * i] ?? 0) + 0.7152 * (rgba[4 * i + 1] ?? 0) + 0.0722 * (rgba[4 * i + 2] ?? 0);
  }
  return y;
}

/**
 * Pearson correlation of `lum` with itself shifted by `lag` pixels along one axis (dx, dy) =
 * (1, 0) or (0, 1). NaN when the lag leaves no overlap or either window is flat.
 */
export function shiftedCorrelation(lum: ArrayLike<number>, width: number, height: number, lag: number, dx: 0 | 1, dy: 0 | 1): number {
  const l0 = Math.floor(lag);
  const t = lag - l0; // interpolation weight of the pixel l0 + 1 away
  const reach = t > 0 ? l0 + 1 : l0;
  const w = width - dx * reach;
  const h = height - dy * reach;
  if (lag < 0 || w <= 0 || h <= 0) return NaN;
  const at = (x: number, y: number): number => lum[y * width + x] ?? 0;
  let n = 0;
  let sa = 0;
  let sb = 0;
  let saa = 0;
  let sbb = 0;
  let sab = 0;
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      const a = at(x, y);
      const b0 = at(x + dx * l0, y + dy * l0);
      const b = t > 0 ? b0 + t * (at(x + dx * (l0 + 1), y + dy * (l0 + 1)) - b0) : b0;
      n++;
      sa += a;
      sb += b;
      saa += a * a;
      sbb += b * b;
      sab += a * b;
    }
  }
  const cov = sab - (sa * sb) / n;
  const va = saa - (sa * sa) / n;
  const vb = sbb - (sb * sb) / n;
  const den = Math.sqrt(va * vb);
  return den > 1e-9 * n ? cov / den : NaN;
}

/** The periodicity of a luminance image at a lag of one tile period (pixels, may be fractional). */
export function periodicity(lum: ArrayLike<number>, width: number, height: number, lag: number): Periodicity {
  const x = shiftedCorrelation(lum, width, height, lag, 1, 0);
  const y = shiftedCorrelation(lum, width, height, lag, 0, 1);
  return { value: (x + y) / 2, x, y, lag };
}
