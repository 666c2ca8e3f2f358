// House rules for shaders/, checked so headers cannot drift from code: every library file has an
// include guard and a header naming functions it really defines; every registry technique has a
// mainImage file that cites its source; README's technique table lists exactly the registry.
import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { TECHNIQUES } from '../src/techniques';

const ROOT = 'shaders';
const walk = (dir: string): string[] =>
  readdirSync(dir, { withFileTypes: true }).flatMap((e) => (e.isDirectory() ? walk(join(dir, e.name)) : e.name.endsWith('.glsl') ? [join(dir, e.name)] : []));

const lib = walk(join(ROOT, 'lib'));

describe('shader library files', () => {
  it.each(lib)('%s has an include guard, a header, and no entry point', (file) => {
    const src = readFileSync(file, 'utf8');
    const guard = /^#ifndef (\w+)\s*\n#define \1\b/m.exec(src);
    expect(guard, 'include guard').not.toBeNull();
    expect(src.trimEnd().endsWith('#endif'), 'guard closes at the end').toBe(true);
    expect(src).not.toMatch(/\bvoid\s+main(Image)?\s*\(/);
    if (!file.endsWith(join('sample', 'fetch.glsl'))) {
      // every fetch goes through the counting wrappers, so fetch counts cannot drift from the code
      expect(src.replace(/\/\/.*$/gm, '')).not.toMatch(/\b(textureGrad|texture|textureLod|texelFetch)\s*\(/);
    }
    const header = src.split('\n').filter((l) => l.startsWith('//')).slice(0, 40).join('\n');
    expect(header.length, 'header comment').toBeGreaterThan(40);
    // every signature the header documents ("//   type name(") is defined in the file
    for (const m of header.matchAll(/^\/\/\s+(?:\w+\s+)+?(\w+)\(/gm)) {
      const name = m[1] ?? '';
      if (['dot', 'pow', 'textureGrad', 'texture', 'clamp', 'max', 'min', 'exp', 'smoothstep'].includes(name)) continue;
      expect(src, `header documents ${name}() which the file must define`).toMatch(new RegExp(`\\b\\w+\\s+${name}\\s*\\([^;]*\\)\\s*\\{`));
    }
  });
});

describe('technique files', () => {
  it.each(TECHNIQUES.map((t) => [t.slug, t] as const))('%s is a mainImage file citing its source', (_slug, t) => {
    const src = readFileSync(join(ROOT, t.file), 'utf8');
    expect(src).toMatch(/void\s+mainImage\s*\(\s*out\s+vec4\s+\w+\s*,\s*in\s+vec2\s+\w+\s*\)/);
    expect(src).not.toMatch(/\bvoid\s+main\s*\(/);
    expect(src).not.toMatch(/\b(textureGrad|texture|textureLod)\s*\(/); // fetches go through sample/fetch.glsl, so they are counted
    const host = new URL(t.source).host;
    expect(src, 'cites its source').toContain(host);
  });
});

describe('README', () => {
  it('lists every technique of the registry in its table, and nothing else', () => {
    const readme = readFileSync('README.md', 'utf8');
    const rows = [...readme.matchAll(/^\| `([a-z0-9-]+)` \|/gm)].map((m) => m[1]);
    expect(rows.sort()).toEqual(TECHNIQUES.map((t) => t.slug).sort());
  });
});
