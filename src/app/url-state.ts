// URL state: ?technique=<slug>&t=<seconds>&<param>=<value>&gui=0&size=<W>x<H>
// Parsing never throws: unknown or invalid values fall back to defaults and say so in `warnings`.
import { applyValues } from '../param-values';
import { type ParamValues, clip, defaults } from '../params';
import type { Technique } from '../techniques';

export interface Size {
  width: number;
  height: number;
}

export interface UrlState {
  technique: string;
  params: ParamValues;
  /** Fixed time: time is frozen at this value. */
  time?: number;
  gui: boolean;
  size?: Size;
  /** Technique B of an A/B comparison, validated by the app against the registry. */
  compare?: string;
  /** Divider position 0..1. */
  split?: number;
}

export interface ParsedUrl {
  state: UrlState;
  warnings: string[];
}

const RESERVED = new Set(['technique', 't', 'gui', 'size', 'compare', 'split']);
export const MAX_SIZE = 4096;

export function parseSize(raw: string): Size | undefined {
  const m = /^(\d{1,5})x(\d{1,5})$/.exec(raw.trim());
  if (!m) return undefined;
  const width = Number(m[1]);
  const height = Number(m[2]);
  if (width < 1 || height < 1 || width > MAX_SIZE || height > MAX_SIZE) return undefined;
  return { width, height };
}

/** A number as a person writes it in a URL: decimal, optionally with an exponent (not 0x10, not Infinity). */
const DECIMAL = /^\s*[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?\s*$/i;

export function parseUrl(search: string, registry: readonly Technique[], fallback: string): ParsedUrl {
  const warnings: string[] = [];
  const q = new URLSearchParams(search);
  // a key given twice: the last one counts, and the page says so
  const counts = new Map<string, number>();
  for (const [key] of q) counts.set(key, (counts.get(key) ?? 0) + 1);
  for (const [key, n] of counts) if (n > 1) warnings.push(`${clip(key)}: given ${n} times; using the last, "${clip(q.getAll(key).at(-1) ?? '')}"`);
  const get = (key: string): string | null => q.getAll(key).at(-1) ?? null;
  let slug = get('technique') ?? fallback;
  let tech = registry.find((t) => t.slug === slug);
  if (!tech) {
    warnings.push(`technique: "${clip(slug)}" does not exist; showing "${fallback}"`);
    slug = fallback;
    tech = registry.find((t) => t.slug === fallback);
  }
  const params: ParamValues = tech ? defaults(tech.params) : {};
  const state: UrlState = { technique: slug, params, gui: true };

  const t = get('t');
  if (t !== null) {
    const n = Number(t);
    if (DECIMAL.test(t) && Number.isFinite(n) && n >= 0 && n < 1e7) state.time = n;
    else warnings.push(`t: "${clip(t)}" is not a time in seconds; time runs from 0`);
  }
  const gui = get('gui');
  if (gui !== null) {
    if (gui === '0' || gui === '1') state.gui = gui === '1';
    else warnings.push(`gui: "${clip(gui)}" must be 0 or 1`);
  }
  const size = get('size');
  if (size !== null) {
    const s = parseSize(size);
    if (s) state.size = s;
    else warnings.push(`size: "${clip(size)}" is not WxH (1..${MAX_SIZE}); the canvas fills the window`);
  }

  const compare = get('compare');
  if (compare !== null && compare !== '' && compare !== 'none') {
    if (registry.some((t) => t.slug === compare)) state.compare = compare;
    else warnings.push(`compare: "${clip(compare)}" does not exist; showing ${slug} alone`);
  }
  const split = get('split');
  if (split !== null) {
    const n = Number(split);
    if (DECIMAL.test(split) && n >= 0 && n <= 1) state.split = n;
    else warnings.push(`split: "${clip(split)}" must be between 0 and 1; using 0.5`);
  }

  for (const key of counts.keys()) {
    if (RESERVED.has(key)) continue;
    const value = q.getAll(key).at(-1) ?? '';
    const p = tech?.params.find((x) => x.name === key);
    if (p?.kind === 'float' && !DECIMAL.test(value)) {
      warnings.push(`${key}: "${clip(value)}" is not a number; using ${p.default}`);
      continue;
    }
    warnings.push(...applyValues(params, { [key]: value }, { params: tech?.params ?? [], owner: slug }, { kind: 'collect' }));
  }
  return { state, warnings };
}

/** The shareable query string for a state; parameters at their default are left out. */
export function serializeUrl(state: UrlState, tech: Technique | undefined): string {
  const q = new URLSearchParams();
  q.set('technique', state.technique);
  if (state.time !== undefined) q.set('t', String(Number(state.time.toFixed(4))));
  for (const p of tech?.params ?? []) {
    const v = state.params[p.name];
    if (v !== undefined && v !== p.default) q.set(p.name, String(v));
  }
  if (state.compare) q.set('compare', state.compare);
  if (state.compare && state.split !== undefined && state.split !== 0.5) q.set('split', String(Number(state.split.toFixed(3))));
  if (!state.gui) q.set('gui', '0');
  if (state.size) q.set('size', `${state.size.width}x${state.size.height}`);
  return `?${q.toString()}`;
}
