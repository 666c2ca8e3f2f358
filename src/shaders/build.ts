// Assemble a technique's fragment shader: prelude (source string 0), the technique file with its
// includes inlined (strings 1..N), then Shadertoy's main(). Pure string code.
import type { Param } from '../params';
import { type SourceError, type SourceLookup, resolveIncludes } from './includes';
import { MAIN, MAIN_REFERENCE, buildPrelude } from './prelude';

export const PRELUDE_FILE = '<prelude>';

export interface FragmentSource {
  code: string;
  /** files[i] is source string i, as compile logs number them. */
  files: string[];
  /** Errors found before compiling (missing include, cycle). */
  errors: SourceError[];
}

export interface BuildOptions {
  /** Files inlined ahead of the entry, e.g. a Shadertoy Common tab. */
  before?: readonly string[];
  /** Shadertoy's header alone (imported shaders), without the app's own declarations. */
  plain?: boolean;
  /** The supersampled ground-truth main() instead of Shadertoy's. */
  reference?: boolean;
  /** The debug read-outs compiled in (fetch counter, weights, cells/index colours). */
  instrument?: boolean;
}

export function buildFragment(entry: string, lookup: SourceLookup, params: readonly Param[], opts: BuildOptions = {}): FragmentSource {
  const r = resolveIncludes(entry, lookup, 1, opts.before ?? []);
  const code = [buildPrelude(params, opts.plain, opts.instrument, opts.reference), r.code, `#line 1 0`, opts.reference ? MAIN_REFERENCE : MAIN].join('\n');
  return { code, files: [PRELUDE_FILE, ...r.files], errors: r.errors };
}
