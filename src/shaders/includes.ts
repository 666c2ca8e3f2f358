// #include resolution with a line map. Pure string code: no DOM, no WebGL.
//
// `#include "relative/path.glsl"` is resolved against the including file's folder; each file is
// inlined once (later includes of it are no-ops), a file that includes itself through any chain
// is a cycle, and a missing file is an error at the including file and line.
//
// Every inlined chunk is preceded by `#line <n> <fileIndex>` so the GLSL compiler itself reports
// errors as "<fileIndex>:<line>", which errors.ts maps back to the original file.

export interface SourceError {
  file: string;
  line: number;
  message: string;
}

export interface Resolved {
  /** The assembled code, with #line directives. */
  code: string;
  /** files[i] is the file the compiler calls source string i + firstIndex. */
  files: string[];
  /**
   * depths[i]: the fewest includes between the entry (or a `before` file) and files[i]: 0 for those,
   * 1 for what they include themselves, even where a library file included it first.
   */
  depths: number[];
  errors: SourceError[];
}

export type SourceLookup = (path: string) => string | undefined;

const INCLUDE = /^\s*#\s*include\s+(.*)$/;
const QUOTED = /^"([^"]+)"\s*(\/\/.*)?$/;

/** Join a relative include path onto the folder of `from`; null when it escapes the root. */
export function joinPath(from: string, rel: string): string | null {
  const parts = rel.startsWith('/') ? [] : from.split('/').slice(0, -1);
  for (const seg of rel.split('/')) {
    if (seg === '' || seg === '.') continue;
    if (seg === '..') {
      if (parts.length === 0) return null;
      parts.pop();
    } else parts.push(seg);
  }
  return parts.join('/');
}

/**
 * Resolve `entry` and everything it includes. `firstIndex` is the source-string number the first
 * file gets (the prelude before it is string 0). `before` are files inlined ahead of the entry
 * (a Shadertoy Common tab), sharing its each-file-once set.
 */
export function resolveIncludes(entry: string, lookup: SourceLookup, firstIndex = 1, before: readonly string[] = []): Resolved {
  const files: string[] = [];
  const depthOf = new Map<string, number>();
  const reached = (file: string, depth: number): void => {
    depthOf.set(file, Math.min(depthOf.get(file) ?? depth, depth));
  };
  const errors: SourceError[] = [];
  const done = new Set<string>();
  const stack: string[] = [];
  const out: string[] = [];

  const visit = (file: string): void => {
    const text = lookup(file);
    if (text === undefined) return; // reported by the caller, which knows the including line
    const index = files.length + firstIndex;
    files.push(file);
    reached(file, stack.length);
    done.add(file);
    stack.push(file);
    out.push(`#line 1 ${index}`);
    const lines = text.split(/\r?\n/);
    lines.forEach((line, i) => {
      const m = INCLUDE.exec(line);
      if (!m) {
        out.push(line);
        return;
      }
      const where = { file, line: i + 1 };
      const q = QUOTED.exec((m[1] ?? '').trim());
      const target = q?.[1] !== undefined ? joinPath(file, q[1]) : null;
      if (!q) {
        errors.push({ ...where, message: `malformed #include: expected #include "path.glsl"` });
      } else if (target === null) {
        errors.push({ ...where, message: `#include "${q[1]}" points outside shaders/` });
      } else if (stack.includes(target)) {
        const chain = [...stack.slice(stack.indexOf(target)), target].join(' -> ');
        errors.push({ ...where, message: `#include cycle: ${chain}` });
      } else if (done.has(target)) {
        reached(target, stack.length);
      } else {
        if (lookup(target) === undefined) {
          errors.push({ ...where, message: `#include "${q[1]}": file not found (${target})` });
        } else {
          visit(target);
        }
      }
      // the include line itself becomes a blank line; resume numbering after it
      out.push(`#line ${i + 2} ${index}`);
    });
    stack.pop();
  };

  for (const file of [...before, entry]) {
    if (lookup(file) === undefined) errors.push({ file, line: 0, message: `shader file not found: ${file}` });
    else if (!done.has(file)) visit(file);
  }
  return { code: out.join('\n'), files, depths: files.map((f) => depthOf.get(f) ?? 0), errors };
}
