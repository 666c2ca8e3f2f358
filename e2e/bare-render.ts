// Renders exported Shadertoy code the way Shadertoy does, with nothing of the app: its header, the
// code, a main() that calls mainImage, and the textures bound as the export says. Runs in the page
// (passed to page.evaluate), so it must be self-contained.
export interface BareInput {
  header: string;
  code: string;
  channels: { channel: number; texture: string; filter: string; vflip: boolean }[];
  width: number;
  height: number;
  time: number;
}

export async function renderBare(input: BareInput): Promise<Uint8Array> {
  const canvas = document.getElementById('c') as HTMLCanvasElement;
  canvas.width = input.width;
  canvas.height = input.height;
  const gl = canvas.getContext('webgl2', { preserveDrawingBuffer: true, antialias: false });
  if (!gl) throw new Error('no WebGL2');
  const fs = `${input.header}\n${input.code}\nout vec4 outColor;\nvoid main() { vec4 c = vec4(0.0); mainImage(c, gl_FragCoord.xy); outColor = vec4(c.rgb, 1.0); }\n`;
  const vs = '#version 300 es\nvoid main() { vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)); gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0); }';
  const compile = (type: number, src: string): WebGLShader => {
    const s = gl.createShader(type) as WebGLShader;
    gl.shaderSource(s, src);
    gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(s) ?? 'compile failed');
    return s;
  };
  const prog = gl.createProgram();
  gl.attachShader(prog, compile(gl.VERTEX_SHADER, vs));
  gl.attachShader(prog, compile(gl.FRAGMENT_SHADER, fs));
  gl.linkProgram(prog);
  if (!gl.getProgramParameter(prog, gl.LINK_STATUS)) throw new Error(gl.getProgramInfoLog(prog) ?? 'link failed');
  gl.useProgram(prog);
  const res: number[] = new Array(12).fill(0);
  for (const c of input.channels) {
    const blob = await (await fetch(c.texture)).blob();
    const img = await createImageBitmap(blob, { imageOrientation: c.vflip ? 'flipY' : 'from-image', premultiplyAlpha: 'none', colorSpaceConversion: 'none' });
    gl.activeTexture(gl.TEXTURE0 + c.channel);
    const tex = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, tex);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, gl.RGBA, gl.UNSIGNED_BYTE, img);
    const mip = c.filter === 'mipmap';
    if (mip) gl.generateMipmap(gl.TEXTURE_2D);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, mip ? gl.LINEAR_MIPMAP_LINEAR : c.filter === 'nearest' ? gl.NEAREST : gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, c.filter === 'nearest' ? gl.NEAREST : gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.REPEAT);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.REPEAT);
    gl.uniform1i(gl.getUniformLocation(prog, `iChannel${c.channel}`), c.channel);
    res[c.channel * 3] = img.width;
    res[c.channel * 3 + 1] = img.height;
    res[c.channel * 3 + 2] = 1;
  }
  gl.uniform3f(gl.getUniformLocation(prog, 'iResolution'), input.width, input.height, 1);
  gl.uniform1f(gl.getUniformLocation(prog, 'iTime'), input.time);
  gl.uniform4f(gl.getUniformLocation(prog, 'iMouse'), 0, 0, 0, 0);
  gl.uniform3fv(gl.getUniformLocation(prog, 'iChannelResolution'), res);
  gl.viewport(0, 0, input.width, input.height);
  gl.bindVertexArray(gl.createVertexArray());
  gl.drawArrays(gl.TRIANGLES, 0, 3);
  const px = new Uint8Array(input.width * input.height * 4);
  gl.readPixels(0, 0, input.width, input.height, gl.RGBA, gl.UNSIGNED_BYTE, px);
  return px; // typed: Playwright carries it as base64 (see captureCanvas in fixtures.ts)
}
