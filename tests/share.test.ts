import { describe, expect, it } from 'vitest';
import { MAX_SHARE_CHARS, decodeShare, encodeShare } from '../src/share';

describe('share links', () => {
  it('round-trips edited files', () => {
    const files = { 'techniques/triplanar.glsl': 'void mainImage(out vec4 c, in vec2 p) { c = vec4(0.5); } // ünïcode ✓' };
    const e = encodeShare({ v: 1, files });
    expect(e.ok).toBe(true);
    if (!e.ok) return;
    const d = decodeShare(`#${e.fragment}`);
    expect(d).toEqual({ ok: true, payload: { v: 1, files } });
  });
  it('refuses content too large for a link with a clear message', () => {
    let s = '';
    let x = 1;
    for (let i = 0; i < 200_000; i++) {
      x = (Math.imul(x, 1103515245) + 12345) >>> 0;
      s += String.fromCharCode(33 + ((x >>> 16) % 90)); // incompressible
    }
    const e = encodeShare({ v: 1, files: { 'a.glsl': s } });
    expect(e.ok).toBe(false);
    if (!e.ok) expect(e.message).toMatch(/too large to share/);
    expect(MAX_SHARE_CHARS).toBeGreaterThan(1000);
  });
  it('ignores fragments that are not shares and reports damaged ones', () => {
    expect(decodeShare('')).toEqual({ ok: 'none' });
    expect(decodeShare('#other=1')).toEqual({ ok: 'none' });
    for (const bad of ['#src=', '#src=!!!!', '#src=AAAA', '#src=' + 'x'.repeat(100)]) {
      const d = decodeShare(bad);
      expect(d.ok).toBe(false);
    }
  });
  it('refuses file paths that leave shaders/', () => {
    const e = encodeShare({ v: 1, files: { '../../etc/x.glsl': 'x' } });
    if (!e.ok) throw new Error('encode');
    const d = decodeShare(`#${e.fragment}`);
    expect(d.ok).toBe(false);
  });
});
