// Probes: hidden shaders the tests render next to a real technique (one-fetch references, masks,
// numeric checks). Technique-shaped so they build like one, but never in TECHNIQUES: no GUI entry,
// no URL; reached only through lab.probe(slug, params). Files under shaders/probes/.
import type { ChoiceParam, Param } from '../params';
import { channelParam } from '../scene-params';
import type { Technique } from './common';
import { MAPPING, k } from './mapping';

const paramsOf = (slug: string): readonly Param[] => MAPPING.find((t) => t.slug === slug)?.params ?? [];

const out: ChoiceParam = {
  kind: 'choice',
  name: 'out',
  label: 'output',
  options: ['image', 'valid'],
  default: 'image',
};

const probe = (slug: string, summary: string, fetches: number, params: readonly Param[]): Technique => ({
  slug,
  title: `probe: ${slug}`,
  file: `probes/${slug}.glsl`,
  source: 'https://iquilezles.org/articles/biplanar',
  summary,
  fetches,
  params,
});

export const PROBES: readonly Technique[] = [
  probe('scene-axes', 'per pixel: biplanar major/median axis, object id, axis-aligned normal', 0, paramsOf('biplanar')),
  probe('planar-reference', 'one planar textureGrad fetch: what biplanar must equal on axis-aligned faces', 1, paramsOf('biplanar')),
  probe(
    'planar-normal-reference',
    'one planar textureGrad fetch of the normal map on the dominant plane, in the face frame with its sign: what every normals method but naive must equal on axis-aligned faces (view=normals colours)',
    1,
    paramsOf('biplanar'),
  ),
  probe(
    'normal-faces',
    'the six axis face directions drawn without the scene (six columns; bands: sampleTriplanarNormal, sampleBiplanarNormal, plain planar normal mapping of the face), view=normals colours',
    6,
    paramsOf('biplanar'),
  ),
  probe('scene-box', "every point just outside the objects' bounding box (where the scene's marches stop) is at least that far from every object", 0, paramsOf('biplanar')),
  probe('biplanar-weights', 'NaN/Inf and weight-sum flags of sampleBiplanar over every direction', 2, [k, channelParam(0, 'stones')]),
  probe(
    'ray-differentials-reference',
    'ray-differentials with measured (supersampled finite-difference) footprints',
    2,
    [...paramsOf('ray-differentials'), out],
  ),
];

export function findProbe(slug: string): Technique | undefined {
  return PROBES.find((t) => t.slug === slug);
}
