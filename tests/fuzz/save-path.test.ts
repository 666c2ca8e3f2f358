// checkShaderPath over 1,000 seeded paths (segments of every kind: "..", ".", encoded and
// backslash variants, absolute and UNC prefixes, NUL, unicode, links out of the tree, missing
// folders; non-strings): every path it accepts resolves, through any symbolic link, to a plain
// .glsl file inside shaders/.
import { lstatSync, mkdirSync, mkdtempSync, realpathSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { basename, dirname, isAbsolute, join, relative } from 'node:path';
import { describe, expect, it } from 'vitest';
import { checkShaderPath } from '../../src/dev-server/save-endpoint';
import { pathCases } from './cases';

const SEED = 0x5afe;
const N = 1000;

const root = mkdtempSync(join(tmpdir(), 'lab-fuzz-paths-'));
const shaders = join(root, 'shaders');
for (const d of ['lib/sample', 'techniques', 'a', 'new']) mkdirSync(join(shaders, d), { recursive: true });
mkdirSync(join(root, 'outside'));
writeFileSync(join(root, 'outside', 'x.glsl'), '');
writeFileSync(join(shaders, 'lib', 'a.glsl'), '');
symlinkSync(join(root, 'outside'), join(shaders, 'escape')); // a folder that leads out
symlinkSync(join(root, 'outside'), join(shaders, 'lib', 'link')); // the same, one level down
symlinkSync(join(root, 'outside', 'x.glsl'), join(shaders, 'lib', 'link.glsl')); // a file that leads out
symlinkSync(join(root, 'outside', 'x.glsl'), join(shaders, 'link.glsl'));

describe(`checkShaderPath: ${N} fuzzed paths (seed ${SEED})`, () => {
  it('every accepted path is a plain .glsl file inside shaders/', () => {
    const real = realpathSync(shaders);
    let accepted = 0;
    const refused = new Map<string, number>();
    for (const [i, p] of pathCases(SEED, N, shaders).entries()) {
      const where = `case ${i}: ${JSON.stringify(p)}`;
      const r = checkShaderPath(shaders, p);
      if (!r.ok) {
        expect(r.reason.length, where).toBeGreaterThan(5);
        refused.set(r.reason, (refused.get(r.reason) ?? 0) + 1);
        continue;
      }
      accepted++;
      expect(typeof p === 'string' && !isAbsolute(p), where).toBe(true);
      expect(isAbsolute(r.file), where).toBe(true);
      expect(r.file.endsWith('.glsl'), where).toBe(true);
      // through every link: the folder really is shaders/ or below it, and the file is no link
      const dir = realpathSync(dirname(r.file));
      const rel = relative(real, join(dir, basename(r.file)));
      expect(rel !== '' && !rel.startsWith('..') && !isAbsolute(rel), `${where} -> ${r.file}`).toBe(true);
      let link = false;
      try {
        link = lstatSync(r.file).isSymbolicLink();
      } catch {
        // a new file
      }
      expect(link, where).toBe(false);
    }
    console.log(`checkShaderPath fuzz: ${N} cases, ${accepted} accepted, refused: ${[...refused].map(([k, v]) => `${v} "${k}"`).join(', ')}`);
    // both sides reached, including the link checks behind the name rules
    expect(accepted).toBeGreaterThan(30);
    expect([...refused.keys()].some((k) => /link/.test(k))).toBe(true);
    expect([...refused.keys()].some((k) => /does not exist/.test(k))).toBe(true);
  }, 30_000);
});
