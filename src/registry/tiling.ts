// Texture-repetition techniques: how one tileable texture covers a large ground without showing
// its tile grid. https://iquilezles.org/articles/texturerepetition
import type { ChoiceParam, FloatParam } from '../params';
import { channelParam } from '../scene-params';
import { type Technique, withScene } from './common';

const SOURCE = 'https://iquilezles.org/articles/texturerepetition';
const HEX_SOURCE = 'https://jcgt.org/published/0011/03/05/';

export const variation: FloatParam = {
  kind: 'float',
  name: 'variation',
  label: 'variation',
  min: 0,
  max: 1,
  step: 0.01,
  default: 1,
  help: '0 = exactly the plain repeat, 1 = the full per-tile variation',
};

export const grads: ChoiceParam = {
  kind: 'choice',
  name: 'grads',
  label: 'uv derivatives',
  options: ['continuous', 'implicit'],
  default: 'continuous',
  help: "continuous: textureGrad with the derivatives of the uv before the per-tile jump (no seams); implicit: texture() with implicit derivatives (as texture-mapping-advanced.md writes it), mip seams at every jump",
};

export const width: FloatParam = {
  kind: 'float',
  name: 'width',
  label: 'blend width',
  min: 0.02,
  max: 1,
  step: 0.01,
  default: 0.5,
  help: 'width of the smoothstep between neighbouring tiles, in tiles (0.5 = iq: smoothstep(0.25, 0.75))',
};

export const blend: ChoiceParam = {
  kind: 'choice',
  name: 'blend',
  label: 'blend',
  options: ['linear', 'variance'],
  default: 'linear',
  help: "linear: the weighted sum (blending independent copies lowers the contrast by sqrt(Σw²)); variance: the variance-preserving blend m + Σw(c − m)/sqrt(Σw²) around the texture's mean m, its 1×1 mip level (one more fetch; needs filter=mipmap)",
};

/** The one extra fetch of blend=variance: the texture's mean, read from its 1x1 mip level. */
const withVariance = (fetches: number) => [{ params: { blend: 'variance' }, fetches: fetches + 1 }];

export const rotation: FloatParam = {
  kind: 'float',
  name: 'rotation',
  label: 'rotation strength',
  min: 0,
  max: 1,
  step: 0.01,
  default: 1,
  help: 'random rotation of each hexagon about its centre: 0 = offsets only, 1 = any angle',
};

export const sharpness: FloatParam = {
  kind: 'float',
  name: 'sharpness',
  label: 'blend sharpness',
  min: 1,
  max: 32,
  step: 0.5,
  default: 7,
  help: 'exponent on the barycentric weights (Mikkelsen: 7): larger = narrower blend zones, less blur',
};

export const contrastGain: FloatParam = {
  kind: 'float',
  name: 'contrastgain',
  label: 'contrast gain',
  min: 0.05,
  max: 0.95,
  step: 0.01,
  // Mikkelsen's demo (github.com/mmikk/hextile-demo, hextile-demo.cpp): 0.7 for colour, 0.5 (none)
  // for normal maps; the paper applies the contrast function to colour to reduce its loss of contrast
  default: 0.7,
  help: 'S-curve on the normalised weights: 0.5 = none, larger pushes them apart (harder transitions); 0.7 = Mikkelsen\'s default for colour',
};

export const exponent: FloatParam = {
  kind: 'float',
  name: 'exponent',
  label: 'weight exponent',
  min: 1,
  max: 8,
  step: 0.5,
  default: 2,
  help: 'exponent on the barycentric blend weights (1 = Heitz-Neyret; Burley: 2..8 against ghosting): larger = narrower blend zones',
};

export const falloff: FloatParam = {
  kind: 'float',
  name: 'falloff',
  label: 'falloff',
  min: 1,
  max: 32,
  step: 0.5,
  default: 5,
  help: 'k of the cell weights exp(-k d²): larger = sharper cells, less blur',
};

export const variations: FloatParam = {
  kind: 'float',
  name: 'variations',
  label: 'virtual variations',
  min: 1,
  max: 32,
  step: 1,
  default: 8,
  help: 'number of offset variations the index chooses between',
};

export const frequency: FloatParam = {
  kind: 'float',
  name: 'frequency',
  label: 'index frequency',
  min: 0.005,
  max: 0.5,
  step: 0.005,
  // iq uses 0.005 with a 256² white-noise index; noise.png is already smooth (finest lattice 1/16 of
  // the image), so 0.1 (a lattice cell ≈ 0.6 tiles) lets the index change about once per tile
  default: 0.1,
  help: 'index-texture periods per tile: how fast the index changes from tile to tile',
};

