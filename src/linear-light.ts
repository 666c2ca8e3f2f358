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

/**
 * One axis of a level halved by area: destination texel i averages the source span
 * [i * n / m, (i + 1) * n / m), whole texels weighted 1 and the span's ends by their overlap, so an
 * odd size keeps every texel (a box filter over the area, as a 2x2 average is for even sizes).
 */
function halveAxis(src: Float32Array, n: number, m: number, count: number, stride: number, step: number, out: Float32Array, outStride: number, outStep: number): void {
  const span = n / m;
  for (let line = 0; line < count; line++) {
    for (let i = 0; i < m; i++) {
      const a = i * span, b = (i + 1) * span;
      for (let c = 0; c < 4; c++) {
        let sum = 0;
        for (let j = Math.floor(a); j < Math.min(n, Math.ceil(b)); j++) sum += (Math.min(b, j + 1) - Math.max(a, j)) * (src[line * stride + j * step + c] ?? 0);
        out[line * outStride + i * outStep + c] = sum / span;
      }
    }
  }
}

/** Level 0 decoded to linear light, then every coarser level the box average of the one above by area. */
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
    // rows first (prev.height rows of prev.width to w), then columns (w columns of prev.height to h)
    const rows = new Float32Array(w * prev.height * 4);
    halveAxis(prev.data, prev.width, w, prev.height, prev.width * 4, 4, rows, w * 4, 4);
    const data = new Float32Array(w * h * 4);
    halveAxis(rows, prev.height, h, w, 4, w * 4, data, 4, w * 4);
    levels.push({ width: w, height: h, data });
  }
  return levels;
}
