// GL side of histogram-preserving tiling: from a channel's image read back (readTexture in
// gl/textures.ts: level 0, so shipped textures and user images alike, whatever their file format
// was), upload the Gaussianised texture (RGBA8, full mip chain) and the inverse table (RGBA16F,
// filtered between entries and levels).
import type { GL } from './context';
import type { GpuTexture } from './textures';
import type { HistogramTables } from '../tiling/histogram';
import { LUT_SIZE } from '../tiling/histogram';

export interface HistogramTextures {
  gauss: GpuTexture;
  lut: GpuTexture;
}

export function uploadHistogram(gl: GL, t: HistogramTables, origin: string): HistogramTextures {
  const gauss = gl.createTexture();
  gl.bindTexture(gl.TEXTURE_2D, gauss);
  gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, t.width, t.height, 0, gl.RGBA, gl.UNSIGNED_BYTE, t.gauss);
  gl.generateMipmap(gl.TEXTURE_2D);
  const lut = gl.createTexture();
  gl.bindTexture(gl.TEXTURE_2D, lut);
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA16F, LUT_SIZE, 3 * t.levels, 0, gl.RGBA, gl.FLOAT, t.lut);
  gl.pixelStorei(gl.UNPACK_ALIGNMENT, 4);
  gl.bindTexture(gl.TEXTURE_2D, null);
  return {
    gauss: { texture: gauss, width: t.width, height: t.height, origin: `gaussianised:${origin}` },
    lut: { texture: lut, width: LUT_SIZE, height: 3 * t.levels, origin: `inverse-table:${origin}` },
  };
}

/** The table's sampler: linear between entries and levels, clamped at the ends, no mips. */
export function tableSampler(gl: GL): WebGLSampler {
  const s = gl.createSampler();
  gl.samplerParameteri(s, gl.TEXTURE_MIN_FILTER, gl.LINEAR);
  gl.samplerParameteri(s, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
  gl.samplerParameteri(s, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
  gl.samplerParameteri(s, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
  return s;
}

export function deleteHistogram(gl: GL, h: HistogramTextures): void {
  gl.deleteTexture(h.gauss.texture);
  gl.deleteTexture(h.lut.texture);
}
