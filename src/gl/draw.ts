// Drawing the full-screen triangle with a program, its uniforms and channel textures; reading
// pixels back (for probes and metrics) from the canvas or from an offscreen target.
import * as twgl from 'twgl.js';
import type { GL } from './context';

export interface ChannelBinding {
  texture: WebGLTexture;
  sampler: WebGLSampler;
}

export interface DrawCall {
  info: twgl.ProgramInfo;
  uniforms: Record<string, unknown>;
  channels: readonly (ChannelBinding | undefined)[];
  width: number;
  height: number;
  /** A reference's refinement mask (R8, the target's size): texture unit MASK_UNIT, read as u_refMask. */
  mask?: WebGLTexture;
}

/** The texture unit of a reference's refinement mask (the channels take 0-3). */
export const MASK_UNIT = 4;

export class Drawer {
  private readonly vao: WebGLVertexArrayObject;
  /** Programs whose sampler uniforms are set (looked up once: a lookup can stall on the GPU process). */
  private readonly samplersSet = new WeakSet<WebGLProgram>();
  constructor(readonly gl: GL) {
    // attribute-less full-screen triangle (the vertex shader uses gl_VertexID)
    this.vao = gl.createVertexArray();
  }

  /** Draw into `target` (null: the canvas), only inside `scissor` [x, y, w, h] when given. */
  draw(call: DrawCall, target: WebGLFramebuffer | null = null, scissor?: readonly [number, number, number, number]): void {
    const gl = this.gl;
    gl.bindFramebuffer(gl.FRAMEBUFFER, target);
    gl.viewport(0, 0, call.width, call.height);
    if (scissor) {
      gl.enable(gl.SCISSOR_TEST);
      gl.scissor(...scissor);
    }
    gl.useProgram(call.info.program);
    call.channels.forEach((c, unit) => {
      gl.activeTexture(gl.TEXTURE0 + unit);
      gl.bindTexture(gl.TEXTURE_2D, c?.texture ?? null);
      gl.bindSampler(unit, c?.sampler ?? null);
    });
    if (call.mask) {
      gl.activeTexture(gl.TEXTURE0 + MASK_UNIT);
      gl.bindTexture(gl.TEXTURE_2D, call.mask);
    }
    // sampler uniforms point at fixed units (twgl's setters would bind textures themselves); a
    // program keeps uniform values, so they are set once, the first time it is drawn
    if (!this.samplersSet.has(call.info.program)) {
      [0, 1, 2, 3].forEach((unit) => {
        const loc = gl.getUniformLocation(call.info.program, `iChannel${unit}`);
        if (loc) gl.uniform1i(loc, unit);
      });
      const mask = gl.getUniformLocation(call.info.program, 'u_refMask');
      if (mask) gl.uniform1i(mask, MASK_UNIT);
      this.samplersSet.add(call.info.program);
    }
    twgl.setUniforms(call.info, call.uniforms);
    gl.bindVertexArray(this.vao);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
    gl.bindVertexArray(null);
    if (scissor) gl.disable(gl.SCISSOR_TEST);
  }

  /**
   * Draw into one pixel of the canvas and submit: the GPU builds the program's pipeline at its first
   * draw (SwiftShader: several hundred ms), and builds it for this target only (one drawn into an
   * offscreen target of another format is no help to the canvas), so the page can start that early.
   */
  warmUp(call: DrawCall): void {
    this.draw(call, null, [0, 0, 1, 1]);
    this.gl.flush();
  }

  /** Submit what was drawn: long work in several submissions, so none runs long enough for a GPU watchdog. */
  submit(): void {
    this.gl.flush();
  }

  /** The canvas's current pixels (rows bottom-up). */
  readCanvas(width: number, height: number): Uint8Array {
    this.gl.bindFramebuffer(this.gl.FRAMEBUFFER, null);
    return readRgba(this.gl, width, height);
  }

  /** Render offscreen into an RGBA8 target of the same size and read it back. */
  drawAndRead(call: DrawCall): Uint8Array {
    const gl = this.gl;
    const fbi = twgl.createFramebufferInfo(gl, [{ internalFormat: gl.RGBA8, format: gl.RGBA, type: gl.UNSIGNED_BYTE, min: gl.NEAREST, wrap: gl.CLAMP_TO_EDGE }], call.width, call.height);
    try {
      this.draw(call, fbi.framebuffer);
      return readRgba(gl, call.width, call.height);
    } finally {
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      for (const a of fbi.attachments) if (a instanceof WebGLTexture) gl.deleteTexture(a);
      gl.deleteFramebuffer(fbi.framebuffer);
    }
  }
}

/** Read the bound framebuffer, rows bottom-up as GL stores them. */
export function readRgba(gl: GL, width: number, height: number): Uint8Array {
  const px = new Uint8Array(width * height * 4);
  gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, px);
  return px;
}
