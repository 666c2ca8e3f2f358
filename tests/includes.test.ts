import { describe, expect, it } from 'vitest';
import { joinPath, resolveIncludes } from '../src/shaders/includes';

const lookupOf = (files: Record<string, string>) => (p: string) => files[p];

/** For each output line that is not a #line directive, the (file, line) the directives imply. */
function lineMap(code: string, files: string[], first = 1): { file: string; line: number; text: string }[] {
  let file = '';
  let line = 0;
  const out: { file: string; line: number; text: string }[] = [];
  for (const text of code.split('\n')) {
    const m = /^#line (\d+) (\d+)$/.exec(text);
    if (m) {
      line = Number(m[1]);
      file = files[Number(m[2]) - first] ?? '?';
      continue;
    }
    out.push({ file, line, text });
    line++;
  }
  return out;
}

describe('joinPath', () => {
  it('resolves relative to the including file', () => {
    expect(joinPath('techniques/a.glsl', '../lib/b.glsl')).toBe('lib/b.glsl');
    expect(joinPath('lib/x/a.glsl', './b.glsl')).toBe('lib/x/b.glsl');
    expect(joinPath('a.glsl', 'lib/b.glsl')).toBe('lib/b.glsl');
  });
  it('refuses paths that leave the root', () => {
    expect(joinPath('a.glsl', '../b.glsl')).toBeNull();
    expect(joinPath('lib/a.glsl', '../../b.glsl')).toBeNull();
  });
});

describe('resolveIncludes', () => {
  it('inlines recursively, each file once, and keeps every line traceable', () => {
    const files = {
      'techniques/t.glsl': 'T1\n#include "../lib/a.glsl"\nT3\n#include "../lib/b.glsl"\nT5',
      'lib/a.glsl': 'A1\n#include "b.glsl"\nA3',
      'lib/b.glsl': 'B1\nB2',
    };
    const r = resolveIncludes('techniques/t.glsl', lookupOf(files));
    expect(r.errors).toEqual([]);
    expect(r.files).toEqual(['techniques/t.glsl', 'lib/a.glsl', 'lib/b.glsl']);
    const mapped = lineMap(r.code, r.files).filter((l) => /^[TAB]\d$/.test(l.text));
    expect(mapped.map((l) => l.text)).toEqual(['T1', 'A1', 'B1', 'B2', 'A3', 'T3', 'T5']);
    for (const l of mapped) {
      const expectFile = { T: 'techniques/t.glsl', A: 'lib/a.glsl', B: 'lib/b.glsl' }[l.text[0] as 'T' | 'A' | 'B'];
      expect(l.file).toBe(expectFile);
      expect(l.line).toBe(Number(l.text.slice(1)));
    }
  });

  it('gives each file its fewest includes from the entry (the editor orders its tabs by it)', () => {
    const files = {
      'techniques/t.glsl': '#include "../lib/a.glsl"\n#include "../lib/b.glsl"',
      'lib/a.glsl': '#include "b.glsl"\n#include "c.glsl"',
      'lib/b.glsl': 'B',
      'lib/c.glsl': '#include "d.glsl"',
      'lib/d.glsl': 'D',
    };
    const r = resolveIncludes('techniques/t.glsl', lookupOf(files));
    expect(r.files).toEqual(['techniques/t.glsl', 'lib/a.glsl', 'lib/b.glsl', 'lib/c.glsl', 'lib/d.glsl']);
    // b is reached first through a (2 deep) but the technique includes it itself too: 1
    expect(r.depths).toEqual([0, 1, 1, 2, 3]);
    const common = resolveIncludes('techniques/t.glsl', lookupOf({ ...files, 'user/common.glsl': '#include "../lib/d.glsl"' }), 1, ['user/common.glsl']);
    expect(common.files[0]).toBe('user/common.glsl');
    expect(common.depths).toEqual([0, 1, 0, 1, 1, 2]);
  });

  it('reports a missing include at the including file and line', () => {
    const r = resolveIncludes('t.glsl', lookupOf({ 't.glsl': 'x\ny\n#include "nope.glsl"' }));
    expect(r.errors).toEqual([{ file: 't.glsl', line: 3, message: expect.stringContaining('not found') }]);
  });

  it('reports a cycle with the chain', () => {
    const r = resolveIncludes('a.glsl', lookupOf({ 'a.glsl': '#include "b.glsl"', 'b.glsl': 'b\n#include "a.glsl"' }));
    expect(r.errors).toHaveLength(1);
    expect(r.errors[0]).toMatchObject({ file: 'b.glsl', line: 2 });
    expect(r.errors[0]?.message).toContain('a.glsl -> b.glsl -> a.glsl');
  });

  it('reports malformed and escaping includes', () => {
    const r = resolveIncludes('a.glsl', lookupOf({ 'a.glsl': '#include <x.glsl>\n#include "../../etc/passwd"' }));
    expect(r.errors.map((e) => e.line)).toEqual([1, 2]);
    expect(r.errors[0]?.message).toMatch(/malformed/);
    expect(r.errors[1]?.message).toMatch(/outside/);
  });

  it('reports a missing entry file', () => {
    expect(resolveIncludes('x.glsl', () => undefined).errors[0]?.message).toMatch(/not found/);
  });
});
