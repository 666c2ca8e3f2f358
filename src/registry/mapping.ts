// Mapping techniques: how a texture is projected onto surfaces of every orientation.
import type { FloatParam } from '../params';
import { channelParam } from '../scene-params';
import { type Technique, withScene } from './common';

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

export const MAPPING: readonly Technique[] = [
  {
    slug: 'triplanar',
    title: 'Triplanar mapping',
    file: 'techniques/triplanar.glsl',
    source: 'https://iquilezles.org/articles/biplanar',
    summary: 'Three planar projections blended by pow(|n|, k): 3 textureGrad fetches.',
    fetches: 3,
    params: withScene([k], ['shaded', 'mip', 'fetches', 'weights'], [channelParam(0, 'stones')]),
  },
];
