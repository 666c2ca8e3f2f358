// Builds a technique's program from the current sources and keeps the LAST GOOD one: a failed
// build (missing include, cycle, compile error) only changes `errors`; the previous program keeps
// rendering. Compiled programs are cached by their source without comments (shaders/program-key.ts),
// so switching back is instant and an edit inside a comment compiles nothing.
import type { GL } from '../gl/context';
import { type PendingCompile, type ProgramInfo, abandonCompile, compileDone, compileProgram, deleteProgram, finishCompile, parallelCompile, startCompile } from '../gl/program';
import { buildFragment } from '../shaders/build';
import { parseCompileLog } from '../shaders/errors';
import type { SourceError } from '../shaders/includes';
import { VERTEX_SHADER } from '../shaders/prelude';
import { programKey } from '../shaders/program-key';
import type { Technique } from '../techniques';

const CACHE_SIZE = 16; // A, B, their reference variants, probes, a few recent switches

/** Whoever pins programs: any object or name, compared by identity. */
export type PinOwner = object | string;

/** A program was compiled (a cache miss) or deleted to make room. */
export interface ProgramEvent {
  kind: 'compile' | 'evict';
  slug: string;
  reference: boolean;
  /** The variant with the debug read-outs compiled in. */
  instrumented: boolean;
}

interface CacheEntry {
  info: ProgramInfo;
  slug: string;
  reference: boolean;
  instrumented: boolean;
}

/** Which variant of a technique to build: the reference main(), the debug read-outs compiled in. */
export interface CompileOptions {
  reference?: boolean;
  instrument?: boolean;
}

const NONE: ReadonlySet<ProgramInfo> = new Set();

export interface BuiltProgram {
  info: ProgramInfo;
  slug: string;
  code: string;
}

export interface Compiled {
  info?: ProgramInfo;
  errors: SourceError[];
  code: string;
}

/** The current program's replacement, compiling in the background (KHR_parallel_shader_compile). */
interface InFlight {
  handle: PendingCompile;
  code: string;
  files: string[];
  tech: Technique;
  opts: CompileOptions;
}

/** What poll() found: nothing pending, still compiling, the new program swapped in, or its errors. */
export type PollResult = 'idle' | 'compiling' | 'swapped' | 'failed';

export class Programs {
  current: BuiltProgram | null = null;
  /** A build of the current technique compiling in the background; `current` keeps drawing meanwhile. */
  private inFlight: InFlight | undefined;
  /** True where the context compiles in the background; else build() compiles in place, as before. */
  readonly parallel: boolean;
  errors: SourceError[] = [];
  /** Increments on every successful swap (hot reload, technique switch). */
  version = 0;
  private readonly cache = new Map<string, CacheEntry>();
  /**
   * Programs in use besides `current`, by owner (the compositor's B side and reference, a running
   * measurement): never evicted. Each owner replaces and releases only its own set, so a frame drawn
   * in the middle of a measurement cannot unpin the measurement's programs.
   */
  private readonly pins = new Map<PinOwner, ReadonlySet<ProgramInfo>>();
  private readonly memo = new WeakMap<ReadonlyMap<string, string>, Map<string, Compiled>>();

  /**
   * `version` continues from `startVersion` (a context restore makes a new Programs); `observe`
   * hears of every compilation and eviction (the page forwards them to tests; nothing else listens).
   */
  constructor(
    private readonly gl: GL,
    startVersion = 0,
    private readonly observe?: (e: ProgramEvent) => void,
  ) {
    this.version = startVersion;
    this.parallel = parallelCompile(gl);
  }

  /** A background build is still running (the page keeps showing the previous program). */
  get compiling(): boolean {
    return this.inFlight !== undefined;
  }

  /**
   * Every frame: finish a background build whose compile and link are done. 'swapped': the new
   * program is current; 'failed': `errors` has its errors and the previous program keeps running.
   */
  poll(): PollResult {
    const f = this.inFlight;
    if (!f) return 'idle';
    if (!compileDone(this.gl, f.handle)) return 'compiling';
    this.inFlight = undefined;
    const r = finishCompile(this.gl, f.handle);
    if (!r.ok) {
      this.errors = compileErrors(r, f.files, f.tech);
      return 'failed';
    }
    this.cacheCompiled(f.code, { info: r.info, slug: f.tech.slug, reference: f.opts.reference === true, instrumented: f.opts.instrument === true });
    this.errors = [];
    this.current = { info: r.info, slug: f.tech.slug, code: f.code };
    this.version++;
    return 'swapped';
  }

  /** Keep `infos` from eviction on behalf of `owner`, replacing what that owner pinned before. */
  pin(owner: PinOwner, infos: Iterable<ProgramInfo>): void {
    const next = new Set(infos);
    if (next.size === 0) this.pins.delete(owner);
    else this.pins.set(owner, next);
  }

  /** Release everything `owner` pinned. */
  unpin(owner: PinOwner): void {
    this.pins.delete(owner);
  }

  /** What `owner` has pinned (empty when nothing). */
  pinnedBy(owner: PinOwner): ReadonlySet<ProgramInfo> {
    return this.pins.get(owner) ?? NONE;
  }

  isPinned(info: ProgramInfo): boolean {
    for (const set of this.pins.values()) if (set.has(info)) return true;
    return false;
  }

  /** Build `tech` from `sources`; returns true when a new program now renders. */
  build(tech: Technique, sources: ReadonlyMap<string, string>, opts: CompileOptions = {}): boolean {
    if (this.parallel && this.current) return this.buildInBackground(tech, sources, opts);
    return this.buildNow(tech, sources, opts);
  }

