// Offscreen render targets that follow the canvas size, and copying one to the canvas. RGBA8, or
// for the ground-truth reference float (RGBA32F where the GPU renders to it: EXT_color_buffer_float),
// so that an average of N x N rays keeps its fraction of a level: the reference's noise estimate,
// its refinement rule and every metric against it then see the reference and not 8-bit rounding.
import type { GL } from './context';
import { readRgba } from './draw';

/** Whether this context renders to RGBA32F (enables the extension as it asks). */
export const rendersFloat = (gl: GL): boolean => gl.getExtension('EXT_color_buffer_float') !== null;

export class RenderTarget {
  texture: WebGLTexture;
  framebuffer: WebGLFramebuffer;
  width = 0;
  height = 0;
  /** RGBA32F (true) or RGBA8. */
  readonly float: boolean;
  /** A float target's RGBA8 copy: its bytes as the GPU converts them (read, blitTo). */
  private bytes: RenderTarget | undefined;

  /** `float`: RGBA32F where the GPU renders to it, else RGBA8 as without. */
  constructor(private readonly gl: GL, opts: { float?: boolean } = {}) {
    this.texture = gl.createTexture();
    this.framebuffer = gl.createFramebuffer();
    this.float = opts.float === true && rendersFloat(gl);
  }

  /** (Re)allocate at this size; returns true when the contents were reset. */
  ensure(width: number, height: number): boolean {
    if (width === this.width && height === this.height) return false;
    const gl = this.gl;
    gl.bindTexture(gl.TEXTURE_2D, this.texture);
    if (this.float) gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, width, height, 0, gl.RGBA, gl.FLOAT, null);
    else gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, width, height, 0, gl.RGBA, gl.UNSIGNED_BYTE, null);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.framebuffer);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, this.texture, 0);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.bindTexture(gl.TEXTURE_2D, null);
    this.width = width;
    this.height = height;
    return true;
  }

  /** Copy the whole target to the canvas (or to another framebuffer); a float one through its RGBA8 copy (no blit from float to the canvas). */
  blitTo(target: WebGLFramebuffer | null): void {
    if (this.float && target === null) return this.converted().blitTo(null);
    const gl = this.gl;
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, this.framebuffer);
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, target);
    gl.blitFramebuffer(0, 0, this.width, this.height, 0, 0, this.width, this.height, gl.COLOR_BUFFER_BIT, gl.NEAREST);
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, null);
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, null);
  }

  /** Scale its lower-left width x height region up onto the whole of a to.width x to.height target (linear); a float one through its RGBA8 copy. */
  blitScaled(width: number, height: number, target: WebGLFramebuffer | null, to: { width: number; height: number }): void {
    if (this.float) return this.converted().blitScaled(width, height, target, to);
    const gl = this.gl;
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, this.framebuffer);
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, target);
    gl.blitFramebuffer(0, 0, width, height, 0, 0, to.width, to.height, gl.COLOR_BUFFER_BIT, gl.LINEAR);
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, null);
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, null);
  }

  /** Fill the whole target with opaque black (a crop drawn alone leaves the rest so). */
  clear(): void {
    const gl = this.gl;
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.framebuffer);
    gl.clearColor(0, 0, 0, 1);
    gl.clear(gl.COLOR_BUFFER_BIT);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  }

  /**
   * The target's pixels (RGBA8), rows bottom-up as GL stores them. A float target's are converted by
   * the GPU (a blit to RGBA8: round to nearest even), as the canvas shows them and as a shader's
   * output to RGBA8 is: one conversion for every copy of a reference (page, lab.reference, PNG).
   */
  read(): Uint8Array {
    if (this.float) return this.converted().read();
    const gl = this.gl;
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.framebuffer);
    const px = readRgba(gl, this.width, this.height);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    return px;
  }

  /** The target's pixels in 8-bit levels, clamped to 0..255 as RGBA8 would be but not rounded where it is float; rows bottom-up. */
  readLevels(): Float32Array {
    if (!this.float) return Float32Array.from(this.read());
    const gl = this.gl;
    const px = new Float32Array(this.width * this.height * 4);
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.framebuffer);
    gl.readPixels(0, 0, this.width, this.height, gl.RGBA, gl.FLOAT, px);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    for (let i = 0; i < px.length; i++) {
      const v = (px[i] ?? 0) * 255;
      px[i] = v > 0 ? Math.min(255, v) : 0; // clamped as RGBA8 would, NaN to 0 as the GPU's bytes
    }
    return px;
  }

  /** Replace the target's pixels (8-bit levels, rows bottom-up, its own size; rounded where RGBA8). */
  writeLevels(levels: Float32Array): void {
    const gl = this.gl;
    gl.bindTexture(gl.TEXTURE_2D, this.texture);
    if (this.float) gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, this.width, this.height, gl.RGBA, gl.FLOAT, levels.map((v) => v / 255));
    else gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, this.width, this.height, gl.RGBA, gl.UNSIGNED_BYTE, Uint8Array.from(levels, (v) => Math.min(255, Math.max(0, Math.round(v)))));
    gl.bindTexture(gl.TEXTURE_2D, null);
  }

  /** A float target converted to its RGBA8 copy (the GPU's conversion). */
  private converted(): RenderTarget {
    const b = (this.bytes ??= new RenderTarget(this.gl));
    b.ensure(this.width, this.height);
    this.blitTo(b.framebuffer);
    return b;
  }

  dispose(): void {
    this.gl.deleteTexture(this.texture);
    this.gl.deleteFramebuffer(this.framebuffer);
    this.bytes?.dispose();
  }
}
