// Seeded fuzz generators shared by the Node unit tests (tests/fuzz/*.test.ts) and the browser
// fuzz spec (e2e/fuzz.spec.ts): a deterministic PRNG and mutators for strings, bytes and JSON.
// The same seed always gives the same cases, so a failure names its seed and index and reproduces.
// Pure code: no DOM, no Node APIs.

export interface Rng {
  /** Uniform in [0, 1). */
  next(): number;
  /** Integer in [0, n). */
  int(n: number): number;
  pick<T>(xs: readonly T[]): T;
  chance(p: number): boolean;
}

/** mulberry32: tiny, fast, and good enough to spread cases; not for cryptography. */
export function rng(seed: number): Rng {
  let a = seed >>> 0;
  const next = (): number => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  const int = (n: number): number => Math.floor(next() * n);
  return {
    next,
    int,
    pick: <T>(xs: readonly T[]): T => {
      if (xs.length === 0) throw new Error('pick from an empty list');
      return xs[int(xs.length)] as T;
    },
    chance: (p) => next() < p,
  };
}

/** Markup and script that must only ever appear as text. Each sets window.__pwned if it runs. */
export const MARKUP = [
  '<img src=x onerror="window.__pwned=1;alert(1)">',
  '<script>window.__pwned=2;alert(2)</script>',
  '<svg onload="window.__pwned=3">',
  '"><iframe src="javascript:window.__pwned=4">',
  "'><b onmouseover=window.__pwned=5>x</b>",
  'javascript:window.__pwned=6',
] as const;

/** Numbers at and past every limit a parser might have. */
export const HUGE = [
  '1e308', '1e309', '-1e309', '9007199254740993', '-9007199254740993', '4294967296', '2147483648', '-2147483649',
  '5e-324', 'NaN', 'Infinity', '-Infinity', '-0', '0x7fffffff', '0b1', '1_000', ' 5 ', '99999x99999', '4097x1', '1x0',
  '9'.repeat(400), '0.' + '0'.repeat(300) + '1',
] as const;

/** Strings that trip up text handling: controls, surrogates, direction marks, separators, names of built-ins. */
export const ODD = [
  '', ' ', '\u0000', '\uFFFF', '\uFEFF', '\uD800', '\uDC00x', '\u202E', '\u2028', '\u2029', '\r', '\r\n', '\t',
  '𝕏🎨', 'é', 'ﬁ', 'İ', '%', '%%', '%E0%A4%A', '%00', '%2e%2e%2f', '../', '..\\', '/etc/passwd', '\\\\server\\share',
  '__proto__', 'constructor', 'prototype', 'toString', 'hasOwnProperty', 'null', 'undefined', 'true', '[]', '{}',
  '${x}', '{{x}}', '&amp;', '&#60;', '#', '?', '&', '=',
] as const;

export const HOSTILE: readonly string[] = [...MARKUP, ...HUGE, ...ODD];

const randomChar = (r: Rng): string => {
  switch (r.int(4)) {
    case 0:
      return String.fromCharCode(32 + r.int(95)); // printable ASCII
    case 1:
      return String.fromCharCode(r.int(32)); // control
    case 2:
      return String.fromCharCode(r.int(0x10000)); // any BMP unit, lone surrogates included
    default:
      return String.fromCodePoint(0x10000 + r.int(0xfffff)); // astral
  }
};

/** One random edit of a string: bit flip, cut, truncate, duplicate, or insert/replace with hostile text. */
export function mutateString(r: Rng, s: string): string {
  const at = r.int(s.length + 1);
  const span = 1 + r.int(Math.max(1, Math.min(64, s.length)));
  switch (r.int(9)) {
    case 0: {
      if (s.length === 0) return randomChar(r);
      const c = s.charCodeAt(Math.min(at, s.length - 1)) ^ (1 << r.int(16));
      return s.slice(0, at) + String.fromCharCode(c) + s.slice(at + 1);
    }
    case 1:
      return s.slice(0, at) + s.slice(at + span);
    case 2:
      return s.slice(0, at);
    case 3:
      return s.slice(0, at) + s.slice(at, at + span).repeat(2 + r.int(50)) + s.slice(at + span);
    case 4:
      return s.slice(0, at) + r.pick(HOSTILE) + s.slice(at);
    case 5:
      return r.pick(HOSTILE);
    case 6:
      return s.slice(0, at) + Array.from({ length: 1 + r.int(8) }, () => randomChar(r)).join('') + s.slice(at);
    case 7:
      return s.slice(0, at) + r.pick(HUGE) + s.slice(at + span);
    default:
      return s.toUpperCase();
  }
}

/** `n` random edits in a row. */
export function mutateStringN(r: Rng, s: string, n: number): string {
  let out = s;
  for (let i = 0; i < n; i++) out = mutateString(r, out);
  return out;
}

