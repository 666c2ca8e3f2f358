import { describe, expect, it } from 'vitest';
import { exportShadertoy, inlineSources } from '../src/shadertoy/export';
import { parseShadertoy } from '../src/shadertoy/import';
import { shaderTexts } from '../src/dev-server/shader-sources';
import { TECHNIQUES } from '../src/techniques';
import { defaults } from '../src/params';

const sources = shaderTexts('shaders');
const lookup = (p: string) => sources.get(p);

describe('Shadertoy export', () => {
  it('exports a technique that needs lab-computed data in its table-free form, and says so in the header', () => {
    const needing = TECHNIQUES.filter((t) => t.derivedChannels);
    expect(needing.map((t) => t.slug)).toContain('tiling-histogram');
    for (const tech of needing) {
      expect(tech.shadertoyForm, `${tech.slug} names the form it exports`).toBeDefined();
      const ex = exportShadertoy({ tech, params: defaults(tech.params), lookup, textureUrl: (n) => `/textures/${n}.png` });
      expect(ex.code).toContain(`NOT the lab's ${tech.slug}`);
      expect(ex.code).toContain(`Exported instead, the closest faithful form: ${tech.shadertoyForm?.name}`);
      // only the image itself is bound: the derived channels do not exist there
      expect(ex.channels.map((c) => c.channel)).toEqual([0]);
      expect(ex.code).not.toMatch(/\biChannel[12]\b(?!:)/);
    }
  });

  it.each(TECHNIQUES.map((t) => [t.slug, t] as const))('%s: self-contained code with only built-in uniforms', (_s, tech) => {
    const params = defaults(tech.params);
    const ex = exportShadertoy({ tech, params, lookup, textureUrl: (n) => `/textures/${n}.png` });
    expect(ex.code).not.toMatch(/#include/);
    expect(ex.code).not.toMatch(/^#line/m);
    expect(ex.code).not.toMatch(/^\s*uniform\s/m); // Shadertoy has no extra uniforms
    expect(ex.code).not.toMatch(/\bvoid\s+main\s*\(/);
    expect(ex.code).toMatch(/void\s+mainImage/);
    for (const p of tech.params.filter((x) => x.uniform !== false)) expect(ex.code).toMatch(new RegExp(`#define u_${p.name} `));
    expect(ex.code).toContain(tech.source);
    // each library file inlined once
    const guards = [...ex.code.matchAll(/^#ifndef (\w+)$/gm)].map((m) => m[1]);
    expect(new Set(guards).size).toBe(guards.length);
    // channels named, with the sampler settings
    expect(ex.channels.length).toBeGreaterThan(0);
    for (const c of ex.channels) {
      expect(c).toMatchObject({ wrap: 'repeat', vflip: true, filter: 'mipmap' });
      expect(ex.code).toContain(`iChannel${c.channel}: "${c.shadertoy}"`);
    }
    // the JSON is the site's save format and imports back to the same code
    const json = JSON.parse(ex.json) as { renderpass: { code: string; inputs: { type: string; filepath: string }[]; outputs: { id: string }[] }[] }[];
    expect(Array.isArray(json)).toBe(true);
    expect(json[0]?.renderpass[0]?.outputs[0]?.id).toBe('4dfGRr');
    expect(json[0]?.renderpass[0]?.inputs.every((i) => i.type === 'texture' && i.filepath.startsWith('/media/a/'))).toBe(true);
    const back = parseShadertoy(ex.json);
    expect(back.ok && back.shader.image).toBe(ex.code);
  });

  it('bakes current values and choice codes', () => {
    const tech = TECHNIQUES[0];
    if (!tech) throw new Error('no technique');
    const ex = exportShadertoy({ tech, params: { ...defaults(tech.params), k: 33, view: 'weights' }, lookup, textureUrl: (n) => n });
    expect(ex.code).toMatch(/#define u_k 33\.0 /);
    expect(ex.code).toMatch(/#define u_view VIEW_WEIGHTS /);
    expect(ex.code).toContain('#define u_probe 0');
  });

  it('inlines in order: the entry file after its includes, each once', () => {
    const tech = TECHNIQUES[0];
    if (!tech) throw new Error('no technique');
    const code = inlineSources(tech, lookup);
    expect(code.indexOf('void mainImage')).toBeGreaterThan(code.indexOf('vec4 fetchGrad'));
    expect(code.match(/^vec4 fetchGrad\(/gm)).toHaveLength(1);
  });
});

describe('Shadertoy import', () => {
  const image = 'void mainImage(out vec4 c, in vec2 p) { c = vec4(1.0); }';
  const api = { Shader: { ver: '0.1', info: { name: 'API one', description: 'd' }, renderpass: [{ type: 'image', name: 'Image', code: image, inputs: [{ id: 1, src: '/media/a/f735bee5b64ef98879dc618b016ecf7939a5756040c2cde21ccb15e69a6e1cfb.png', ctype: 'texture', channel: 1, sampler: { filter: 'linear', wrap: 'repeat', vflip: 'true' } }], outputs: [{ id: 37, channel: 0 }] }] } };

  it('accepts plain code, both JSON dialects and the wrappers', () => {
    expect(parseShadertoy(image)).toMatchObject({ ok: true, shader: { image } });
    const a = parseShadertoy(JSON.stringify(api));
    expect(a).toMatchObject({ ok: true, shader: { name: 'API one', channels: [{ channel: 1, texture: 'noise', filter: 'linear' }] } });
    expect(parseShadertoy(JSON.stringify([api.Shader]))).toMatchObject({ ok: true });
    expect(parseShadertoy(JSON.stringify({ Shaders: [api] }))).toMatchObject({ ok: true });
    const withCommon = { ...api.Shader, renderpass: [{ type: 'common', code: 'float f() { return 1.0; }' }, ...api.Shader.renderpass] };
    expect(parseShadertoy(JSON.stringify(withCommon))).toMatchObject({ ok: true, shader: { common: 'float f() { return 1.0; }' } });
  });

  it.each([
    ['truncated JSON', JSON.stringify(api).slice(0, 60), /Not valid JSON/],
    ['wrong types', JSON.stringify({ renderpass: 'nope' }), /no "renderpass"/],
    ['pass code not a string', JSON.stringify({ renderpass: [{ type: 'image', code: 5 }] }), /no code string/],
    ['empty text', '   ', /empty/],
    ['empty code', JSON.stringify({ renderpass: [{ type: 'image', code: '' }] }), /empty code/],
    ['no mainImage', 'void main() {}', /mainImage/],
    ['a multipass shader', JSON.stringify({ renderpass: [{ type: 'buffer', name: 'Buffer A', code: image }, { type: 'image', code: image }] }), /Multipass.*Buffer A/],
    ['a keyboard input', JSON.stringify({ renderpass: [{ type: 'image', code: image, inputs: [{ ctype: 'keyboard', channel: 0 }] }] }), /keyboard input/],
    ['a bad channel', JSON.stringify({ renderpass: [{ type: 'image', code: image, inputs: [{ ctype: 'texture', channel: 9 }] }] }), /channel 9/],
    ['a huge file', `void mainImage(){}${' '.repeat(1_100_000)}`, /limited/],
    ['not text', 42 as unknown as string, /expects text/],
    ['an empty list', '[]', /empty list/],
  ])('rejects %s with a clear message', (_name, text, msg) => {
    const r = parseShadertoy(text);
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.message).toMatch(msg);
  });
});
