// Textures: decode (URL or user file) -> upload with a full mip chain; read level 0 back; upload a
// float mip chain (the reference's linear-light copies); the mip-level debug texture; sampler
// objects for the filter and anisotropy settings. Only GL code here.
import type { GL } from './context';
import { mipColor, mipLevelCount, mipLevelSize } from '../mip-levels';

export interface GpuTexture {
  texture: WebGLTexture;
  width: number;
  height: number;
  /** Where it came from: a URL, or "file:<name>" for an image the user loaded. */
  origin: string;
}

/**
 * Decode an image like Shadertoy presents it: flipped vertically (vflip), no colour-space
 * conversion and no premultiplication (the noise texture keeps data in alpha).
 * Rejects with a readable message when the data is not a decodable image.
 */
export async function decodeImage(blob: Blob, name: string): Promise<ImageBitmap> {
  try {
    return await createImageBitmap(blob, {
      imageOrientation: 'flipY',
      premultiplyAlpha: 'none',
      colorSpaceConversion: 'none',
    });
  } catch {
    throw new Error(`${name}: could not decode this file as an image (${blob.type || 'unknown type'}, ${blob.size} bytes)`);
  }
}

export function uploadImage(gl: GL, img: ImageBitmap, origin: string): GpuTexture {
  const texture = gl.createTexture();
  gl.bindTexture(gl.TEXTURE_2D, texture);
  gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, false);
  gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, false);
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, gl.RGBA, gl.UNSIGNED_BYTE, img);
  gl.generateMipmap(gl.TEXTURE_2D);
  gl.bindTexture(gl.TEXTURE_2D, null);
  return { texture, width: img.width, height: img.height, origin };
}

/** Level 0 of a texture as RGBA8 (rows bottom-up as uploaded). */
export function readTexture(gl: GL, tex: GpuTexture): Uint8Array {
  const fb = gl.createFramebuffer();
  const prev = gl.getParameter(gl.FRAMEBUFFER_BINDING) as WebGLFramebuffer | null;
  try {
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex.texture, 0);
    if (gl.checkFramebufferStatus(gl.FRAMEBUFFER) !== gl.FRAMEBUFFER_COMPLETE) throw new Error(`${tex.origin}: its pixels cannot be read back`);
    const px = new Uint8Array(4 * tex.width * tex.height);
    gl.readPixels(0, 0, tex.width, tex.height, gl.RGBA, gl.UNSIGNED_BYTE, px);
    return px;
  } finally {
    gl.bindFramebuffer(gl.FRAMEBUFFER, prev);
    gl.deleteFramebuffer(fb);
  }
}

/** The largest width or height this GPU takes for a texture. */
export function maxTextureSize(gl: GL): number {
  return Number(gl.getParameter(gl.MAX_TEXTURE_SIZE));
}

export function deleteTexture(gl: GL, t: GpuTexture): void {
  gl.deleteTexture(t.texture);
}

/** A texture of the given size whose every mip level is one flat colour (see mip-levels.ts). */
export function createMipDebugTexture(gl: GL, width: number, height: number): GpuTexture {
  const texture = gl.createTexture();
  gl.bindTexture(gl.TEXTURE_2D, texture);
  const levels = mipLevelCount(width, height);
  for (let level = 0; level < levels; level++) {
    const [w, h] = mipLevelSize(width, height, level);
    const [r, g, b] = mipColor(level);
    const data = new Uint8Array(w * h * 4);
    for (let i = 0; i < data.length; i += 4) {
      data[i] = r;
      data[i + 1] = g;
      data[i + 2] = b;
      data[i + 3] = 255;
    }
    gl.texImage2D(gl.TEXTURE_2D, level, gl.RGBA8, w, h, 0, gl.RGBA, gl.UNSIGNED_BYTE, data);
  }
  gl.bindTexture(gl.TEXTURE_2D, null);
  return { texture, width, height, origin: 'mip-debug' };
}

export type Filter = 'nearest' | 'linear' | 'mipmap';

export function maxAnisotropy(gl: GL): number {
  const ext = gl.getExtension('EXT_texture_filter_anisotropic');
  return ext ? Number(gl.getParameter(ext.MAX_TEXTURE_MAX_ANISOTROPY_EXT)) : 1;
}

/** Sampler objects, one per (filter, anisotropy) pair, made on first use. */
export class SamplerCache {
  private readonly cache = new Map<string, WebGLSampler>();
  private readonly ext: EXT_texture_filter_anisotropic | null;
  private readonly maxAniso: number;
  constructor(private readonly gl: GL) {
    // queried once: getParameter can be a synchronous round trip to the GPU process
    this.ext = gl.getExtension('EXT_texture_filter_anisotropic');
    this.maxAniso = maxAnisotropy(gl);
  }

  get(filter: Filter, aniso: number): WebGLSampler {
    const gl = this.gl;
    const a = filter === 'mipmap' ? Math.max(1, Math.min(aniso, this.maxAniso)) : 1;
    const key = `${filter}/${a}`;
    const hit = this.cache.get(key);
    if (hit) return hit;
    const s = gl.createSampler();
    const min = filter === 'nearest' ? gl.NEAREST : filter === 'linear' ? gl.LINEAR : gl.LINEAR_MIPMAP_LINEAR;
    gl.samplerParameteri(s, gl.TEXTURE_MIN_FILTER, min);
    gl.samplerParameteri(s, gl.TEXTURE_MAG_FILTER, filter === 'nearest' ? gl.NEAREST : gl.LINEAR);
    gl.samplerParameteri(s, gl.TEXTURE_WRAP_S, gl.REPEAT);
    gl.samplerParameteri(s, gl.TEXTURE_WRAP_T, gl.REPEAT);
    if (this.ext && a > 1) gl.samplerParameterf(s, this.ext.TEXTURE_MAX_ANISOTROPY_EXT, a);
    this.cache.set(key, s);
    return s;
  }
}

/** A float texture (RGBA16F, filterable in WebGL2) from its levels, finest first: a full mip chain. */
export function uploadFloatMips(gl: GL, levels: readonly { width: number; height: number; data: Float32Array }[], origin: string): GpuTexture {
  const texture = gl.createTexture();
  gl.bindTexture(gl.TEXTURE_2D, texture);
  gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, false);
  levels.forEach((l, i) => gl.texImage2D(gl.TEXTURE_2D, i, gl.RGBA16F, l.width, l.height, 0, gl.RGBA, gl.FLOAT, l.data));
  gl.bindTexture(gl.TEXTURE_2D, null);
  return { texture, width: levels[0]?.width ?? 0, height: levels[0]?.height ?? 0, origin };
}