/** One random edit of bytes: bit flips, truncation, a duplicated or deleted chunk, junk, a field set to an extreme. */
export function mutateBytes(r: Rng, b: Uint8Array): Uint8Array {
  const at = r.int(b.length + 1);
  const span = 1 + r.int(Math.max(1, Math.min(256, b.length)));
  const out = (parts: Uint8Array[]): Uint8Array => {
    const u = new Uint8Array(parts.reduce((n, p) => n + p.length, 0));
    let o = 0;
    for (const p of parts) {
      u.set(p, o);
      o += p.length;
    }
    return u;
  };
  switch (r.int(7)) {
    case 0: {
      const c = b.slice();
      for (let i = 0, n = 1 + r.int(8); i < n && c.length > 0; i++) {
        const j = r.int(c.length);
        c[j] = (c[j] ?? 0) ^ (1 << r.int(8));
      }
      return c;
    }
    case 1:
      return b.slice(0, at);
    case 2:
      return out([b.subarray(0, at), b.subarray(at, at + span), b.subarray(at)]);
    case 3:
      return out([b.subarray(0, at), b.subarray(at + span)]);
    case 4:
      return out([b.subarray(0, at), Uint8Array.from({ length: 1 + r.int(64) }, () => r.int(256)), b.subarray(at)]);
    case 5: {
      // a 32-bit big-endian field (PNG lengths, sizes) set to an extreme
      const c = b.slice();
      const v = r.pick([0, 1, 0x7fffffff, 0x80000000, 0xffffffff, 0x10000, 0x4001]);
      for (let k = 0; k < 4 && at + k < c.length; k++) c[at + k] = (v >>> (24 - 8 * k)) & 0xff;
      return c;
    }
    default: {
      const c = b.slice();
      c.fill(r.chance(0.5) ? 0 : 0xff, at, at + span);
      return c;
    }
  }
}

export type Json = null | boolean | number | string | Json[] | { [k: string]: Json };

/** A value nested `depth` levels deep, as JSON text (built as text: no recursion limit). */
export function deepJson(depth: number, kind: 'array' | 'object'): string {
  return kind === 'array' ? `${'['.repeat(depth)}1${']'.repeat(depth)}` : `${'{"a":'.repeat(depth)}1${'}'.repeat(depth)}`;
}

/** A value of a random wrong type (or a hostile string or an extreme number). */
export function wrongValue(r: Rng): Json {
  switch (r.int(9)) {
    case 0:
      return null;
    case 1:
      return r.chance(0.5);
    case 2:
      return r.pick([0, -1, 1e308, -1e308, 2 ** 53 + 1, 0.5, 4, 9]);
    case 3:
      return r.pick(HOSTILE);
    case 4:
      return [];
    case 5:
      return {};
    case 6:
      return [r.pick(HOSTILE), null, 7];
    case 7:
      return JSON.parse(`{"__proto__":${JSON.stringify(r.pick(HOSTILE))},"constructor":1}`) as Json; // own keys, as JSON.parse makes them
    default:
      return 'x'.repeat(1 + r.int(5000));
  }
}

/** Every [parent, key] of a JSON value, for picking a node to change. */
function slots(v: Json, out: [Json[] | Record<string, Json>, string | number][] = [], depth = 0): typeof out {
  if (depth > 40 || v === null || typeof v !== 'object') return out;
  if (Array.isArray(v)) v.forEach((x, i) => (out.push([v, i]), slots(x, out, depth + 1)));
  else for (const k of Object.keys(v)) out.push([v, k]), slots(v[k] as Json, out, depth + 1);
  return out;
}

/** A copy of `v` with one node changed: a wrong type, a mutated string, a deleted key, a duplicate. */
export function mutateJson(r: Rng, v: Json): Json {
  const copy = JSON.parse(JSON.stringify(v)) as Json;
  const all = slots(copy);
  if (all.length === 0) return wrongValue(r);
  const [parent, key] = r.pick(all);
  const get = (): Json => (Array.isArray(parent) ? parent[key as number] : parent[key as string]) as Json;
  const set = (x: Json): void => {
    if (Array.isArray(parent)) parent[key as number] = x;
    else parent[key as string] = x;
  };
  const cur = get();
  switch (r.int(6)) {
    case 0:
      set(wrongValue(r));
      break;
    case 1:
      if (typeof cur === 'string') set(mutateStringN(r, cur, 1 + r.int(3)));
      else set(wrongValue(r));
      break;
    case 2:
      if (Array.isArray(parent)) parent.splice(key as number, 1);
      else delete parent[key as string];
      break;
    case 3:
      if (Array.isArray(parent)) parent.splice(key as number, 0, ...Array.from({ length: 1 + r.int(20) }, () => cur));
      else parent[`${String(key)}${r.pick(['', ' ', '\u0000', '_'])}`] = cur;
      break;
    case 4:
      set(JSON.parse(deepJson(1 + r.int(200), r.chance(0.5) ? 'array' : 'object')) as Json);
      break;
    default:
      if (typeof cur === 'string') set(`${cur}${r.pick(MARKUP)}`);
      else set(typeof cur === 'number' ? -cur * 1e300 : [cur]);
  }
  return copy;
}
