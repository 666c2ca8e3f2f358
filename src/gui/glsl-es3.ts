// The code editor's language: GLSL ES 3.00 (what WebGL2 compiles) with Shadertoy's inputs, for the
// highlighting and the completion list. The legacy-modes `shader` mode is desktop GLSL 1.x: it
// offered texture2D, gl_FragColor and ftransform, which do not exist here, and not texture,
// textureGrad or texelFetch. Lists from the GLSL ES 3.00 specification (sections 3.7, 4.1, 7, 8).
import { clike } from '@codemirror/legacy-modes/mode/clike';
import type { StreamParser } from '@codemirror/language';

const words = (s: string): Record<string, true> => Object.fromEntries(s.split(/\s+/).filter(Boolean).map((w) => [w, true] as const));

const KEYWORDS =
  'const uniform layout centroid flat smooth break continue do for while switch case default if else in out inout ' +
  'invariant discard return struct precision highp mediump lowp';

const TYPES =
  'float int uint bool void vec2 vec3 vec4 ivec2 ivec3 ivec4 uvec2 uvec3 uvec4 bvec2 bvec3 bvec4 ' +
  'mat2 mat3 mat4 mat2x2 mat2x3 mat2x4 mat3x2 mat3x3 mat3x4 mat4x2 mat4x3 mat4x4 ' +
  'sampler2D sampler3D samplerCube sampler2DShadow samplerCubeShadow sampler2DArray sampler2DArrayShadow ' +
  'isampler2D isampler3D isamplerCube isampler2DArray usampler2D usampler3D usamplerCube usampler2DArray';

const BUILTINS =
  // angle and trigonometry, exponential, common
  'radians degrees sin cos tan asin acos atan sinh cosh tanh asinh acosh atanh pow exp log exp2 log2 sqrt inversesqrt ' +
  'abs sign floor trunc round roundEven ceil fract mod modf min max clamp mix step smoothstep isnan isinf ' +
  'floatBitsToInt floatBitsToUint intBitsToFloat uintBitsToFloat ' +
  'packSnorm2x16 unpackSnorm2x16 packUnorm2x16 unpackUnorm2x16 packHalf2x16 unpackHalf2x16 ' +
  // geometric, matrix, vector relational
  'length distance dot cross normalize faceforward reflect refract matrixCompMult outerProduct transpose determinant inverse ' +
  'lessThan lessThanEqual greaterThan greaterThanEqual equal notEqual any all not ' +
  // texture lookup, derivatives
  'textureSize texture textureProj textureLod textureOffset texelFetch texelFetchOffset textureProjOffset ' +
  'textureLodOffset textureProjLod textureProjLodOffset textureGrad textureGradOffset textureProjGrad textureProjGradOffset ' +
  'dFdx dFdy fwidth';

const ATOMS =
  'true false gl_FragCoord gl_FrontFacing gl_FragDepth gl_PointCoord ' +
  // Shadertoy's inputs and entry point
  'iResolution iTime iTimeDelta iFrameRate iFrame iChannelTime iChannelResolution iMouse iDate iSampleRate ' +
  'iChannel0 iChannel1 iChannel2 iChannel3 mainImage fragColor fragCoord';

/** A preprocessor line (#include, #define, #if...) is one token. */
const preprocessor = (stream: { sol(): boolean; skipToEnd(): void }): string | false => {
  if (!stream.sol()) return false;
  stream.skipToEnd();
  return 'meta';
};

export const glslEs3: StreamParser<unknown> = clike({
  name: 'glsl-es-300',
  keywords: words(KEYWORDS),
  types: words(TYPES),
  blockKeywords: words('for while do if else switch struct'),
  builtin: words(BUILTINS),
  atoms: words(ATOMS),
  indentSwitch: true,
  hooks: { '#': preprocessor },
});
