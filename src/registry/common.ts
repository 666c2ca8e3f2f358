// What every registry entry is made of: the Technique shape and the helper that appends the shared
// scene, view and sampler parameters to a technique's own.
import type { Param } from '../params';
import { type ViewName, samplerParams, sceneParams, viewParam } from '../scene-params';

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
  /** Views the e2e suite screenshots besides "shaded" (defaults to every view the technique has). */
  readonly baselineViews?: readonly ViewName[];
}

/** A technique's own parameters, then the shared scene, view, sampler and channel settings. */
export function withScene(own: readonly Param[], views: readonly ViewName[], channels: readonly Param[]): Param[] {
  return [...own, ...sceneParams, viewParam(views), ...samplerParams, ...channels];
}
