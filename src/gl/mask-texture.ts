// A per-pixel mask as an R8 texture (0 or 255 per pixel, rows bottom-up): the reference's
// refinement passes read it with texelFetch to draw only the pixels that need more rays.
import type { GL } from './context';

export class MaskTexture {
  readonly texture: WebGLTexture;

  constructor(
    private readonly gl: GL,
    width: number,
    height: number,
    bytes: Uint8Array,
  ) {
    this.texture = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, this.texture);
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1); // rows of any width
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.R8, width, height, 0, gl.RED, gl.UNSIGNED_BYTE, bytes);
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 4);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.bindTexture(gl.TEXTURE_2D, null);
  }

  dispose(): void {
    this.gl.deleteTexture(this.texture);
  }
}
