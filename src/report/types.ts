// The report's data: everything `npm run report` measured in one run, as plain JSON (no typed
// arrays), so it crosses page.evaluate and can be rendered to Markdown by a pure function.
import type { Measurement } from '../app/measure';
import type { RepetitionData } from './repetition-types';
import { TILING } from '../registry/tiling';

/** Which fixed views the report renders; values are lab parameters. */
export const VIEWS = {
  /** The default orbit camera over the whole scene. */
  orbit: { camera: 'orbit', yaw: 35, pitch: 16, dist: 7.5 },
  /** The camera preset on the sphere where three projection-axis switch lines meet. */
  seam: { camera: 'seam' },
  /** Orthographic, straight down, 9 world units tall: one tile = height / 4.5 px at scale 0.5. */
  top: { camera: 'top', dist: 9 },
} as const satisfies Record<string, Record<string, unknown>>;
export type ViewName = keyof typeof VIEWS;

/** Frozen time every view is rendered at. */
export const REPORT_TIME = 2;

export const BLEND_KS = [2, 4, 8, 16, 32] as const;
export const TILING_METHODS = ['tiling-offset', 'tiling-voronoi', 'tiling-virtual'] as const;
export const REPEAT = 'tiling-repeat';

/** Parameters the table sets beyond the current view: ray-differentials over the whole frame. */
// the tiling methods on the objects as dominant planes: one evaluation per pixel, so the table shows
// each method's own cost (the default biplanar blend doubles it in the objects' blend bands)
export const TABLE_PARAMS: Record<string, Record<string, unknown>> = {
  'ray-differentials': { left: 'same' },
  ...Object.fromEntries(TILING.map((t) => [t.slug, { objects: 'dominant' }])),
};

/** A console line of the page that starts with this is a progress line of the report's CLI. */
export const PROGRESS_PREFIX = 'report-progress: ';

export interface ReportOptions {
  width: number;
  height: number;
  /** Reference rays per pixel: N x N. */
  n: number;
  /** Timed draws per technique (after warm-up, interleaved). */
  draws: number;
}

export interface Region {
  /** Pixels in the region. */
  pixels: number;
  psnr: number;
  ssim: number;
  /**
   * Against a reference: that reference's own noise over the same pixels (the reference at N/2
   * against N, same metrics). Absent where no reference is involved (A against B).
   */
  floor?: { psnr: number; ssim: number };
}

export interface BlendRow {
  k: number;
  view: ViewName;
  whole: Region;
  /** Object pixels whose normal is not axis-aligned: the only place the two can differ. */
  blend: Region;
}

export interface GradientsRow {
  lookup: string;
  /** implicit (texture()), or the footprint textureGrad is given: hardware dFdx(pos) or analytic. */
  derivatives: string;
  whole: Region;
  /** Within 1 px of a 2x2 quad where the biplanar major or median axis changes on one object. */
  seams: Region;
  /** The other textured pixels; both leave out the silhouettes (object-id edges, +1 px). */
  elsewhere: Region;
}

export interface GradientsData {
  view: ViewName;
  rows: GradientsRow[];
  /**
   * Pixels where texture() and textureGrad() with hardware derivatives differ by more than 4 levels,
   * and how many lie within 1 px of a quad whose pixels use different planes (on one object or across a silhouette).
   */
  differ: number;
  differOnSwitch: number;
  /** Pixels in quads where the major axis flips on one object; of them, where texture() is >= 2 mip levels coarser than textureGrad (hardware). */
  majorSwitch: number;
  coarser: number;
}

export interface RayDiffRow {
  derivatives: string;
  whole: Region;
  /** Textured pixels within 2 px of a silhouette (object id edge). */
  silhouettes: Region;
  elsewhere: Region;
  /** Pixels whose mip level is more than 1 level off the supersampled-footprint reference. */
  wrongMipNear: number;
  wrongMipElsewhere: number;
  /** GPU median per frame (lab.measure) and its ratio over the untextured scene timed beside it (absent in older reports). */
  cost?: { medianMs: number; vsUntextured: number };
}

export interface RayDiffData {
  view: ViewName;
  rows: RayDiffRow[];
  /** Pixels of the mip comparison (the footprint reference is valid there). */
  nearPixels: number;
  elsewherePixels: number;
}

export interface Cues {
  /** Normalised autocorrelation of luminance at one tile period (lab.periodicity()). */
  phase: number;
  /** The same autocorrelation of the local-contrast map: are blend seams on the tile grid? */
  grid: number;
  /** Fraction of sampled patches with a near-duplicate elsewhere (NCC >= threshold, mirrors included). */
  features: number;
  /** Luminance standard deviation. */
  std: number;
}

export interface TilingRow {
  technique: string;
  cues: Cues;
}

export interface TilingData {
  view: ViewName;
  lagPx: number;
  rows: TilingRow[];
  /** Recurrence of the plain repeat searched away from the tile lattice: the chance level. */
  featuresChance: number;
  measurement: Measurement;
}

