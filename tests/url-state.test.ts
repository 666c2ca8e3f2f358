import { describe, expect, it } from 'vitest';
import { parseSize, parseUrl, serializeUrl } from '../src/app/url-state';
import { TECHNIQUES } from '../src/techniques';

const parse = (q: string) => parseUrl(q, TECHNIQUES, 'triplanar');

describe('parseUrl', () => {
  it('a key given twice: the last value, and a warning that says so; hex and other non-decimal numbers are refused', () => {
    const twice = parse('?technique=triplanar&k=2&k=30&gui=0&gui=1');
    expect(twice.state.params.k).toBe(30);
    expect(twice.state.gui).toBe(true);
    expect(twice.warnings).toEqual(['k: given 2 times; using the last, "30"', 'gui: given 2 times; using the last, "1"']);
    const hex = parse('?technique=triplanar&t=0x10&k=0x10&split=0x1');
    expect(hex.state.time).toBeUndefined();
    expect(hex.state.params.k).toBe(8);
    expect(hex.state.split).toBeUndefined();
    expect(hex.warnings).toHaveLength(3);
    expect(hex.warnings.join('\n')).toContain('k: "0x10" is not a number; using 8');
    expect(parse('?technique=triplanar&t=1.5e1&k=1e1').state).toMatchObject({ time: 15, params: { k: 10 } });
  });

  it('reads technique, time, params, gui and size', () => {
    const { state, warnings } = parse('?technique=triplanar&t=2.5&k=16&view=mip&gui=0&size=480x270');
    expect(warnings).toEqual([]);
    expect(state).toMatchObject({ technique: 'triplanar', time: 2.5, gui: false, size: { width: 480, height: 270 } });
    expect(state.params).toMatchObject({ k: 16, view: 'mip' });
  });
  it('falls back to defaults with a warning for every bad value', () => {
    const { state, warnings } = parse('?technique=nope&t=-1&k=abc&view=sideways&gui=2&size=0x5&bogus=1');
    expect(state.technique).toBe('triplanar');
    expect(state.time).toBeUndefined();
    expect(state.params.k).toBe(8);
    expect(state.params.view).toBe('shaded');
    expect(state.gui).toBe(true);
    expect(state.size).toBeUndefined();
    expect(warnings).toHaveLength(7);
  });
  it('clamps out-of-range numbers', () => {
    const { state, warnings } = parse('?k=1e9');
    expect(state.params.k).toBe(128);
    expect(warnings[0]).toMatch(/clamped/);
  });
  it('round-trips through serializeUrl, leaving defaults out', () => {
    const tech = TECHNIQUES[0];
    const { state } = parse('?technique=triplanar&t=1.25&k=20&size=640x360&gui=0');
    const q = serializeUrl(state, tech);
    expect(q).not.toContain('view=');
    expect(parse(q).state).toEqual(state);
  });
});

describe('parseSize', () => {
  it('accepts WxH within limits only', () => {
    expect(parseSize('640x360')).toEqual({ width: 640, height: 360 });
    for (const bad of ['640', 'x', '0x10', '99999x2', '-1x5', '10x10x10', '1e3x2']) expect(parseSize(bad)).toBeUndefined();
  });
});
