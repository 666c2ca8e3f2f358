// What every registry entry is made of: the Technique shape and the helper that appends the shared
// scene, view and sampler parameters to a technique's own.
import type { Param } from '../params';
import { type ViewName, layoutParams, measureParams, samplerParams, sceneParams, viewParam } from '../scene-params';

/** What the red, green and blue of view=weights mean, where it is not the projection planes. */
export interface WeightsLegend {
  readonly title: string;
  readonly channels: readonly [string, string, string];
}

export interface Technique {
  readonly slug: string;
  readonly title: string;
  /** Path under shaders/ (user techniques: under user/, kept in the browser). */
  readonly file: string;
  /** A Shadertoy Common tab inlined before the file (imported shaders). */
  readonly common?: string;
  /** True for techniques the user imported (kept in the browser, not in the repo). */
  readonly user?: boolean;
  /** Where the technique comes from (cited in the shader header and the Shadertoy export). */
  readonly source: string;
  readonly summary: string;
  /** Texture fetches per textured pixel, as the technique is written (checked by the e2e suite). */
  readonly fetches: number;
  /**
   * Where the count varies per pixel (a branch fetches more in some places): the fewest a textured
   * pixel executes. Without it every textured pixel executes exactly `fetches`.
   */
  readonly fetchesMin?: number;
  /**
   * Where a choice parameter changes the count (normal maps add fetches): the count per option.
   * `fetches` is the count at the parameter's default.
   */
  readonly fetchesBy?: { readonly param: string; readonly counts: Readonly<Record<string, number>> };
  /** Fetch counts under other parameter values, where they differ from `fetches` (checked by the e2e suite too). */
  readonly fetchesWhen?: readonly { readonly params: Readonly<Record<string, string>>; readonly fetches: number }[];
  readonly params: readonly Param[];
  /** Views the e2e suite screenshots besides "shaded" (defaults to every view the technique has). */
  readonly baselineViews?: readonly ViewName[];
  readonly weightsLegend?: WeightsLegend;
  /**
   * A technique that draws two variants side by side in one frame (split at the middle): each
   * half's label under these parameter values; undefined where the frame is one image.
   */
  readonly halves?: (params: Readonly<Record<string, unknown>>) => readonly [string, string] | undefined;
  /** Lookup-table reads per textured pixel (counted apart from `fetches`; checked by the e2e suite). */
  readonly tableFetches?: number;
  /**
   * Channels the app fills with data computed from iChannel0's image (histogram-preserving tiling:
   * its Gaussianised texture and inverse table), rebuilt whenever that image changes.
   */
  readonly derivedChannels?: { readonly gauss: number; readonly table: number };
  /**
   * For a technique that needs data Shadertoy cannot load: the file (under shaders/) the export
   * inlines instead, its name, and why; the export header says so.
   */
  readonly shadertoyForm?: { readonly file: string; readonly name: string; readonly why: string };
}

/**
 * The same parameter list with choice `name` offering `options` (each in its domain) and, if given,
 * a different default: e.g. the seam camera preset only where an axis switch is there to frame.
 */
export function offer(params: readonly Param[], name: string, options: readonly string[], def?: string): Param[] {
  return params.map((p) => (p.name === name && p.kind === 'choice' ? { ...p, options, default: def ?? p.default } : p));
}

/** A technique's own parameters, then the shared scene, view, sampler and channel settings. */
export function withScene(own: readonly Param[], views: readonly ViewName[], channels: readonly Param[]): Param[] {
  return [...own, ...sceneParams, viewParam([...views, 'diff', 'noise']), ...measureParams, ...samplerParams, ...layoutParams, ...channels];
}
