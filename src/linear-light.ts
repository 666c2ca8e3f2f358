// The ground truth's texture in linear light: a colour texture's texels decoded the way the shading
// decodes albedo (pow(c, DISPLAY_GAMMA), shaders/lib/scene/light.glsl), with every mip level a box
// average of the one above in linear light. The reference filters this copy, so its filter averages
// the light the texels reflect, as a supersampled render of the finest level does, and re-encodes the
// result for the technique's code (shaders/lib/sample/fetch.glsl). Alpha is stored + ALPHA_MARK: a
// filtered alpha of at least 1.5 says the sampler holds such a copy (a data texture's alpha is <= 1).
// Pure logic.

/** The decode of display-encoded albedo in the scene's shading. */
export const DISPLAY_GAMMA = 2.2;

/** Added to the stored alpha of a linear-light copy: its mark. */
export const ALPHA_MARK = 2;

export interface FloatLevel {
  width: number;
  height: number;
  /** RGBA, rows in upload order. */
  data: Float32Array;
}

/** Level 0 decoded to linear light, then every coarser level as 2x2 box averages (odd sizes clamp at the edge). */
export function linearLightMips(rgba8: Uint8Array, width: number, height: number): FloatLevel[] {
  const decode = new Float32Array(256);
  for (let i = 0; i < 256; i++) decode[i] = (i / 255) ** DISPLAY_GAMMA;
  const base = new Float32Array(width * height * 4);
  for (let i = 0; i < base.length; i += 4) {
    base[i] = decode[rgba8[i] ?? 0] ?? 0;
    base[i + 1] = decode[rgba8[i + 1] ?? 0] ?? 0;
    base[i + 2] = decode[rgba8[i + 2] ?? 0] ?? 0;
    base[i + 3] = (rgba8[i + 3] ?? 0) / 255 + ALPHA_MARK;
  }
  const levels: FloatLevel[] = [{ width, height, data: base }];
  for (let prev = levels[0]; prev && (prev.width > 1 || prev.height > 1); prev = levels[levels.length - 1]) {
    const w = Math.max(1, prev.width >> 1), h = Math.max(1, prev.height >> 1);
    const data = new Float32Array(w * h * 4);
    const at = (x: number, y: number, c: number): number =>
      prev.data[(Math.min(y, prev.height - 1) * prev.width + Math.min(x, prev.width - 1)) * 4 + c] ?? 0;
    for (let y = 0; y < h; y++)
      for (let x = 0; x < w; x++)
        for (let c = 0; c < 4; c++)
          data[(y * w + x) * 4 + c] = 0.25 * (at(2 * x, 2 * y, c) + at(2 * x + 1, 2 * y, c) + at(2 * x, 2 * y + 1, c) + at(2 * x + 1, 2 * y + 1, c));
    levels.push({ width: w, height: h, data });
  }
  return levels;
}