export const contrast: FloatParam = {
  kind: 'float',
  name: 'contrast',
  label: 'contrast',
  min: 0,
  max: 1,
  step: 0.01,
  default: 0.1,
  help: 'the blend term c·Σ(a − b) that lets the brighter variation win (iq: 0.1; 0 = plain average)',
};

export const objects: ChoiceParam = {
  kind: 'choice',
  name: 'objects',
  label: 'objects mapped by',
  options: ['biplanar', 'dominant'],
  default: 'biplanar',
  help: "biplanar: the method on the two planes biplanar mapping picks, blended (no seam; twice the fetches in the blend bands); dominant: the dominant axis plane only (the method's own fetch count everywhere, a content seam where the axis switches)",
};

const stones = [channelParam(0, 'stones')];

export const TILING: readonly Technique[] = [
  {
    slug: 'tiling-repeat',
    title: 'Tiling: plain repeat',
    file: 'techniques/tiling-repeat.glsl',
    source: SOURCE,
    summary: 'The baseline: one textureGrad fetch with REPEAT, the tile grid in plain view.',
    fetches: 1,
    params: withScene([objects], ['shaded', 'mip', 'fetches'], stones),
    // its fetches view is one dark heat colour (1 fetch) next to the dimmed sky: too flat for the
    // generic "not flat" check; the count itself is checked through lab.fetches() in tiling.spec
    baselineViews: ['shaded', 'mip'],
  },
  {
    slug: 'tiling-offset',
    title: 'Tiling: random offset + mirror per tile',
    file: 'techniques/tiling-offset.glsl',
    source: SOURCE,
    summary: "iq's technique 1: a random offset and mirror per tile, 4 tiles blended by a smoothstep.",
    fetches: 4,
    fetchesWhen: withVariance(4),
    params: withScene([variation, width, blend, grads, objects], ['shaded', 'mip', 'fetches', 'cells'], stones),
  },
  {
    slug: 'tiling-voronoi',
    title: 'Tiling: smooth Voronoi bombing',
    file: 'techniques/tiling-voronoi.glsl',
    source: SOURCE,
    summary: "iq's technique 2: 3×3 cells with a random point and offset each, weights exp(-k d²) renormalised.",
    fetches: 9,
    fetchesWhen: withVariance(9),
    params: withScene([variation, falloff, blend, grads, objects], ['shaded', 'mip', 'fetches', 'cells'], stones),
  },
  {
    slug: 'tiling-virtual',
    title: 'Tiling: virtual pattern from an index texture',
    file: 'techniques/tiling-virtual.glsl',
    source: SOURCE,
    summary: "iq's technique 3: a low-frequency index picks 2 of n offset variations, blended with a contrast term.",
    fetches: 3,
    fetchesWhen: withVariance(3),
    params: withScene(
      [variation, variations, frequency, contrast, blend, grads, objects],
      ['shaded', 'mip', 'fetches', 'index'],
      [channelParam(0, 'stones'), channelParam(1, 'noise')],
    ),
  },
  {
    slug: 'tiling-hex',
    title: 'Tiling: hex-tiling (Mikkelsen 2022)',
    file: 'techniques/tiling-hex.glsl',
    source: HEX_SOURCE,
    summary: 'Hexagon centres on a triangle grid, a random offset and rotation each; 3 copies blended by sharpened, luminance-weighted weights.',
    fetches: 3,
    fetchesWhen: withVariance(3),
    params: withScene([variation, rotation, sharpness, contrastGain, blend, grads, objects], ['shaded', 'mip', 'fetches', 'weights', 'cells'], stones),
    // the hexagon lattice takes three colours, so each of the three weights of a triangle has its own
    weightsLegend: { title: 'hexagon weight', channels: ['centres with x + 2y ≡ 0 (mod 3)', '≡ 1', '≡ 2'] },
  },
  {
    slug: 'tiling-histogram',
    title: 'Tiling: histogram-preserving blending (Heitz-Neyret 2018)',
    file: 'techniques/tiling-histogram.glsl',
    source: 'https://hal.inria.fr/hal-01824773',
    summary: 'Gaussianised copies on a triangle grid, blended by the variance-preserving operator, mapped back by an inverse table per mip level.',
    fetches: 3,
    tableFetches: 3,
    derivedChannels: { gauss: 1, table: 2 },
    shadertoyForm: {
      file: 'export/tiling-histogram-table-free.glsl',
      name: 'histogram-preserving tiling, table-free form (the variance-preserving blend of the texture itself around its mean)',
      why: 'the Gaussianised texture and the inverse table are computed by the lab from the image; Shadertoy cannot load them',
    },
    params: withScene([variation, exponent, grads, objects], ['shaded', 'mip', 'fetches', 'weights'], stones),
    weightsLegend: { title: 'vertex weight', channels: ['centres with x + 2y ≡ 0 (mod 3)', '≡ 1', '≡ 2'] },
  },
];
