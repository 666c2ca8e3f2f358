// Shared by the report's in-page modules (page*.ts): showing a state, probes, the scene-axes keys,
// the references the cost table rendered (reused when a later section asks for the same state).
import type { Lab } from '../app/lab-api';
import type { ReferenceImage } from '../app/reference';
import { formatError } from '../shaders/errors';
import { type Mask, and, channel, dilate, edgeMask, maskOf, not } from '../../e2e/images';
import { PROGRESS_PREFIX } from './types';

export interface Img {
  width: number;
  height: number;
  data: Uint8Array;
}

/** A progress line of a long step: the report's CLI prints it (driver.ts reads the page's console). */
export function progress(line: string): void {
  console.info(`${PROGRESS_PREFIX}${line}`);
}

/** Show a technique with these parameters (over a fixed view) and return the canvas. */
export async function show(lab: Lab, technique: string, params: Record<string, unknown>): Promise<Img> {
  await lab.set({ technique, params });
  const errors = lab.errors();
  if (errors[0]) throw new Error(`${technique}: ${formatError(errors[0])}`);
  return lab.pixels();
}

export function probe(lab: Lab, slug: string, params: Record<string, unknown> = {}): Img {
  const r = lab.probe(slug, params);
  if (r.errors.length > 0) throw new Error(`probe ${slug}: ${r.errors[0]?.message}`);
  return r;
}

/** Object id of the sphere in the scene-axes probe (shaders/lib/scene/sdf.glsl). */
export const ID_SPHERE = 2;

/**
 * Per-pixel keys of the scene-axes probe: biplanar (major, median) code, object id, axis-aligned
 * normal (max |n| > 0.9999), exactly axis-aligned normal (> 0.999999: below a colour level).
 */
export function axes(lab: Lab): { planes: Uint8Array; id: Uint8Array; aligned: Mask; exact: Mask; textured: Mask } {
  const img = probe(lab, 'scene-axes');
  const id = channel(img, 1);
  return { planes: channel(img, 0), id, aligned: maskOf(channel(img, 2), (v) => v > 127), exact: maskOf(channel(img, 2), (v) => v > 223), textured: maskOf(id, (v) => v > 0) };
}

/** A reference image and, for its noise floor, the same reference at N/2: unrounded levels (ReferenceImage.levels). */
export interface Ref {
  data: Float32Array;
  half?: Float32Array;
}

/** A reference the table rendered: the parameters it was rendered with, the whole image, and how long it took to render. */
export interface TableReference {
  key: string;
  image: ReferenceImage;
  seconds: number;
}

/** References the table rendered, by technique. */
export const references = new Map<string, TableReference>();
export const paramKey = (p: Readonly<Record<string, unknown>>): string => JSON.stringify(Object.entries(p).sort(([a], [b]) => a.localeCompare(b)));

/**
 * The table's reference of the current state, if it rendered exactly this one. Not under
 * quality=brute: the table then draws it unrefined (refineLevels), where lab.reference() refines.
 */
export function tableReference(lab: Lab): TableReference | undefined {
  const s = lab.state();
  const hit = references.get(s.technique);
  return hit && s.params.quality !== 'brute' && hit.key === paramKey(s.params) ? hit : undefined;
}

/** The reference of the current state: the table's if it rendered exactly this one, else a new one. */
export async function reference(lab: Lab): Promise<Ref> {
  const r = tableReference(lab)?.image ?? (await lab.reference());
  return { data: r.levels, half: r.noise?.levels };
}

/** Textured pixels away from every object-id edge: where only texture filtering can differ from the reference. */
export function interiorMask(lab: Lab, w: number, h: number): Mask {
  const ax = axes(lab);
  return and(ax.textured, not(dilate(edgeMask(ax.id, w, h), w, h, 1)));
}

/** RGBA8 rows bottom-up (GL) as a PNG data URL, through a 2D canvas. */
export function pngDataUrl(data: Uint8Array, width: number, height: number): string {
  const c = document.createElement('canvas');
  c.width = width;
  c.height = height;
  const rows = new Uint8ClampedArray(data.length);
  const stride = width * 4;
  for (let y = 0; y < height; y++) rows.set(data.subarray((height - 1 - y) * stride, (height - y) * stride), y * stride);
  c.getContext('2d')?.putImageData(new ImageData(rows, width, height), 0, 0);
  return c.toDataURL('image/png');
}

export { levelMismatch } from '../../e2e/images';
