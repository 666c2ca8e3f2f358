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

const CACHE_SIZE = 16; // A, B, their reference variants, probes, a few recent switches

export interface BuiltProgram {
  info: twgl.ProgramInfo;
  slug: string;
  code: string;
}

export interface Compiled {
  info?: twgl.ProgramInfo;
  errors: SourceError[];
  code: string;
}

export class Programs {
  current: BuiltProgram | null = null;
  errors: SourceError[] = [];
  /** Increments on every successful swap (hot reload, technique switch). */
  version = 0;
  private readonly cache = new Map<string, twgl.ProgramInfo>();
  /** Programs in use besides `current` (the B side, the reference): never evicted. */
  pinned: ReadonlySet<twgl.ProgramInfo> = new Set();
  private readonly memo = new WeakMap<ReadonlyMap<string, string>, Map<string, Compiled>>();

  /** `version` continues from `startVersion` (a context restore makes a new Programs). */
  constructor(
    private readonly gl: GL,
    startVersion = 0,
  ) {
    this.version = startVersion;
  }

  /** Build `tech` from `sources`; returns true when a new program now renders. */
  build(tech: Technique, sources: ReadonlyMap<string, string>): boolean {
    const r = this.compile(tech, sources);
    if (!r.info) {
      this.errors = r.errors;
      return false;
    }
    this.errors = [];
    if (this.current?.code === r.code) return false;
    this.current = { info: r.info, slug: tech.slug, code: r.code };
    this.version++;
    return true;
  }

  /**
   * Compile `tech` WITHOUT making it current (probes, the B side of a comparison, the reference):
   * shares the cache, leaves `current`, `errors` and `version` alone, returns the errors as data.
   */
  compile(tech: Technique, sources: ReadonlyMap<string, string>, opts: { reference?: boolean } = {}): Compiled {
    // called every frame for the B side and the reference: assemble the source only when the
    // sources changed (the workspace hands out a new map then), and never for an evicted program
    let memo = this.memo.get(sources);
    if (!memo) this.memo.set(sources, (memo = new Map()));
    const key = `${tech.slug}\n${tech.file}\n${opts.reference ? 'ref' : ''}`;
    const seen = memo.get(key);
    if (seen && (!seen.info || this.cache.get(seen.code) === seen.info)) return seen;
    const out = this.compileUncached(tech, sources, opts);
    memo.set(key, out);
    return out;
  }

  private compileUncached(tech: Technique, sources: ReadonlyMap<string, string>, opts: { reference?: boolean }): Compiled {
    const frag = buildFragment(tech.file, (p) => sources.get(p), tech.params, {
      before: tech.common ? [tech.common] : [],
      plain: tech.user,
      reference: opts.reference,
    });
    if (frag.errors.length > 0) return { errors: frag.errors, code: frag.code };
    const hit = this.cache.get(frag.code);
    if (hit) return { info: hit, errors: [], code: frag.code };
    const r = compileProgram(this.gl, VERTEX_SHADER, frag.code);
    if (!r.ok) {
      const errors = r.stage === 'fragment' ? parseCompileLog(r.log, frag.files) : [];
      return { errors: errors.length > 0 ? errors : [{ file: tech.file, line: 0, message: r.log.trim() || 'compile failed' }], code: frag.code };
    }
    this.remember(frag.code, r.info);
    return { info: r.info, errors: [], code: frag.code };
  }

  private remember(code: string, info: twgl.ProgramInfo): void {
    this.cache.set(code, info);
    while (this.cache.size > CACHE_SIZE) {
      const [oldest, old] = this.cache.entries().next().value as [string, twgl.ProgramInfo];
      if (old === this.current?.info || this.pinned.has(old)) {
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
