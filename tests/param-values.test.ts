// The one path parameter values enter by (URL, GUI, lab.set, measure, probes): the same
// validation for all, and each caller's policy for what is wrong.
import { describe, expect, it } from 'vitest';
import { applyValues } from '../src/param-values';
import { type ParamValues, carryOver } from '../src/params';
import { parseUrl } from '../src/app/url-state';
import { TECHNIQUES, type Technique } from '../src/techniques';

const triplanar = TECHNIQUES.find((t) => t.slug === 'triplanar') as Technique;
const source = { params: triplanar.params, owner: 'triplanar' };
const viewParam = triplanar.params.find((p) => p.name === 'view');
const viewOptions = viewParam?.kind === 'choice' ? viewParam.options : [];
const fresh = (): ParamValues => carryOver(triplanar.params, {});

describe('applyValues', () => {
  it('writes valid values as given and reports nothing', () => {
    const v = fresh();
    expect(applyValues(v, { k: 16, view: 'mip', pitch: '30' }, source, { kind: 'collect' })).toEqual([]);
    expect(v).toMatchObject({ k: 16, view: 'mip', pitch: 30 }); // a numeric string is a number
  });

  it('collect: clamps, defaults and ignores, and returns one message for each', () => {
    const v = fresh();
    const before = { ...v };
    const messages = applyValues(v, { k: 1e9, view: 'sideways', bogus: 1, pitch: 'abc' }, source, { kind: 'collect' });
    expect(messages).toEqual([
      'k: 1000000000 is outside 1..128; clamped to 128',
      `view: "sideways" is not one of ${viewOptions.join(' | ')}; using "shaded"`,
      '"bogus" is not a parameter of triplanar; ignored',
      `pitch: "abc" is not a number; using ${String(before.pitch)}`,
    ]);
    expect(v).toEqual({ ...before, k: 128, view: 'shaded', pitch: before.pitch });
    expect('bogus' in v).toBe(false);
  });

  it('warn: the same values and messages, told to the sink', () => {
    const a = fresh();
    const b = fresh();
    const told: string[] = [];
    const values = { k: -5, derivatives: 'nope', zzz: 2 };
    const returned = applyValues(a, values, source, { kind: 'warn', warn: (m) => told.push(m) });
    expect(told).toEqual(returned);
    expect(told).toEqual(applyValues(b, values, source, { kind: 'collect' }));
    expect(a).toEqual(b);
  });

  it('throw: refuses the first bad value, names the owner, and changes nothing', () => {
    const v = fresh();
    const before = { ...v };
    expect(() => applyValues(v, { k: 16, scale: 'x' }, source, { kind: 'throw', prefix: 'measure: ' })).toThrow(/^measure: triplanar: scale: "x" is not a number/);
    expect(() => applyValues(v, { k: 16, nope: 1 }, source, { kind: 'throw', prefix: 'measure: ' })).toThrow('measure: "nope" is not a parameter of triplanar');
    expect(v).toEqual(before);
  });

  it('quotes untrusted names cut to a readable length', () => {
    const long = 'x'.repeat(100);
    expect(applyValues(fresh(), { [long]: 1 }, source, { kind: 'collect' })).toEqual([`"${'x'.repeat(40)}…" is not a parameter of triplanar; ignored`]);
  });

  it('is what the URL path uses: the same messages from parseUrl, repeated keys included', () => {
    const { state, warnings } = parseUrl('?technique=triplanar&k=1e9&bogus=1&k=300', TECHNIQUES, 'triplanar');
    // a repeated key: said once, and only its last value is applied (and checked)
    expect(warnings).toEqual(['k: given 2 times; using the last, "300"', 'k: 300 is outside 1..128; clamped to 128', '"bogus" is not a parameter of triplanar; ignored']);
    expect(state.params.k).toBe(128);
  });
});
