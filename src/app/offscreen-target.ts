// An offscreen image the size of the canvas, as the compositor and the reference view use it
// (gl/targets.ts RenderTarget implements it; the unit tests fake it).
export interface Target {
  readonly framebuffer: WebGLFramebuffer;
  readonly texture: WebGLTexture;
  /** (Re)allocate; true when the contents were reset. */
  ensure(width: number, height: number): boolean;
  blitTo(target: WebGLFramebuffer | null): void;
}
