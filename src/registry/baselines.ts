// Baselines for measurements: not techniques a user picks, but what costs are measured against.
import { channelParam } from '../scene-params';
import { type Technique, withScene } from './common';

/** The scene with no texturing at all (0 fetches): the floor of every technique's GPU time. */
export const UNTEXTURED: Technique = {
  slug: 'untextured',
  title: 'Scene without texturing',
  file: 'probes/untextured.glsl',
  source: 'https://iquilezles.org/articles/filteringrm',
  summary: 'The shared scene with a constant albedo: trace, footprint and lighting, no fetch.',
  fetches: 0,
  params: withScene([], ['shaded'], [channelParam(0, 'stones')]),
};

/** The one-fetch plain-repeat technique the report's relative costs use. */
export const ONE_FETCH_BASELINE = 'tiling-repeat';
