// The difference view's pass: max over channels of |A - B| x gain per pixel, as a heatmap over the
// same colour stops as the fetch heatmap (so the page's legend draws both from one table).
import * as twgl from 'twgl.js';
import { VERTEX_SHADER, appDeclarations } from '../shaders/prelude';
import { shippedSources } from '../shaders/sources';
import type { GL } from './context';
import { compileProgram } from './program';

// the same heatColor() the shaders use, over the same stops (lib/debug/heat.glsl)
const FRAGMENT = `#version 300 es
precision highp float;
${appDeclarations().join('\n')}
${shippedSources.get('lib/debug/heat.glsl') ?? ''}
uniform sampler2D u_a, u_b;
uniform float u_gain;
out vec4 outColor;
void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    // clamped: the reference's float targets keep values beyond 0..1, which its bytes and levels do not
    vec3 d = abs(clamp(texelFetch(u_a, p, 0).rgb, 0.0, 1.0) - clamp(texelFetch(u_b, p, 0).rgb, 0.0, 1.0));
    outColor = vec4(heatColor(max(d.r, max(d.g, d.b)) * u_gain), 1.0);
}
`;

export class DiffPass {
  private readonly info: twgl.ProgramInfo;
  private readonly vao: WebGLVertexArrayObject;

  constructor(private readonly gl: GL) {
    const r = compileProgram(gl, VERTEX_SHADER, FRAGMENT);
    if (!r.ok) throw new Error(`diff pass: ${r.log}`);
    this.info = r.info;
    this.vao = gl.createVertexArray();
  }

  draw(a: WebGLTexture, b: WebGLTexture, gain: number, width: number, height: number, target: WebGLFramebuffer | null = null): void {
    const gl = this.gl;
    gl.bindFramebuffer(gl.FRAMEBUFFER, target);
    gl.viewport(0, 0, width, height);
    gl.useProgram(this.info.program);
    twgl.setUniforms(this.info, { u_a: a, u_b: b, u_gain: gain });
    gl.bindVertexArray(this.vao);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
    gl.bindVertexArray(null);
  }
}
