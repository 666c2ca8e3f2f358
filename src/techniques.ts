// The technique registry: one entry per technique drives the GUI, the URL state, the exports and
// the test suites. Adding a technique is one shader file under shaders/techniques/ plus one entry.
import type { FloatParam, Param } from './params';
import { channelParam, samplerParams, sceneParams, viewParam } from './scene-params';

export interface Technique {
  readonly slug: string;
  readonly title: string;
  /** Path under shaders/. */
  readonly file: string;
  /** Where the technique comes from (cited in the shader header and the Shadertoy export). */
  readonly source: string;
  readonly summary: string;
  /** Texture fetches per textured pixel, as the technique is written (checked by the e2e suite). */
  readonly fetches: number;
  readonly params: readonly Param[];
}

const k: FloatParam = {
  kind: 'float',
  name: 'k',
  label: 'blend sharpness k',
  min: 1,
  max: 128,
  step: 0.5,
  default: 8,
  help: 'exponent of the projection blend weights',
};

/** Params of a mapping demo: its own, then the shared scene, view and sampler settings. */
const withScene = (own: readonly Param[], views: Parameters<typeof viewParam>[0], channels: readonly Param[]): Param[] => [
  ...own,
  ...sceneParams,
  viewParam(views),
  ...samplerParams,
  ...channels,
];

export const TECHNIQUES: readonly Technique[] = [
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

export function findTechnique(slug: string): Technique | undefined {
  return TECHNIQUES.find((t) => t.slug === slug);
}

export const DEFAULT_TECHNIQUE = 'triplanar';
