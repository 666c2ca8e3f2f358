// SSIM as Wang, Bovik, Sheikh and Simoncelli define it ("Image quality assessment: from error
// visibility to structural similarity", IEEE TIP 2004, section III-C): local statistics under an
// 11x11 circular-symmetric Gaussian window (sigma 1.5, normalised to sum 1), K1 = 0.01,
// K2 = 0.03, L = 255, on luma; the mean over every window that lies wholly inside the image (the
// paper's "valid" windows; no downsampling). Luma: Rec. 601, Y = 0.299 R + 0.587 G + 0.114 B, as
// the paper's own code reads colour images. Pure code: no DOM, no WebGL.

type Px = ArrayLike<number>;

export const SSIM_WINDOW = 11;
export const SSIM_SIGMA = 1.5;
const K1 = 0.01;
const K2 = 0.03;
const L = 255;

/** The 1-D Gaussian taps; the 2-D window is their outer product (separable, sums to 1). */
export function gaussianTaps(size = SSIM_WINDOW, sigma = SSIM_SIGMA): Float64Array {
  const r = (size - 1) / 2;
  const t = new Float64Array(size);
  let sum = 0;
  for (let i = 0; i < size; i++) sum += t[i] = Math.exp(-((i - r) ** 2) / (2 * sigma * sigma));
  for (let i = 0; i < size; i++) t[i] = (t[i] ?? 0) / sum;
  return t;
}

/** Rec. 601 luma of RGBA8 pixels, one value per pixel. */
export function luma601(rgba: Px, width: number, height: number): Float64Array {
  const y = new Float64Array(width * height);
  for (let i = 0; i < y.length; i++) y[i] = 0.299 * (rgba[4 * i] ?? 0) + 0.587 * (rgba[4 * i + 1] ?? 0) + 0.114 * (rgba[4 * i + 2] ?? 0);
  return y;
}

/** Gaussian-weighted sum over the valid windows: separable, rows then columns. */
function filterValid(img: Float64Array, width: number, height: number, taps: Float64Array): Float64Array {
  const k = taps.length;
  const mw = width - k + 1;
  const mh = height - k + 1;
  const rows = new Float64Array(mw * height);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < mw; x++) {
      let s = 0;
      for (let i = 0; i < k; i++) s += (taps[i] ?? 0) * (img[y * width + x + i] ?? 0);
      rows[y * mw + x] = s;
    }
  }
  const out = new Float64Array(mw * mh);
  for (let y = 0; y < mh; y++) {
    for (let x = 0; x < mw; x++) {
      let s = 0;
      for (let i = 0; i < k; i++) s += (taps[i] ?? 0) * (rows[(y + i) * mw + x] ?? 0);
      out[y * mw + x] = s;
    }
  }
  return out;
}

export interface SsimResult {
  /** Mean SSIM over the valid windows (NaN when the image is smaller than a window). */
  mssim: number;
  /** The SSIM of each valid window; entry (x, y) is the window centred on pixel (x + offset, y + offset). */
  map: Float64Array;
  mapWidth: number;
  mapHeight: number;
  offset: number;
}

/** SSIM of two RGBA8 images of the same size. */
export function ssimGaussian(a: Px, b: Px, width: number, height: number): SsimResult {
  if (a.length !== b.length || a.length !== width * height * 4) throw new Error('ssim: sizes differ');
  const taps = gaussianTaps();
  const offset = (SSIM_WINDOW - 1) / 2;
  const mw = width - SSIM_WINDOW + 1;
  const mh = height - SSIM_WINDOW + 1;
  if (mw <= 0 || mh <= 0) return { mssim: NaN, map: new Float64Array(0), mapWidth: 0, mapHeight: 0, offset };
  const x = luma601(a, width, height);
  const y = luma601(b, width, height);
  const xx = x.map((v) => v * v);
  const yy = y.map((v) => v * v);
  const xy = x.map((v, i) => v * (y[i] ?? 0));
  const [mx, my, sxx, syy, sxy] = [x, y, xx, yy, xy].map((m) => filterValid(m, width, height, taps)) as [Float64Array, Float64Array, Float64Array, Float64Array, Float64Array];
  const c1 = (K1 * L) ** 2;
  const c2 = (K2 * L) ** 2;
  const map = new Float64Array(mw * mh);
  let sum = 0;
  for (let i = 0; i < map.length; i++) {
    const ux = mx[i] ?? 0;
    const uy = my[i] ?? 0;
    const vx = (sxx[i] ?? 0) - ux * ux;
    const vy = (syy[i] ?? 0) - uy * uy;
    const cov = (sxy[i] ?? 0) - ux * uy;
    sum += map[i] = ((2 * ux * uy + c1) * (2 * cov + c2)) / ((ux * ux + uy * uy + c1) * (vx + vy + c2));
  }
  return { mssim: sum / map.length, map, mapWidth: mw, mapHeight: mh, offset };
}