export interface WeightsData {
  k: number;
  /** Axis-aligned object and ground pixels (orbit view), and how many show exactly one projection in view=weights. */
  aligned: number;
  alignedPure: number;
  /** Largest channel difference between biplanar and one planar fetch on those pixels. */
  alignedMaxDiff: number;
  /** Exact cube diagonals (8) with finite weights in 0..1 summing to 1, per k probed. */
  diagonals: { k: number; ok: number; bad: number }[];
  /** Largest weights-view step (0..255) between neighbours on the sphere across a major switch, a median switch, and elsewhere (seam view). */
  stepMajor: number;
  stepMedian: number;
  stepElsewhere: number;
  /** Neighbour pairs measured across each switch kind. */
  pairsMajor: number;
  pairsMedian: number;
  /** Triplanar's largest weights-view step over the same switch pairs: a smooth blend for scale. */
  stepTriplanar: number;
  /** Neighbour pairs with a step of at least THRESHOLDS.weightJump: across major and median switches; triplanar over all switch pairs. */
  jumpsMajor: number;
  jumpsMedian: number;
  jumpsTriplanar: number;
  /** Largest angle (degrees) between |n| and the cube diagonal over the jump pairs, and over all switch pairs. */
  jumpDegMax: number;
  switchDegMax: number;
}

export interface StepStats {
  /** Largest weights-view step (0..255) between neighbouring sphere pixels, jumps (>= THRESHOLDS.weightJump) and pairs measured. */
  max: number;
  jumps: number;
  pairs: number;
}

export interface AdaptiveData {
  k: number;
  /** Its three-plane zone (degrees around each cube diagonal), the default. */
  zone: number;
  /** lab.fetches() in the orbit view. */
  fetches: { mean: number; max: number; pixels: number };
  /** Seam view, sphere pairs within `zone` of the diagonal, in view=weights: adaptive, and biplanar and triplanar over the same pairs. */
  near: { adaptive: StepStats; biplanar: StepStats; triplanar: StepStats };
  /** Adaptive's largest step over every sphere pair of the seam view. */
  sphereMax: number;
  /** Axis-aligned pixels of the orbit view, and how many show exactly one plane at weight 1. */
  aligned: number;
  alignedPure: number;
  /** Non-finite albedo pixels over the orbit and seam views, per k. */
  nonFinite: { k: number; pixels: number }[];
  /** Against triplanar: claim 2's blend region (object pixels with a non-axis-aligned normal) in the orbit and seam views, and the zone pixels of the orbit view. */
  blendOrbit: Region;
  zoneOrbit: Region;
  blendSeam: Region;
}

export interface NormalsRow {
  technique: string;
  /** The normals option (naive | udn | whiteout | rnm). */
  method: string;
  /** Exactly axis-aligned pixels (max |n| > 0.999999) per face direction (+x, -x, +y, -y, +z, -z) over both views, and the largest view=normals channel difference (of 255) to plain planar normal mapping there. */
  facePixels: number[];
  faceMaxDiff: number[];
  /** ... and how many of them differ by more than 1/255. */
  faceOver: number[];
  /** The same for all six directions drawn without the scene (probe normal-faces), and the pixels per face there. */
  axisMaxDiff: number[];
  axisOver: number[];
  axisPixels: number;
  /** Over every textured pixel: share with a unit-length normal (|len - 1| <= 0.02 after 8-bit decoding) and share within 90 degrees of the geometric normal. */
  unitShare: number;
  hemisphereShare: number;
  textured: number;
  /** Axis-aligned pixels of negative (positive) faces where n.L has the other sign than RNM's: lit from the wrong side. */
  negWrongShare: number;
  negPixels: number;
  posWrongShare: number;
  /** Mean angle (degrees) between the mapped and the geometric normal on object pixels away from the axes, and on the axis-aligned pixels. */
  steepDeg: number;
  flatDeg: number;
}

export interface NormalsData {
  /** The light's azimuth (degrees). */
  light: number;
  rows: NormalsRow[];
  cameras: string[];
}

export interface Machine {
  cpu: string;
  cores: number;
  memoryGiB: number;
  os: string;
  node: string;
  chromium: string;
}

export interface ReportData {
  options: ReportOptions;
  date: string;
  renderer: string;
  machine: Machine;
  /** Seconds the whole run took (filled in by the caller when known). */
  runtimeS?: number;
  /** 1-minute load average before and after the run: other work on the machine skews the timings. */
  load: { before: number; after: number };
  registry: { slug: string; title: string; fetches: number }[];
  /** Sampler and texture settings every view shares (lab.state() at the start). */
  settings: { texture: string; filter: string; aniso: number; scale: number };
  table: Measurement;
  /** PSNR/SSIM against the reference over textured pixels away from silhouettes, per technique. */
  tableInterior: Record<string, Region>;
  /**
   * How converged the reference is (triplanar, orbit): the reference at N/2 against the one at N,
   * over the whole image and away from silhouettes, and the same for the brute-force mode
   * (every fetch at the finest mip), with the seconds each took (N and N/2 together).
   */
  referenceConvergence: {
    n: number;
    half: number;
    psnr: number;
    ssim: number;
    interiorPsnr: number;
    seconds: number;
    /** The reference's refinement levels: pixels drawn again, at what N (empty: none needed, or refine=0). */
    refined: { n: number; pixels: number }[];
    /** Whether the reference kept unrounded levels (RGBA32F; ReferenceImage.float); absent in older data: 8-bit. */
    float?: boolean;
    brute: { psnr: number; ssim: number; interiorPsnr: number; seconds: number };
  };
  blend: BlendRow[];
  gradients: GradientsData;
  rayDiff: RayDiffData;
  tiling: TilingData;
  /** Every repetition method and blend on stones and bricks (page-repetition.ts); absent in older data. */
  repetition?: RepetitionData;
  weights: WeightsData;
  /** biplanar-adaptive against claim 4's thresholds (absent in reports from before it existed). */
  adaptive?: AdaptiveData;
  /** Normal maps on triplanar and biplanar (absent in reports from before they existed). */
  normals?: NormalsData;
  images: ReportImage[];
}

export interface ReportImage {
  file: string;
  caption: string;
}
