// parseUrl over 1,500 seeded mutations of valid URLs: it never throws, always yields a state the
// app can render (a registered technique, every parameter valid), warns once for every value it
// refused (and only then), names what it refused, and what it accepts survives the URL it writes.
import { describe, expect, it } from 'vitest';
import { MAX_SIZE, type UrlState, parseUrl, serializeUrl } from '../../src/app/url-state';
import { coerce } from '../../src/params';
import { TECHNIQUES, type Technique } from '../../src/techniques';
import { urlCases } from './cases';

const SEED = 0x0417;
const N = 1500;
const clip = (s: string): string => (s.length > 40 ? s.slice(0, 40) : s);

/** The keys parseUrl must refuse (one warning each), judged from the state it returned. */
function refused(q: URLSearchParams, s: UrlState, tech: Technique): string[] {
  const out: string[] = [];
  // a key given twice: one warning, and the last value counts
  const keys = [...new Set([...q.keys()])];
  for (const k of keys) if (q.getAll(k).length > 1) out.push(k);
  const get = (k: string): string | null => q.getAll(k).at(-1) ?? null;
  const technique = get('technique');
  if (technique !== null && technique !== s.technique) out.push('technique');
  if (get('t') !== null && s.time === undefined) out.push('t');
  const gui = get('gui');
  if (gui !== null && gui !== '0' && gui !== '1') out.push('gui');
  if (get('size') !== null && !s.size) out.push('size');
  const compare = get('compare');
  if (compare !== null && compare !== '' && compare !== 'none' && s.compare === undefined) out.push('compare');
  if (get('split') !== null && s.split === undefined) out.push('split');
  for (const k of keys) {
    if (['technique', 't', 'gui', 'size', 'compare', 'split'].includes(k)) continue;
    const v = get(k) ?? '';
    const p = tech.params.find((x) => x.name === k);
    if (!p || coerce(p, v).warning !== undefined || (p.kind === 'float' && !/^\s*[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?\s*$/i.test(v))) out.push(k);
  }
  return out;
}

describe(`parseUrl: ${N} fuzzed URLs (seed ${SEED})`, () => {
  it('never throws, always renders something valid, and warns exactly for what it refused', () => {
    const stats = { warned: 0, clean: 0, fellBack: 0 };
    for (const [i, query] of urlCases(SEED, N, TECHNIQUES).entries()) {
      const where = `case ${i}: ${JSON.stringify(query).slice(0, 300)}`;
      const { state, warnings } = parseUrl(query, TECHNIQUES, 'triplanar');
      const tech = TECHNIQUES.find((t) => t.slug === state.technique);
      if (!tech) throw new Error(`${where}: technique ${state.technique} is not registered`);
      expect(Object.keys(state.params).sort(), where).toEqual(tech.params.map((p) => p.name).sort());
      for (const p of tech.params) expect(coerce(p, state.params[p.name]).warning, `${where}: ${p.name}`).toBeUndefined();
      if (state.time !== undefined) expect(Number.isFinite(state.time) && state.time >= 0, where).toBe(true);
      if (state.size) {
        const { width, height } = state.size;
        expect([width, height].every((v) => Number.isInteger(v) && v >= 1 && v <= MAX_SIZE), where).toBe(true);
      }
      if (state.split !== undefined) expect(state.split >= 0 && state.split <= 1, where).toBe(true);
      if (state.compare !== undefined) expect(TECHNIQUES.some((t) => t.slug === state.compare), where).toBe(true);

      // one clear, bounded message per refused value, naming it; none when everything was taken
      const bad = refused(new URLSearchParams(query), state, tech);
      expect(warnings.length, `${where}\nrefused: ${bad.join(', ')}\nwarnings: ${warnings.join('\n')}`).toBe(bad.length);
      for (const w of warnings) expect(w.length > 10 && w.length < 400, `${where}: ${w}`).toBe(true);
      for (const k of bad) expect(warnings.some((w) => w.includes(clip(k))), `${where}: no warning names ${k}`).toBe(true);

      // what was accepted survives the URL the app writes for it
      const again = parseUrl(serializeUrl(state, tech), TECHNIQUES, 'triplanar');
      expect(again.warnings, where).toEqual([]);
      expect(again.state.technique).toBe(state.technique);
      const noNegZero = (ps: UrlState['params']) => Object.fromEntries(Object.entries(ps).map(([k, v]) => [k, v === 0 ? 0 : v])); // String(-0) is "0"
      expect(noNegZero(again.state.params), where).toEqual(noNegZero(state.params));
      expect(again.state.size).toEqual(state.size);
      expect(again.state.gui).toBe(state.gui);
      if (state.time !== undefined) expect(again.state.time ?? NaN).toBeCloseTo(state.time, 3);

      if (warnings.length > 0) stats.warned++;
      else stats.clean++;
      if (new URLSearchParams(query).get('technique') !== state.technique) stats.fellBack++;
    }
    console.log(`parseUrl fuzz: ${N} cases, ${stats.warned} warned, ${stats.clean} clean, ${stats.fellBack} fell back to the default technique`);
    // the generator must reach both sides of every decision, or the test proves little
    expect(stats.warned).toBeGreaterThan(N * 0.3);
    expect(stats.clean).toBeGreaterThan(N * 0.1);
    expect(stats.fellBack).toBeGreaterThan(20);
  }, 30_000);
});
