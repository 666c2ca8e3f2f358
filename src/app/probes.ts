// Rendering a probe (registry/probes.ts) offscreen: the current state's shared settings (camera,
// view, scale, sampler, channels) carried over, then the caller's values, through the same
// validation as any parameter. The running program and the canvas are left untouched.
import { carryOver, coerce } from '../params';
import { findProbe } from '../registry/probes';
import type { SourceError } from '../shaders/includes';
import type { App } from './app';

export interface ProbeResult {
  width: number;
  height: number;
  /** RGBA8, rows bottom-up (GL order); empty when the probe could not run. */
  data: Uint8Array;
  errors: SourceError[];
  warnings: string[];
}

export function renderProbe(app: App, slug: string, values: Record<string, unknown> = {}): ProbeResult {
  const { width, height } = app.canvas;
  const fail = (message: string, errors: SourceError[] = []): ProbeResult => ({
    width,
    height,
    data: new Uint8Array(0),
    errors: errors.length > 0 ? errors : [{ file: `<probe ${slug}>`, line: 0, message }],
    warnings: [],
  });
  const tech = findProbe(slug);
  if (!tech) return fail(`probe "${slug}" does not exist`);
  const built = app.programs.compile(tech, app.workspace.sources());
  if (!built.info) return fail('compile failed', built.errors);
  const params = carryOver(tech.params, app.params);
  const warnings: string[] = [];
  for (const [name, raw] of Object.entries(values)) {
    const p = tech.params.find((x) => x.name === name);
    if (!p) {
      warnings.push(`"${name}" is not a parameter of probe ${slug}; ignored`);
      continue;
    }
    const c = coerce(p, raw);
    if (c.warning) warnings.push(c.warning);
    params[name] = c.value;
  }
  const data = app.renderOffscreen({}, { info: built.info, tech, params });
  return data ? { width, height, data, errors: [], warnings } : fail('nothing to draw');
}
