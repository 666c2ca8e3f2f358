// An offscreen image the size of the canvas, as the compositor and the reference view use it
// (gl/targets.ts RenderTarget implements it; the unit tests fake it).
export interface Target {
  readonly framebuffer: WebGLFramebuffer;
  readonly texture: WebGLTexture;
  /** (Re)allocate; true when the contents were reset. */
  ensure(width: number, height: number): boolean;
  blitTo(target: WebGLFramebuffer | null): void;
  /** Its pixels (RGBA8, rows bottom-up; a float target's as the GPU converts them). */
  read(): Uint8Array;
  /** Its pixels in 8-bit levels, unrounded where it is float, and replacing them: the reference's refinement reads and writes its images. */
  readLevels(): Float32Array;
  writeLevels(levels: Float32Array): void;
  /** Scale its lower-left width x height region up onto the whole of a to.width x to.height target. */
  blitScaled(width: number, height: number, target: WebGLFramebuffer | null, to: { width: number; height: number }): void;
}