  /** Compile (or find in the cache) and make current, waiting for the compile. */
  private buildNow(tech: Technique, sources: ReadonlyMap<string, string>, opts: CompileOptions): boolean {
    const r = this.compile(tech, sources, opts);
    if (!r.info) {
      this.errors = r.errors;
      return false;
    }
    this.errors = [];
    if (this.current && programKey(this.current.code) === programKey(r.code)) {
      // the same program (an edit inside a comment): nothing to swap, the source read back is the new one
      this.current = { ...this.current, code: r.code };
      return false;
    }
    this.current = { info: r.info, slug: tech.slug, code: r.code };
    this.version++;
    return true;
  }

  /**
   * With parallel compile and a program already running: a cached or failing build answers at once;
   * a new one is started in the background and poll() swaps it in. A newer build replaces one in flight.
   */
  private buildInBackground(tech: Technique, sources: ReadonlyMap<string, string>, opts: CompileOptions): boolean {
    const frag = fragmentOf(tech, sources, opts);
    if (this.inFlight && programKey(this.inFlight.code) === programKey(frag.code)) return false;
    if (this.inFlight) abandonCompile(this.gl, this.inFlight.handle);
    this.inFlight = undefined;
    const hit = this.cached(frag.code);
    if (frag.errors.length > 0 || hit) {
      // nothing to wait for: an include error or a program compiled before
      return this.buildNow(tech, sources, opts);
    }
    const handle = startCompile(this.gl, VERTEX_SHADER, frag.code);
    if ('ok' in handle) {
      this.errors = handle.ok ? [] : compileErrors(handle, frag.files, tech);
      return false;
    }
    this.inFlight = { handle, code: frag.code, files: frag.files, tech, opts };
    return false;
  }

  /**
   * Compile `tech` WITHOUT making it current (probes, the B side of a comparison, the reference):
   * shares the cache, leaves `current`, `errors` and `version` alone, returns the errors as data.
   */
  compile(tech: Technique, sources: ReadonlyMap<string, string>, opts: CompileOptions = {}): Compiled {
    // called every frame for the B side and the reference: assemble the source only when the
    // sources changed (the workspace hands out a new map then), and never for an evicted program
    let memo = this.memo.get(sources);
    if (!memo) this.memo.set(sources, (memo = new Map()));
    const key = `${tech.slug}\n${tech.file}\n${opts.reference ? 'ref' : ''}\n${opts.instrument ? 'instrumented' : ''}`;
    const seen = memo.get(key);
    if (seen && (!seen.info || this.cached(seen.code)?.info === seen.info)) return seen;
    const out = this.compileUncached(tech, sources, opts);
    memo.set(key, out);
    return out;
  }

  /** The cached program of `code`, found by its programKey (comments do not count). */
  private cached(code: string): CacheEntry | undefined {
    return this.cache.get(programKey(code));
  }

  private compileUncached(tech: Technique, sources: ReadonlyMap<string, string>, opts: CompileOptions): Compiled {
    const frag = fragmentOf(tech, sources, opts);
    if (frag.errors.length > 0) return { errors: frag.errors, code: frag.code };
    const hit = this.cached(frag.code);
    if (hit) return { info: hit.info, errors: [], code: frag.code };
    const r = compileProgram(this.gl, VERTEX_SHADER, frag.code);
    if (!r.ok) return { errors: compileErrors(r, frag.files, tech), code: frag.code };
    this.cacheCompiled(frag.code, { info: r.info, slug: tech.slug, reference: opts.reference === true, instrumented: opts.instrument === true });
    return { info: r.info, errors: [], code: frag.code };
  }

  private cacheCompiled(code: string, entry: CacheEntry): void {
    this.observe?.({ kind: 'compile', slug: entry.slug, reference: entry.reference, instrumented: entry.instrumented });
    this.remember(code, entry);
  }

  /** Cache a program; evict the oldest programs nobody uses beyond CACHE_SIZE (all in use: keep them all). */
  private remember(code: string, entry: CacheEntry): void {
    const own = programKey(code);
    this.cache.set(own, entry);
    let excess = this.cache.size - CACHE_SIZE;
    if (excess <= 0) return;
    for (const [key, old] of [...this.cache]) {
      if (excess <= 0) break;
      if (key === own || old.info === this.current?.info || this.isPinned(old.info)) continue; // the caller is about to use `code`
      this.cache.delete(key);
      deleteProgram(this.gl, old.info);
      this.observe?.({ kind: 'evict', slug: old.slug, reference: old.reference, instrumented: old.instrumented });
      excess--;
    }
  }
}

/** A failed compile as errors at file and line (the fragment log mapped through the line map). */
function compileErrors(r: { stage: string; log: string }, files: string[], tech: Technique): SourceError[] {
  const errors = r.stage === 'fragment' ? parseCompileLog(r.log, files) : [];
  return errors.length > 0 ? errors : [{ file: tech.file, line: 0, message: r.log.trim() || 'compile failed' }];
}

/** The assembled fragment source of a technique's variant (prelude, includes, main). */
function fragmentOf(tech: Technique, sources: ReadonlyMap<string, string>, opts: CompileOptions) {
  return buildFragment(tech.file, (p) => sources.get(p), tech.params, {
    before: tech.common ? [tech.common] : [],
    plain: tech.user,
    reference: opts.reference,
    instrument: opts.instrument,
  });
}
