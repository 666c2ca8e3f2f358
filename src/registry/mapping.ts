// Mapping techniques: how a texture is projected onto surfaces of every orientation.
import type { ChoiceParam, FloatParam } from '../params';
import { type ViewName, channelParam } from '../scene-params';
import { type Technique, offer, withScene } from './common';

export const k: FloatParam = {
  kind: 'float',
  name: 'k',
  label: 'blend sharpness k',
  min: 1,
  max: 128,
  step: 0.5,
  default: 8,
  help: 'exponent of the projection blend weights',
};

export const lookup: ChoiceParam = {
  kind: 'choice',
  name: 'lookup',
  label: 'lookup',
  options: ['texture', 'grad'],
  default: 'texture',
  help: 'texture: texture() with implicit derivatives, mip seams where the projection axis flips; grad: textureGrad with the derivatives of the continuous position, no seams',
};

export const left: ChoiceParam = {
  kind: 'choice',
  name: 'left',
  label: 'left half',
  options: ['hardware', 'same'],
  default: 'hardware',
  help: 'hardware: the left half always uses dFdx(pos), next to the chosen derivatives on the right; same: the whole frame uses the chosen derivatives',
};

export const mapping: ChoiceParam = {
  kind: 'choice',
  name: 'mapping',
  label: 'object mapping',
  options: ['biplanar', 'triplanar'],
  default: 'biplanar',
  help: 'projection on the objects (the ground is always planar, uv = p.xz)',
};

export const zone: FloatParam = {
  kind: 'float',
  name: 'zone',
  label: 'three-plane zone°',
  min: 0,
  max: 30,
  step: 0.5,
  default: 10,
  help: 'angular radius around each cube diagonal where the third plane is fetched and the blend turns into triplanar (0 = plain biplanar)',
};

export const normals: ChoiceParam = {
  kind: 'choice',
  name: 'normals',
  label: 'normal map',
  options: ['none', 'naive', 'udn', 'whiteout', 'rnm'],
  default: 'none',
  help: 'project the stones normal map (iChannel1) too: naive (tangent normals put on the plane axes, no sign fix: wrong on negative faces), UDN, whiteout or RNM blend with the surface normal (Golus 2017)',
};

export const light: FloatParam = {
  kind: 'float',
  name: 'light',
  label: 'light azimuth°',
  min: -180,
  max: 180,
  step: 1,
  default: 70,
  help: 'direction of the light that shows the normal-mapped relief (40° above the horizon)',
};

const VIEWS: readonly ViewName[] = ['shaded', 'mip', 'fetches', 'weights'];
/** The planar techniques that project the normal map too. */
const NORMAL_VIEWS: readonly ViewName[] = [...VIEWS, 'normals'];
const normalFetches = (plain: number, planes: number) => ({
  param: 'normals',
  counts: Object.fromEntries(normals.options.map((o) => [o, o === 'none' ? plain : plain + planes])),
});
/** The camera presets where an axis switch is there to frame. */
const SEAM_CAMERAS = ['orbit', 'top', 'seam'];

export const MAPPING: readonly Technique[] = [
  {
    slug: 'triplanar',
    title: 'Triplanar mapping',
    file: 'techniques/triplanar.glsl',
    source: 'https://iquilezles.org/articles/biplanar',
    summary: 'Three planar projections blended by pow(|n|, k): 3 textureGrad fetches.',
    fetches: 3,
    fetchesBy: normalFetches(3, 3),
    params: offer(withScene([k, normals, light], NORMAL_VIEWS, [channelParam(0, 'stones'), channelParam(1, 'stones-normal')]), 'camera', SEAM_CAMERAS),
  },
  {
    slug: 'biplanar',
    title: 'Biplanar mapping',
    file: 'techniques/biplanar.glsl',
    source: 'https://iquilezles.org/articles/biplanar',
    summary: 'The major and median axis planes only, weights remapped by 1/sqrt(3) and shaped by pow(w, k/8): 2 textureGrad fetches.',
    fetches: 2,
    fetchesBy: normalFetches(2, 2),
    params: offer(withScene([k, normals, light], NORMAL_VIEWS, [channelParam(0, 'stones'), channelParam(1, 'stones-normal')]), 'camera', SEAM_CAMERAS),
  },
  {
    slug: 'biplanar-adaptive',
    title: 'Adaptive biplanar mapping',
    file: 'techniques/biplanar-adaptive.glsl',
    source: 'https://iquilezles.org/articles/biplanar',
    summary: 'Biplanar, except within `zone` degrees of a cube diagonal, where the third plane is fetched (textureGrad in a branch) and the weights move continuously into triplanar\'s: 2 fetches, 3 near the diagonals.',
    fetches: 3,
    fetchesMin: 2,
    params: offer(withScene([k, zone], VIEWS, [channelParam(0, 'stones')]), 'camera', SEAM_CAMERAS),
  },
  {
    slug: 'gradients',
    title: 'Gradients: texture() vs textureGrad()',
    file: 'techniques/gradients.glsl',
    source: 'https://iquilezles.org/articles/biplanar',
    summary: 'Biplanar mapping with texture() (mip seams where the axis flips) or textureGrad() of the continuous position (none): 2 fetches.',
    fetches: 2,
    params: offer(withScene([lookup, k], VIEWS, [channelParam(0, 'uv-checker')]), 'camera', SEAM_CAMERAS, 'seam'),
    // fetches: 2 on every pixel of the sky-less seam view, a flat image by design; mapping.spec
    // counts it exactly and screenshots it with the orbit camera
    baselineViews: ['shaded', 'mip', 'weights'],
  },
  {
    slug: 'ray-differentials',
    title: 'Ray differentials',
    file: 'techniques/ray-differentials.glsl',
    source: 'https://iquilezles.org/articles/filteringrm',
    summary: 'Mip selection for a ray marcher: hardware dFdx(pos), per-quad rd + dFdx(rd), or analytic neighbour rays on the tangent plane; planar ground, tri/biplanar objects. 1 fetch on the ground, 2 on objects.',
    fetches: 2,
    fetchesMin: 1,
    params: withScene([left, mapping, k], VIEWS, [channelParam(0, 'stones')]),
    halves: (p) => (p.left === 'hardware' ? ['left: hardware dFdx(pos)', `right: derivatives = ${String(p.derivatives)}`] : undefined),
  },
];
