// A run's draw call from fake inputs: Shadertoy uniforms, one uniform per parameter (choices as
// their codes), channel textures and the mip view's stand-in on iChannel0 only.
import { describe, expect, it } from 'vitest';
import { type DrawInputs, dateUniform, drawCallFor } from '../src/app/draw-call';
import type { ProgramInfo } from '../src/gl/program';
import type { GpuTexture } from '../src/gl/textures';
import { carryOver, choiceCode } from '../src/params';
import { TECHNIQUES, type Technique } from '../src/techniques';

const tech = TECHNIQUES.find((t) => t.slug === 'tiling-virtual') as Technique;
const tex = (name: string, width: number): GpuTexture => ({ texture: { name } as unknown as WebGLTexture, width, height: width / 2, origin: name });

function inputs(samplers: string[]): DrawInputs {
  return {
    width: 320,
    height: 180,
    clock: { time: 2.5, delta: 1 / 60, fps: 60, frame: 150 },
    mouse: [1, 2, 3, 4],
    date: new Date(2026, 11, 15, 1, 2, 3),
    channels: {
      resolve: (i, name) => (name ? tex(`${name}@${i}`, 256 >> i) : undefined),
      mipStandIn: (like) => tex(`mip-of-${like.origin}`, like.width),
      histograms: { of: () => undefined, tableSampler: () => ({}) as WebGLSampler } as unknown as DrawInputs['channels']['histograms'],
      linearLight: { of: (like: GpuTexture) => tex(`linear-${like.origin}`, like.width) } as unknown as DrawInputs['channels']['linearLight'],
    },
    sampler: (filter, aniso) => {
      samplers.push(`${filter}/${aniso}`);
      return { filter } as unknown as WebGLSampler;
    },
  };
}

describe('drawCallFor', () => {
  const info = { program: 'p' } as unknown as ProgramInfo;
  it('sets Shadertoy uniforms, parameter uniforms and channels', () => {
    const samplers: string[] = [];
    const params = { ...carryOver(tech.params, {}), filter: 'linear', aniso: 4 };
    const call = drawCallFor({ info, tech, params }, inputs(samplers), { u_probe: 1 });
    expect(call).toMatchObject({ info, width: 320, height: 180 });
    expect(call.uniforms).toMatchObject({ iResolution: [320, 180, 1], iTime: 2.5, iFrame: 150, iMouse: [1, 2, 3, 4], iDate: [2026, 11, 15, 3723], u_probe: 1, u_footprint: 1 });
    const view = tech.params.find((p) => p.name === 'view');
    if (view?.kind !== 'choice') throw new Error('view');
    expect(call.uniforms.u_view).toBe(choiceCode(view, 'shaded'));
    expect('u_filter' in call.uniforms).toBe(false); // an app-side setting, not a uniform
    expect(samplers).toEqual(['linear/4']);
    const bound = tech.params.filter((p) => /^ch\d$/.test(p.name)).length;
    expect(call.channels.filter(Boolean)).toHaveLength(bound);
    expect((call.uniforms.iChannelResolution as number[]).slice(0, 3)).toEqual([256, 128, 1]);
  });

  it('the mip view replaces iChannel0 only, keeping data channels as they are', () => {
    const params = { ...carryOver(tech.params, {}), view: 'mip' };
    const call = drawCallFor({ info, tech, params }, inputs([]));
    const names = call.channels.map((c) => (c?.texture as unknown as { name: string } | undefined)?.name);
    expect(names[0]).toMatch(/^mip-of-/);
    expect(names.filter(Boolean).length, 'tiling-virtual binds an index texture too').toBeGreaterThan(1);
    expect(names.slice(1).filter(Boolean).every((n) => !n?.startsWith('mip-of-'))).toBe(true);
  });

  it('reflight=linear binds the linear-light copy of iChannel0 in a reference or brute-force pass only', () => {
    const name = (call: ReturnType<typeof drawCallFor>, i: number) => (call.channels[i]?.texture as unknown as { name: string } | undefined)?.name;
    for (const quality of ['reference', 'brute']) {
      const call = drawCallFor({ info, tech, params: { ...carryOver(tech.params, {}), quality, reflight: 'linear' } }, inputs([]), { u_refN: 4 });
      expect(name(call, 0), quality).toMatch(/^linear-/);
      expect(name(call, 1), 'the index texture is data: as stored').not.toMatch(/^linear-/);
      expect(call.uniforms.u_refLinear).toBe(true);
    }
    // no reference pass (a technique's own program under the strips, no u_refN), or reflight encoded
    const others: [Record<string, string>, Record<string, unknown>][] = [
      [{ quality: 'reference', reflight: 'linear' }, {}],
      [{ quality: 'reference', reflight: 'encoded' }, { u_refN: 4 }],
      [{ quality: 'reference' }, { u_refN: 4 }],
    ];
    for (const [params, overrides] of others) {
      const call = drawCallFor({ info, tech, params: { ...carryOver(tech.params, {}), ...params } }, inputs([]), overrides);
      expect(name(call, 0), JSON.stringify(params)).not.toMatch(/^linear-/);
      expect(call.uniforms.u_refLinear).toBe(false);
    }
  });

  it('iDate counts seconds since midnight', () => {
    expect(dateUniform(new Date(2026, 0, 2, 0, 0, 1, 500))).toEqual([2026, 0, 2, 1.5]);
  });
});
