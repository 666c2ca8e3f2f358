import { describe, expect, it } from 'vitest';
import { type ChoiceParam, type FloatParam, carryOver, choiceDefine, coerce, glslFloat, uniformValue } from '../src/params';
import { TECHNIQUES } from '../src/techniques';

const k: FloatParam = { kind: 'float', name: 'k', label: 'k', min: 1, max: 128, step: 0.5, default: 8 };
const view: ChoiceParam = { kind: 'choice', name: 'view', label: 'v', options: ['shaded', 'mip'], domain: ['shaded', 'x', 'mip'], default: 'shaded' };

describe('coerce', () => {
  it('accepts in-range numbers and numeric strings', () => {
    expect(coerce(k, 12)).toEqual({ value: 12 });
    expect(coerce(k, '64')).toEqual({ value: 64 });
  });
  it('clamps out-of-range values with a warning', () => {
    const c = coerce(k, 1000);
    expect(c.value).toBe(128);
    expect(c.warning).toMatch(/clamped/);
  });
  it('defaults junk with a warning', () => {
    for (const junk of ['abc', '', NaN, Infinity, null, undefined, {}, '1e999']) {
      const c = coerce(k, junk);
      expect(c.value).toBe(8);
      expect(c.warning).toBeDefined();
    }
  });
  it('validates choices against the options', () => {
    expect(coerce(view, 'mip')).toEqual({ value: 'mip' });
    expect(coerce(view, 'x').warning).toBeDefined(); // in the domain but not offered
    expect(coerce(view, '<script>').value).toBe('shaded');
  });
});

describe('uniforms and defines', () => {
  it('gives choices their domain index', () => {
    expect(uniformValue(view, 'mip')).toBe(2);
    expect(uniformValue(view, 'bogus')).toBe(0);
    expect(choiceDefine(view, 'mip')).toBe('VIEW_MIP');
  });
  it('writes GLSL floats with a decimal point', () => {
    expect(glslFloat(8)).toBe('8.0');
    expect(glslFloat(0.25)).toBe('0.25');
    expect(glslFloat(1e-7)).toMatch(/^0\.0000001/);
  });
  it('carries shared values over and defaults the rest', () => {
    expect(carryOver([k, view], { k: 30, view: 'bogus', other: 1 })).toEqual({ k: 30, view: 'shaded' });
  });
});

describe('registry', () => {
  it('declares every parameter once per technique with a sane range and default', () => {
    for (const t of TECHNIQUES) {
      const names = t.params.map((p) => p.name);
      expect(new Set(names).size, t.slug).toBe(names.length);
      for (const p of t.params) {
        if (p.kind === 'float') {
          expect(p.min, `${t.slug}.${p.name}`).toBeLessThanOrEqual(p.default);
          expect(p.default, `${t.slug}.${p.name}`).toBeLessThanOrEqual(p.max);
          expect(p.step).toBeGreaterThan(0);
        } else {
          expect(p.options, `${t.slug}.${p.name}`).toContain(p.default);
          for (const o of p.options) expect(p.domain ?? p.options).toContain(o);
        }
      }
    }
  });
  it('has unique slugs and shader files under techniques/', () => {
    expect(new Set(TECHNIQUES.map((t) => t.slug)).size).toBe(TECHNIQUES.length);
    for (const t of TECHNIQUES) expect(t.file).toBe(`techniques/${t.slug}.glsl`);
  });
});
