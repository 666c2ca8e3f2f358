// Parameters every technique shares: camera, texture scale, derivative method, view, sampler.
// Declared once here; techniques pick the ones they use (see techniques.ts).
import type { ChoiceParam, FloatParam } from './params';

/** Every debug view any technique has; the order fixes the VIEW_* codes in GLSL. */
// 'diff' is composed by the app from an A/B pair (compare=<slug>), 'noise' from the reference at N
// and N/2 (quality=reference or brute); shaders never see their codes.
// New views go last, so every earlier view keeps its code
export const VIEW_DOMAIN = ['shaded', 'mip', 'fetches', 'weights', 'cells', 'index', 'diff', 'normals', 'noise'] as const;
export type ViewName = (typeof VIEW_DOMAIN)[number];

export const viewParam = (options: readonly ViewName[]): ChoiceParam => ({
  kind: 'choice',
  group: 'view', name: 'view',
  label: 'view',
  options,
  domain: VIEW_DOMAIN,
  default: 'shaded',
  help: 'shaded image, or a debug view of mip level, fetch count, blend weights…',
});

export const camera: ChoiceParam = {
  kind: 'choice',
  group: 'camera', name: 'camera',
  label: 'camera',
  options: ['orbit', 'top'],
  domain: ['orbit', 'top', 'seam'],
  default: 'orbit',
  help: 'orbit: drag to rotate, wheel to zoom; top: orthographic view straight down on the ground',
};

export const yaw: FloatParam = { kind: 'float', group: 'camera', name: 'yaw', label: 'yaw°', min: -180, max: 180, step: 0.5, default: 35 };
export const pitch: FloatParam = { kind: 'float', group: 'camera', name: 'pitch', label: 'pitch°', min: 2, max: 89, step: 0.5, default: 16 };
export const dist: FloatParam = { kind: 'float', group: 'camera', name: 'dist', label: 'distance', min: 1.5, max: 60, step: 0.05, default: 7.5 };

export const scale: FloatParam = {
  kind: 'float',
  group: 'texture', name: 'scale',
  label: 'texture scale',
  min: 0.05,
  max: 4,
  step: 0.01,
  default: 0.5,
  help: 'texture repeats per world unit',
};

export const derivatives: ChoiceParam = {
  kind: 'choice',
  group: 'view', name: 'derivatives',
  label: 'derivatives',
  options: ['hardware', 'quad', 'analytic', 'cone'],
  default: 'analytic',
  help: 'how the pixel footprint for mip selection is found: dFdx(pos), rd+dFdx(rd), analytic ray differentials, or the pixel\'s ray cone on the tangent plane',
};

/** Sampler settings: app-side, not uniforms. */
export const filter: ChoiceParam = {
  kind: 'choice',
  group: 'texture', name: 'filter',
  label: 'filter',
  options: ['nearest', 'linear', 'mipmap'],
  default: 'mipmap',
  uniform: false,
};

export const aniso: FloatParam = {
  kind: 'float',
  group: 'texture', name: 'aniso',
  label: 'anisotropy',
  min: 1,
  max: 16,
  step: 1,
  default: 8,
  uniform: false,
  help: 'maximum anisotropy (clamped to what the GPU supports)',
};

/** Texture names under public/textures (without .png). */
export const TEXTURES = ['stones', 'uv-checker', 'noise', 'stones-normal', 'bricks'] as const;
export type TextureName = (typeof TEXTURES)[number];

export const channelParam = (channel: number, def: TextureName): ChoiceParam => ({
  kind: 'choice',
  group: 'texture',
  name: `ch${channel}`,
  label: `iChannel${channel}`,
  options: TEXTURES,
  default: def,
  uniform: false,
});

export const res: FloatParam = {
  kind: 'float',
  group: 'view', name: 'res',
  label: 'resolution scale',
  min: 0.25,
  max: 2,
  step: 0.05,
  default: 1,
  uniform: false,
  help: 'render resolution relative to the canvas size in device pixels (ignored with size=WxH)',
};

