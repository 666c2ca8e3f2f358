// parseShadertoy over 1,500 seeded imports (valid JSON of both dialects and plain code, mutated as
// structure and as text; deep nesting; sizes at the limit; values that are not text): it never
// throws, answers fast, refuses with a clear message, and what it accepts is a shader the app can
// register and export without the imported fields escaping their comments.
import { describe, expect, it } from 'vitest';
import { recordFor, slugFor, userTechnique } from '../../src/app/user-techniques';
import { defaults } from '../../src/params';
import { TEXTURES } from '../../src/scene-params';
import { exportShadertoy } from '../../src/shadertoy/export';
import { MAX_IMPORT_BYTES, parseShadertoy } from '../../src/shadertoy/import';
import { importCases } from './cases';

const SEED = 0x1e7;
const N = 1500;
const NEWLINE = /\r\n|\r|\n/; // what GLSL's preprocessor takes as a line break

describe(`parseShadertoy: ${N} fuzzed imports (seed ${SEED})`, () => {
  it('never throws; refuses with a clear message; accepts only shaders it can register and export', () => {
    const stats = { accepted: 0, refused: 0, exported: 0, markup: 0, slowestMs: 0 };
    for (const [i, input] of importCases(SEED, N).entries()) {
      const where = `case ${i}: ${JSON.stringify(input)?.slice(0, 200) ?? String(input)}`;
      const t0 = performance.now();
      const r = parseShadertoy(input);
      stats.slowestMs = Math.max(stats.slowestMs, performance.now() - t0);
      if (!r.ok) {
        stats.refused++;
        expect(r.message.length > 15 && r.message.length < 400, `${where}: ${r.message}`).toBe(true);
        if (typeof input !== 'string') expect(r.message, where).toMatch(/expects text/);
        else if (input.length > MAX_IMPORT_BYTES) expect(r.message, where).toMatch(/limited to/);
        continue;
      }
      stats.accepted++;
      const s = r.shader;
      expect(s.image, where).toMatch(/\bvoid\s+mainImage\s*\(/);
      expect(s.name.length >= 1 && s.name.length <= 80, where).toBe(true);
      expect(s.description.length, where).toBeLessThanOrEqual(500);
      expect(s.common === undefined || typeof s.common === 'string', where).toBe(true);
      for (const c of s.channels) {
        expect(Number.isInteger(c.channel) && c.channel >= 0 && c.channel <= 3, where).toBe(true);
        expect(TEXTURES, where).toContain(c.texture);
      }
      if (/<(img|script|svg)/.test(s.name + s.description)) stats.markup++;

      // registered and exported: the imported name and description stay inside header comments
      const tech = userTechnique(recordFor(s, slugFor(s.name, [])));
      const files = new Map([[tech.file, s.image], ...(tech.common && s.common !== undefined ? [[tech.common, s.common] as const] : [])]);
      let code: string;
      try {
        code = exportShadertoy({ tech, params: defaults(tech.params), lookup: (p) => files.get(p), textureUrl: (n) => `/textures/${n}.png` }).code;
      } catch (e) {
        // only an #include the import cannot resolve may stop the export, and it says which
        expect((e as Error).message, where).toMatch(/include|not found|missing/i);
        continue;
      }
      stats.exported++;
      const lines = code.split(NEWLINE);
      const end = lines.indexOf('#define LAB_MOUSE_ORBIT 1');
      expect(end, where).toBeGreaterThan(0);
      for (const l of lines.slice(0, end)) expect(l === '' || l.startsWith('//'), `${where}: header line ${JSON.stringify(l)}`).toBe(true);
    }
    console.log(`parseShadertoy fuzz: ${N} cases: ${stats.accepted} accepted (${stats.exported} exported, ${stats.markup} with markup in name/description), ${stats.refused} refused; slowest ${stats.slowestMs.toFixed(0)} ms`);
    expect(stats.accepted).toBeGreaterThan(N * 0.15);
    expect(stats.refused).toBeGreaterThan(N * 0.3);
    expect(stats.markup).toBeGreaterThan(20);
    expect(stats.slowestMs).toBeLessThan(500);
  }, 30_000);
});
