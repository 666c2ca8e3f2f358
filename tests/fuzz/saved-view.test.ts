// savedView over 1,500 seeded PNGs carrying view links (good ones, hostile schemes and hosts,
// mutated text, damaged share fragments, broken chunk lists): it never throws, refuses with a
// message, and what it accepts is only a query naming a technique and a fragment decodeShare takes.
import { describe, expect, it } from 'vitest';
import { encodePng } from '../../src/capture/png';
import { VIEW_KEY, savedView } from '../../src/capture/view-link';
import { decodeShare } from '../../src/share';
import { savedViewCases } from './cases';

const SEED = 0x5e7e;
const N = 1500;
const PIXELS = new Uint8Array(4 * 4 * 4).fill(128);

describe(`savedView: ${N} fuzzed PNGs (seed ${SEED})`, () => {
  it('never throws; refuses with a clear message; accepts only a query and a valid share fragment', () => {
    const stats = { accepted: 0, refused: 0, none: 0, fragments: 0, slowestMs: 0 };
    const reasons = new Set<string>();
    for (const [i, bytes] of savedViewCases(SEED, N, VIEW_KEY, (t) => encodePng(4, 4, PIXELS, t)).entries()) {
      const t0 = performance.now();
      const v = savedView(bytes);
      stats.slowestMs = Math.max(stats.slowestMs, performance.now() - t0);
      if (v.ok === 'none') {
        stats.none++;
        continue;
      }
      if (v.ok === false) {
        stats.refused++;
        expect(v.message, `case ${i}`).toMatch(/^This PNG's saved view was not opened: .{10,}\.$/s);
        expect(v.message.length, `case ${i}`).toBeLessThan(400);
        reasons.add(v.message.replace(/\d+/g, 'N').slice(0, 70));
        continue;
      }
      stats.accepted++;
      expect(v.search, `case ${i}`).toMatch(/^\?/);
      expect(new URLSearchParams(v.search).has('technique'), `case ${i}`).toBe(true);
      if (v.hash !== '') {
        stats.fragments++;
        expect(decodeShare(v.hash).ok, `case ${i}`).toBe(true);
      }
    }
    console.log(`savedView fuzz: ${N} cases: ${stats.accepted} accepted (${stats.fragments} with edits), ${stats.refused} refused (${reasons.size} kinds of reason), ${stats.none} plain images; slowest ${stats.slowestMs.toFixed(1)} ms`);
    expect(stats.accepted).toBeGreaterThan(200);
    expect(stats.fragments).toBeGreaterThan(30);
    expect(stats.refused).toBeGreaterThan(300);
    expect(reasons.size).toBeGreaterThan(6);
    expect(stats.slowestMs).toBeLessThan(1500); // the share fuzz bound: a deflate bomb in a fragment is inflated up to its limit
  }, 60_000);

  it('refuses every scheme but http(s) and links without a technique', () => {
    for (const link of ['javascript:alert(1)', 'data:text/html,x', 'file:///etc/passwd?technique=a', 'http://x/?k=1', 'http://x/?technique=a#junk']) {
      const v = savedView(encodePng(4, 4, PIXELS, { [VIEW_KEY]: link }));
      expect(v.ok, link).toBe(false);
    }
    const ok = savedView(encodePng(4, 4, PIXELS, { [VIEW_KEY]: 'http://other.host:99/x/?technique=triplanar&t=2' }));
    expect(ok).toEqual({ ok: true, search: '?technique=triplanar&t=2', hash: '' });
    expect(savedView(encodePng(4, 4, PIXELS, { Software: 'something else' }))).toEqual({ ok: 'none', png: true });
    // not a PNG at all (the page says "not a PNG file", not "no view saved in this PNG")
    expect(savedView(new TextEncoder().encode('just some text'))).toEqual({ ok: 'none', png: false });
  });
});