/**
 * The default frame budget: under one 60 Hz frame, so a slow GPU leaves the compositor and the page
 * room between frames. Measured on SwiftShader (2 cores, 1400x860, editor open; npm run bench,
 * typing section, BENCH_TYPING_QUERY=&budget=N): at 33 ms typing medians were 40-57 ms and five of
 * eleven techniques above 50; at 12 ms, 34-44 ms.
 */
export const DEFAULT_BUDGET_MS = 12;

export const budget: FloatParam = {
  kind: 'float',
  group: 'view',
  name: 'budget',
  label: 'frame budget (ms)',
  min: 0,
  max: 500,
  step: 1,
  default: DEFAULT_BUDGET_MS,
  uniform: false,
  help: 'while you type or drag and frames take longer than this, render at a lower resolution (refined to full when idle); 0 = always full resolution',
};

export const quality: ChoiceParam = {
  kind: 'choice',
  group: 'view',
  name: 'quality',
  label: 'quality',
  options: ['normal', 'reference', 'brute'],
  default: 'normal',
  uniform: false,
  help: 'reference: the average of N x N sub-pixel rays per pixel, each filtering its own share of the pixel (refgrid); brute: the same rays with every fetch at the finest mip level (slow; both render in strips; view=noise shows the reference\'s own error, N/2 against N)',
};

export const samples: FloatParam = {
  kind: 'float',
  group: 'view',
  name: 'samples',
  label: 'reference N (N×N rays)',
  min: 1,
  max: 16,
  step: 1,
  default: 8,
  uniform: false,
};

export const refine: FloatParam = {
  kind: 'float',
  group: 'view',
  name: 'refine',
  label: 'reference refinement levels',
  min: 0,
  max: 3,
  step: 1,
  default: 3,
  uniform: false,
  help: 'quality=reference draws again at 2N the pixels where N/2 and N disagree by 1 level or more (REFINE_THRESHOLD: unrounded 8-bit levels, any channel), then at 4N where N and 2N still disagree by 2, at 8N by 4 (a level costs 4x the rays of the one before), up to this many times (0 = plain N x N; brute force is never refined)',
};

export const refLight: ChoiceParam = {
  kind: 'choice',
  group: 'view',
  name: 'reflight',
  label: 'reference light',
  options: ['encoded', 'linear'],
  default: 'encoded',
  uniform: false,
  help: 'how quality=reference and brute average: encoded = the rays\' display-encoded colours, the texture filtered as stored (the GPU\'s way); linear = the rays\' mean in linear light and the material filtered in linear light, unbiased against brute force where fog or shading is non-linear (the horizon), ~2x the time on SwiftShader',
};

export const refGrid: ChoiceParam = {
  kind: 'choice',
  group: 'view',
  name: 'refgrid',
  label: 'reference grid',
  options: ['adaptive', 'square'],
  default: 'adaptive',
  uniform: false,
  help: 'how quality=reference lays out its N x N rays in a pixel: adaptive = N·a columns by N/a rows (a = 1/4..4, per 2x2 quad from a pilot ray\'s footprint) so each ray\'s share is about as long as wide on the surface, which filters the horizon right and cheaper; square = N x N everywhere (brute force always)',
};

export const diffGain: FloatParam = {
  kind: 'float',
  group: 'view',
  name: 'gain',
  label: 'diff gain',
  min: 1,
  max: 64,
  step: 1,
  default: 8,
  uniform: false,
  help: 'view=diff shows |A − B| × gain as a heatmap, view=noise the reference\'s |R(N/2) − R(N)| × gain',
};

/** The canvas's shape on the page; size=WxH overrides it (1:1 pixels). Not a uniform. */
export const ASPECTS = ['16:9', '4:3', '1:1', 'fill'] as const;
export const aspect: ChoiceParam = {
  kind: 'choice',
  group: 'view',
  name: 'aspect',
  label: 'canvas aspect',
  options: ASPECTS,
  default: '16:9',
  uniform: false,
  help: 'shape of the canvas on the page, as large as its column allows; fill: the whole column',
};

export const sceneParams = [camera, yaw, pitch, dist, scale, derivatives] as const;
export const measureParams = [quality, samples, refine, refLight, refGrid, diffGain] as const;
export const samplerParams = [filter, aniso, res, budget] as const;
export const layoutParams = [aspect] as const;
