import { describe, expect, it } from 'vitest';
import type { Param } from '../src/params';
import { buildFragment } from '../src/shaders/build';
import { MAIN_REFERENCE, REFERENCE_GLOBALS, SHADERTOY_HEADER, buildPrelude, paramDeclarations } from '../src/shaders/prelude';

const params: Param[] = [
  { kind: 'float', name: 'k', label: 'k', min: 1, max: 128, step: 1, default: 8 },
  { kind: 'choice', name: 'view', label: 'view', options: ['shaded', 'mip'], domain: ['shaded', 'mip', 'cells'], default: 'shaded' },
  { kind: 'choice', name: 'filter', label: 'f', options: ['nearest'], default: 'nearest', uniform: false },
];

describe('prelude', () => {
  it('starts with Shadertoy header exactly and declares every Shadertoy uniform', () => {
    const p = buildPrelude(params);
    expect(p.startsWith(SHADERTOY_HEADER)).toBe(true);
    expect(p.split('\n')[0]).toBe('#version 300 es');
    for (const u of ['iResolution', 'iTime', 'iTimeDelta', 'iFrameRate', 'iFrame', 'iChannelTime', 'iChannelResolution', 'iMouse', 'iDate', 'iSampleRate', 'iChannel0', 'iChannel3']) {
      expect(p).toMatch(new RegExp(`uniform \\w+ +${u}\\b`));
    }
  });
  it('declares parameters once: float uniforms, choice defines over the whole domain, no app-side ones', () => {
    expect(paramDeclarations(params)).toEqual([
      'uniform float u_k;',
      '#define VIEW_SHADED 0',
      '#define VIEW_MIP 1',
      '#define VIEW_CELLS 2',
      'uniform int u_view;',
    ]);
  });
  it('assembles prelude as source 0 and the technique from source 1, with main() last', () => {
    const f = buildFragment('t.glsl', (p) => (p === 't.glsl' ? 'void mainImage(out vec4 c, in vec2 p) { c = vec4(1); }' : undefined), params);
    expect(f.files).toEqual(['<prelude>', 't.glsl']);
    expect(f.code).toContain('#line 1 1\nvoid mainImage');
    expect(f.code.indexOf('void main()')).toBeGreaterThan(f.code.indexOf('void mainImage'));
    expect(f.code).toContain('shadertoy_out_color = vec4(color.rgb, 1.0)');
  });
  it('a reference program declares the pilot\'s read-out and averages over its grid, not N x N; a plain one has neither', () => {
    expect(buildPrelude(params, false, false, true)).toContain(REFERENCE_GLOBALS);
    expect(buildPrelude(params, false, false, false)).not.toContain('g_refAniso');
    expect(buildPrelude(params, true, false, true)).not.toContain('g_footprint');
    expect(MAIN_REFERENCE).toContain('acc / float(grid.x * grid.y)');
    // the grid and the pilot only where the lab's library is (LAB_REFERENCE): an imported shader keeps N x N
    const pilot = MAIN_REFERENCE.indexOf('g_refAniso = 0.0');
    expect(pilot).toBeGreaterThan(MAIN_REFERENCE.indexOf('#ifdef LAB_REFERENCE'));
    expect(pilot).toBeLessThan(MAIN_REFERENCE.lastIndexOf('#endif'));
  });
});
