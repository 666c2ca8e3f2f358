// The registry and the shaders cannot drift apart: for every technique and probe, every uniform and
// every option define its files read is declared by the prelude built from ITS parameter list, every
// parameter it declares is read, each choice's options are handled, each debug view it offers is
// written, and the fetch count its header states is the registry's. A renamed parameter or option
// fails here, before any browser runs: an #ifdef on a define nobody declares would otherwise compile
// out silently.
import { describe, expect, it } from 'vitest';
import { type ChoiceParam, choiceDefine, defaults, isUniform, uniformName } from '../src/params';
import { PROBES } from '../src/registry/probes';
import { resolveIncludes } from '../src/shaders/includes';
import { MAIN, MAIN_REFERENCE, buildPrelude } from '../src/shaders/prelude';
import { exportShadertoy } from '../src/shadertoy/export';
import { TECHNIQUES, type Technique } from '../src/techniques';
import { shaderTexts } from '../src/dev-server/shader-sources';

const SOURCES = shaderTexts('shaders');
const stripComments = (s: string): string => s.replace(/\/\*[\s\S]*?\*\//g, '').replace(/\/\/.*$/gm, '');

interface Unit {
  /** The technique's files (entry and every include), comments removed, joined. */
  code: string;
  files: string[];
  /** Uniform names and macro names the app's prelude and mains declare for this parameter list. */
  uniforms: Set<string>;
  defines: Set<string>;
}

function unitOf(t: Technique): Unit {
  const r = resolveIncludes(t.file, (p) => SOURCES.get(p));
  expect(r.errors, t.slug).toEqual([]);
  // the builds a technique's files meet: the lab's (prelude, plain, instrumented or reference, + a main) and the
  // Shadertoy export
  const exported = exportShadertoy({ tech: t, params: defaults(t.params), lookup: (p) => SOURCES.get(p), textureUrl: (n) => n }).code;
  const app = [buildPrelude(t.params), buildPrelude(t.params, false, true), buildPrelude(t.params, false, false, true), MAIN, MAIN_REFERENCE, exported].join('\n');
  const code = r.files.map((f) => stripComments(SOURCES.get(f) ?? '')).join('\n');
  return {
    code,
    files: r.files,
    uniforms: new Set([...app.matchAll(/^\s*uniform\s+\w+\s+(\w+)/gm)].map((m) => m[1] ?? '')),
    // the app's macros, every macro the files define themselves (guards), and their named constants
    defines: new Set([
      ...[...`${app}\n${code}`.matchAll(/^\s*#\s*define\s+(\w+)/gm)].map((m) => m[1] ?? ''),
      ...[...`${app}\n${code}`.matchAll(/\bconst\s+\w+\s+([^;]+);/g)].flatMap((m) => [...(m[1] ?? '').matchAll(/\b([A-Z]\w*)\s*(?:\[\w*\])?\s*=/g)].map((c) => c[1] ?? '')),
    ]),
  };
}

const ALL = [...TECHNIQUES, ...PROBES];

describe.each(ALL.map((t) => [t.slug, t] as const))('%s: shaders and registry agree', (slug, t) => {
  const u = unitOf(t);

  it('every u_ uniform its files read is declared by its parameters or the app', () => {
    const read = new Set([...u.code.matchAll(/\bu_\w+/g)].map((m) => m[0]));
    const undeclared = [...read].filter((n) => !u.uniforms.has(n));
    expect(undeclared, `${slug} reads uniforms no parameter declares`).toEqual([]);
  });

  it('every macro its files use (#ifdef, #if, expressions) is defined by its parameters, the app or a file', () => {
    const used = new Set([...u.code.matchAll(/\b[A-Z][A-Z0-9]*(?:_[A-Z0-9]+)+\b/g)].map((m) => m[0]));
    const undefinedNames = [...used].filter((n) => !u.defines.has(n));
    expect(undefinedNames, `${slug} uses macros nothing defines`).toEqual([]);
  });
});

describe.each(TECHNIQUES.map((t) => [t.slug, t] as const))('%s: registry entry against its shader', (slug, t) => {
  const u = unitOf(t);

  it('handles every option of each choice it offers (all but at most one, the fallback branch)', () => {
    for (const p of t.params) {
      if (p.kind !== 'choice' || !isUniform(p) || p.name === 'view') continue;
      const missing = p.options.filter((o) => !new RegExp(`\\b${choiceDefine(p, o)}\\b`).test(u.code));
      expect(missing.length, `${slug}: ${p.name} options never compared against: ${missing.join(', ')}`).toBeLessThanOrEqual(1);
    }
  });

  it('reads every uniform parameter it declares', () => {
    const unread = t.params.filter((p) => isUniform(p) && !new RegExp(`\\b${uniformName(p)}\\b`).test(u.code)).map((p) => p.name);
    expect(unread, `${slug} declares parameters no shader file reads`).toEqual([]);
  });

  it('writes what each debug view it offers shows', () => {
    const view = t.params.find((p): p is ChoiceParam => p.name === 'view' && p.kind === 'choice');
    const writes = (g: string): boolean => new RegExp(`\\b${g}\\s*[+*]?=[^=]`).test(u.code);
    for (const v of view?.options ?? []) {
      if (v === 'shaded' || v === 'diff' || v === 'noise') continue; // composed by the app: diff from an A/B pair, noise from two references
      expect(u.code, `${slug}: view=${v} is never drawn`).toMatch(new RegExp(`\\b${choiceDefine(view as ChoiceParam, v)}\\b`));
      if (v === 'cells' || v === 'index') expect(writes('g_debug'), `${slug}: view=${v} shows g_debug, which nothing writes`).toBe(true);
      if (v === 'weights') expect(writes('g_weights'), `${slug}: view=weights shows g_weights, which nothing writes`).toBe(true);
      if (v === 'fetches') expect(u.code, `${slug}: view=fetches counts through sample/fetch.glsl`).toMatch(/\bg_fetches\+\+/);
    }
  });

  it("states the registry's fetch count first in its header's Cost line", () => {
    const src = SOURCES.get(t.file) ?? '';
    const cost = /^\/\/ Cost: (\d+)/m.exec(src);
    expect(cost, `${slug}: header has a "// Cost: N ..." line`).not.toBeNull();
    expect(Number(cost?.[1]), `${slug}: header cost vs registry fetches`).toBe(t.fetches);
  });
});
