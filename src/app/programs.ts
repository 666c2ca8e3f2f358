// Builds a technique's program from the current sources and keeps the LAST GOOD one: a failed
// build (missing include, cycle, compile error) only changes `errors`; the previous program keeps
// rendering. Compiled programs are cached by their exact source so switching back is instant.
import type * as twgl from 'twgl.js';
import type { GL } from '../gl/context';
import { compileProgram, deleteProgram } from '../gl/program';
import { buildFragment } from '../shaders/build';
import { parseCompileLog } from '../shaders/errors';
import type { SourceError } from '../shaders/includes';
import { VERTEX_SHADER } from '../shaders/prelude';
import type { Technique } from '../techniques';

const CACHE_SIZE = 8;

export interface BuiltProgram {
  info: twgl.ProgramInfo;
  slug: string;
  code: string;
}

export class Programs {
  current: BuiltProgram | null = null;
  errors: SourceError[] = [];
  /** Increments on every successful swap (hot reload, technique switch). */
  version = 0;
  private readonly cache = new Map<string, twgl.ProgramInfo>();

  constructor(private readonly gl: GL) {}

  /** Build `tech` from `sources`; returns true when a new program now renders. */
  build(tech: Technique, sources: ReadonlyMap<string, string>): boolean {
    const frag = buildFragment(tech.file, (p) => sources.get(p), tech.params, { before: tech.common ? [tech.common] : [], plain: tech.user });
    if (frag.errors.length > 0) {
      this.errors = frag.errors;
      return false;
    }
    if (this.current?.code === frag.code) {
      this.errors = [];
      return false;
    }
    let info = this.cache.get(frag.code);
    if (!info) {
      const r = compileProgram(this.gl, VERTEX_SHADER, frag.code);
      if (!r.ok) {
        this.errors =
          r.stage === 'fragment'
            ? parseCompileLog(r.log, frag.files)
            : [{ file: `<${r.stage}>`, line: 0, message: r.log.trim() }];
        if (this.errors.length === 0) this.errors = [{ file: tech.file, line: 0, message: r.log.trim() || 'compile failed' }];
        return false;
      }
      info = r.info;
      this.remember(frag.code, info);
    }
    this.errors = [];
    this.current = { info, slug: tech.slug, code: frag.code };
    this.version++;
    return true;
  }

  /**
   * Compile `tech` WITHOUT making it current (lab.probe's hidden shaders): shares the cache, leaves
   * `current`, `errors` and `version` alone, and returns the errors as data.
   */
  compile(tech: Technique, sources: ReadonlyMap<string, string>): { info?: twgl.ProgramInfo; errors: SourceError[] } {
    const frag = buildFragment(tech.file, (p) => sources.get(p), tech.params, { before: tech.common ? [tech.common] : [], plain: tech.user });
    if (frag.errors.length > 0) return { errors: frag.errors };
    const hit = this.cache.get(frag.code);
    if (hit) return { info: hit, errors: [] };
    const r = compileProgram(this.gl, VERTEX_SHADER, frag.code);
    if (!r.ok) {
      const errors = r.stage === 'fragment' ? parseCompileLog(r.log, frag.files) : [];
      return { errors: errors.length > 0 ? errors : [{ file: tech.file, line: 0, message: r.log.trim() || 'compile failed' }] };
    }
    this.remember(frag.code, r.info);
    return { info: r.info, errors: [] };
  }

  private remember(code: string, info: twgl.ProgramInfo): void {
    this.cache.set(code, info);
    while (this.cache.size > CACHE_SIZE) {
      const [oldest, old] = this.cache.entries().next().value as [string, twgl.ProgramInfo];
      if (old === this.current?.info) {
        // never evict the running program: move it to the back instead
        this.cache.delete(oldest);
        this.cache.set(oldest, old);
        continue;
      }
      this.cache.delete(oldest);
      deleteProgram(this.gl, old);
    }
  }
}
