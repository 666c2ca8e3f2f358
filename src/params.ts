// Parameter schema: every setting of a technique is declared ONCE here-shaped (name, label, range,
// default) and then flows to the GLSL uniform, the GUI control, the URL and the exports.
// Pure code: no DOM, no WebGL.

export interface FloatParam {
  readonly kind: 'float';
  readonly name: string;
  readonly label: string;
  readonly min: number;
  readonly max: number;
  readonly step: number;
  readonly default: number;
  /** false for app-side settings (sampler filter, anisotropy) that are not shader uniforms. */
  readonly uniform?: boolean;
  readonly help?: string;
  /** GUI folder; technique-specific parameters leave it out. */
  readonly group?: ParamGroup;
}

export interface ChoiceParam {
  readonly kind: 'choice';
  readonly name: string;
  readonly label: string;
  /** The options this technique offers (GUI, URL validation). */
  readonly options: readonly string[];
  /** The full ordered list that fixes each option's integer code and GLSL define. Defaults to options. */
  readonly domain?: readonly string[];
  readonly default: string;
  readonly uniform?: boolean;
  readonly help?: string;
  /** GUI folder; technique-specific parameters leave it out. */
  readonly group?: ParamGroup;
}

export type ParamGroup = 'camera' | 'view' | 'texture';
export type Param = FloatParam | ChoiceParam;
export type ParamValue = number | string;
export type ParamValues = Record<string, ParamValue>;

export interface Coerced {
  value: ParamValue;
  warning?: string;
}

export const isUniform = (p: Param): boolean => p.uniform !== false;
export const uniformName = (p: Param): string => `u_${p.name}`;
export const domainOf = (p: ChoiceParam): readonly string[] => p.domain ?? p.options;

/** GLSL define for one option of a choice, e.g. view/mip -> VIEW_MIP. */
export function choiceDefine(p: ChoiceParam, option: string): string {
  return `${p.name}_${option}`.toUpperCase().replace(/[^A-Z0-9]/g, '_');
}

/** The integer a choice's uniform carries: the option's index in the domain. */
export function choiceCode(p: ChoiceParam, option: string): number {
  return domainOf(p).indexOf(option);
}

/**
 * Validate a value from any untrusted source (URL, console, import). Out-of-range numbers are
 * clamped, junk falls back to the default; either way a human-readable warning says what happened.
 */
export function coerce(p: Param, raw: unknown): Coerced {
  if (p.kind === 'choice') {
    const s = typeof raw === 'string' ? raw : String(raw);
    if (p.options.includes(s)) return { value: s };
    return {
      value: p.default,
      warning: `${p.name}: "${clip(s)}" is not one of ${p.options.join(' | ')}; using "${p.default}"`,
    };
  }
  const n = typeof raw === 'number' ? raw : typeof raw === 'string' && raw.trim() !== '' ? Number(raw) : NaN;
  if (!Number.isFinite(n)) {
    return { value: p.default, warning: `${p.name}: "${clip(String(raw))}" is not a number; using ${p.default}` };
  }
  if (n < p.min || n > p.max) {
    const c = Math.min(p.max, Math.max(p.min, n));
    return { value: c, warning: `${p.name}: ${n} is outside ${p.min}..${p.max}; clamped to ${c}` };
  }
  return { value: n };
}

/** Defaults for a parameter list. */
export function defaults(params: readonly Param[]): ParamValues {
  const out: ParamValues = {};
  for (const p of params) out[p.name] = p.default;
  return out;
}

/**
 * Values for a technique's parameter list: keep every current value the list also has (so shared
 * settings survive a technique switch), default the rest. `from`: the parameter list the current
 * values belong to. Channels past iChannel0 carry over only where both lists give them the same
 * default, that is the same role: triplanar's normal map is not tiling-virtual's index texture.
 * iChannel0, the material, always carries (a loaded image stays on).
 */
export function carryOver(params: readonly Param[], current: ParamValues, from?: readonly Param[]): ParamValues {
  const out: ParamValues = {};
  for (const p of params) {
    const other = from && /^ch[1-9]$/.test(p.name) ? from.find((q) => q.name === p.name) : undefined;
    if (from && other?.default !== undefined && other.default !== p.default) {
      out[p.name] = p.default;
      continue;
    }
    const v = current[p.name];
    out[p.name] = v !== undefined && coerce(p, v).warning === undefined ? v : p.default;
  }
  return out;
}

/** The uniform value of a parameter: floats as they are, choices as their integer code. */
export function uniformValue(p: Param, v: ParamValue): number {
  if (p.kind === 'float') return typeof v === 'number' ? v : p.default;
  const code = choiceCode(p, String(v));
  return code >= 0 ? code : choiceCode(p, p.default);
}

/** A GLSL float literal that always has a decimal point. */
export function glslFloat(v: number): string {
  const s = Number.isInteger(v) ? v.toFixed(1) : String(v);
  return s.includes('e') ? v.toFixed(8) : s;
}

/** Untrusted input quoted in a warning, cut to a readable length. */
export const clip = (s: string): string => (s.length > 40 ? `${s.slice(0, 40)}…` : s);
