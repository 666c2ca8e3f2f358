// decodeShare over 1,200 seeded fragments (valid shares mutated as text and as JSON, junk base64,
// deflate bombs): it never throws, stays fast and bounded, refuses with a clear message, and what
// it accepts is safe to apply (file paths inside shaders/, technique records the app can build).
import { describe, expect, it } from 'vitest';
import { isUserTechniqueRecord, userTechnique } from '../../src/app/user-techniques';
import { coerce, defaults } from '../../src/params';
import { MAX_SHARED_BYTES, decodeShare } from '../../src/share';
import { shareCases } from './cases';

const SEED = 0x5a4e;
const N = 1200;

describe(`decodeShare: ${N} fuzzed fragments (seed ${SEED})`, () => {
  it('never throws; refuses with a clear message; accepts only safe payloads', () => {
    const stats = { none: 0, refused: 0, bombs: 0, accepted: 0, records: 0, badRecords: 0, slowestMs: 0 };
    for (const [i, hash] of shareCases(SEED, N).entries()) {
      const where = `case ${i}: ${hash.slice(0, 160)}`;
      const t0 = performance.now();
      const d = decodeShare(hash);
      stats.slowestMs = Math.max(stats.slowestMs, performance.now() - t0);
      if (d.ok === 'none') {
        stats.none++;
        continue;
      }
      if (d.ok === false) {
        stats.refused++;
        expect(d.message.length > 20 && d.message.length < 300, `${where}: ${d.message}`).toBe(true);
        if (/unpacks to more than/.test(d.message)) stats.bombs++;
        continue;
      }
      stats.accepted++;
      const { files, techniques } = d.payload;
      let bytes = 0;
      for (const [path, text] of Object.entries(files)) {
        expect(typeof text, where).toBe('string');
        expect(path, where).toMatch(/^[\w./-]+\.glsl$/);
        expect(path.split('/'), where).not.toContain('..');
        bytes += text.length;
      }
      expect(bytes, where).toBeLessThanOrEqual(MAX_SHARED_BYTES);
      expect(techniques === undefined || Array.isArray(techniques), where).toBe(true);
      for (const r of techniques ?? []) {
        if (!isUserTechniqueRecord(r)) {
          stats.badRecords++;
          continue;
        }
        stats.records++;
        const t = userTechnique(r);
        expect(t.slug, where).toMatch(/^user-[a-z0-9-]+$/);
        for (const p of t.params) expect(coerce(p, defaults(t.params)[p.name]).warning, `${where}: ${p.name}`).toBeUndefined();
      }
    }
    console.log(`decodeShare fuzz: ${N} cases: ${stats.accepted} accepted (${stats.records} valid technique records, ${stats.badRecords} refused records), ${stats.refused} refused (${stats.bombs} deflate bombs), ${stats.none} not a share; slowest ${stats.slowestMs.toFixed(0)} ms`);
    expect(stats.accepted).toBeGreaterThan(50);
    expect(stats.refused).toBeGreaterThan(N / 3);
    expect(stats.records).toBeGreaterThan(20);
    expect(stats.badRecords).toBeGreaterThan(20);
    expect(stats.bombs).toBeGreaterThan(5);
    expect(stats.slowestMs).toBeLessThan(1500);
  }, 30_000);
});
