// The export header names the anisotropy difference between the lab and Shadertoy (which samples
// without anisotropic filtering) whenever it applies, and the one-click sampler state removes it.
import { describe, expect, it } from 'vitest';
import { defaults } from '../src/params';
import { SHADERTOY_SAMPLER, exportShadertoy, samplerNote } from '../src/shadertoy/export';
import { TECHNIQUES } from '../src/techniques';
import { shaderTexts } from '../src/dev-server/shader-sources';

const sources = shaderTexts('shaders');
const lookup = (p: string) => sources.get(p);
const header = (code: string): string[] => code.split('\n').filter((l, i, all) => l.startsWith('//') && all.slice(0, i).every((x) => x.startsWith('//')));

describe('Shadertoy export: anisotropy note', () => {
  it.each(TECHNIQUES.map((t) => [t.slug, t] as const))('%s: the header names the difference at the default aniso, not at aniso=1', (_s, tech) => {
    const params = defaults(tech.params);
    expect(params.aniso).toBe(8);
    const at8 = header(exportShadertoy({ tech, params, lookup, textureUrl: (n) => n }).code).join('\n');
    expect(at8).toMatch(/Anisotropy: the lab sampled with 8x anisotropic filtering; Shadertoy samples without it \(1x\)/);
    expect(at8).toMatch(/Shadertoy sampler state/);
    const same = exportShadertoy({ tech, params: { ...params, ...SHADERTOY_SAMPLER }, lookup, textureUrl: (n) => n }).code;
    expect(header(same).join('\n')).not.toMatch(/Anisotropy/);
  });

  it('says the level used, and nothing when the filter has no mipmaps (anisotropy does not apply)', () => {
    expect(samplerNote({ aniso: 16, filter: 'mipmap' }).join(' ')).toMatch(/16x anisotropic/);
    expect(samplerNote({ aniso: 16, filter: 'linear' })).toEqual([]);
    expect(samplerNote({ aniso: 1, filter: 'mipmap' })).toEqual([]);
  });
});
