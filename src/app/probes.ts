// Rendering a probe (registry/probes.ts) offscreen: the current state's shared settings (camera,
// view, scale, sampler, channels) carried over, then the caller's values, through the same
// validation as any parameter. The running program and the canvas are left untouched.
import { applyValues } from '../param-values';
import { type Param, type ParamValues, carryOver } from '../params';
import { findProbe } from '../registry/probes';
import type { SourceError } from '../shaders/includes';
import type { ProgramRun } from './program-run';
import type { Programs } from './programs';

/** What a probe render uses of the running page. */
export interface ProbeHost {
  programs: Pick<Programs, 'compile'>;
  sources(): ReadonlyMap<string, string>;
  /** The current values, whose shared settings the probe takes over, and the list they belong to. */
  params(): ParamValues;
  paramList(): readonly Param[];
  size(): { width: number; height: number };
  renderOffscreen(overrides: Record<string, unknown>, run: ProgramRun): Uint8Array | undefined;
}

export interface ProbeResult {
  width: number;
  height: number;
  /** RGBA8, rows bottom-up (GL order); empty when the probe could not run. */
  data: Uint8Array;
  errors: SourceError[];
  warnings: string[];
}

export function renderProbe(host: ProbeHost, slug: string, values: Record<string, unknown> = {}): ProbeResult {
  const { width, height } = host.size();
  const fail = (message: string, errors: SourceError[] = []): ProbeResult => ({
    width,
    height,
    data: new Uint8Array(0),
    errors: errors.length > 0 ? errors : [{ file: `<probe ${slug}>`, line: 0, message }],
    warnings: [],
  });
  const tech = findProbe(slug);
  if (!tech) return fail(`probe "${slug}" does not exist`);
  // probes read the debug read-outs (fetch counts, blend weights): always the instrumented variant
  const built = host.programs.compile(tech, host.sources(), { instrument: true });
  if (!built.info) return fail('compile failed', built.errors);
  const params = carryOver(tech.params, host.params(), host.paramList());
  const warnings = applyValues(params, values, { params: tech.params, owner: `probe ${slug}` }, { kind: 'collect' });
  const data = host.renderOffscreen({}, { info: built.info, tech, params });
  return data ? { width, height, data, errors: [], warnings } : fail('nothing to draw');
}
