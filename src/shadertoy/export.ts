// "Fork into Shadertoy": one self-contained Image-tab source (includes inlined once, in order;
// every parameter a #define holding its current value; only Shadertoy's built-in uniforms) and the
// same shader in the site's own save format. Pure string code.
import { type ParamValues, choiceCode, choiceDefine, domainOf, glslFloat, isUniform, uniformName } from '../params';
import type { TextureName } from '../scene-params';
import { formatError } from '../shaders/errors';
import { resolveIncludes, type SourceLookup } from '../shaders/includes';
import { INSTRUMENT_DEFINE, appDeclarations, viewNeedsInstrument } from '../shaders/prelude';
import type { Technique } from '../techniques';
import { IMAGE_OUTPUT_ID, SHADERTOY_STAND_IN } from './media';

export interface ExportChannel {
  channel: number;
  /** URL of our image bound to this channel. */
  texture: string;
  /** Name of the Shadertoy built-in texture to pick there. */
  shadertoy: string;
  filter: 'nearest' | 'linear' | 'mipmap';
  wrap: 'repeat';
  vflip: true;
}

export interface ShadertoyExport {
  code: string;
  json: string;
  channels: ExportChannel[];
}

export interface ExportInput {
  tech: Technique;
  params: ParamValues;
  lookup: SourceLookup;
  /** URL of a shipped texture by name. */
  textureUrl: (name: string) => string;
}

/** The technique's files inlined in order, each once, without the app's #line directives. */
export function inlineSources(tech: Technique, lookup: SourceLookup): string {
  const r = resolveIncludes(tech.file, lookup, 1, tech.common ? [tech.common] : []);
  if (r.errors.length > 0) throw new Error(r.errors.map(formatError).join('\n'));
  return r.code
    .split('\n')
    .filter((l) => !/^#line \d+ \d+$/.test(l))
    .join('\n');
}

/** Every uniform parameter as a #define of its current value (choices: codes plus the value). */
export function parameterDefines(tech: Technique, params: ParamValues): string[] {
  const out: string[] = [];
  for (const p of tech.params) {
    if (!isUniform(p)) continue;
    const v = params[p.name] ?? p.default;
    if (p.kind === 'float') {
      out.push(`#define ${uniformName(p)} ${glslFloat(Number(v))} // ${p.label} (${p.min}..${p.max})`);
    } else {
      for (const o of domainOf(p)) out.push(`#define ${choiceDefine(p, o)} ${choiceCode(p, o)}`);
      out.push(`#define ${uniformName(p)} ${choiceDefine(p, String(v))} // ${p.label}: ${String(v)} (${p.options.join(' | ')})`);
    }
  }
  return out;
}

/** App-only declarations turned into constants: the probe is off on Shadertoy. */
function appDefines(): string[] {
  return appDeclarations().map((l) =>
    l.startsWith('uniform int u_probe')
      ? '#define u_probe 0'
      : l.startsWith('uniform float u_footprint')
        ? '#define u_footprint 1.0'
        : l.startsWith('vec2 g_footprint')
          ? '#define g_footprint vec2(1.0)'
          : l,
  );
}

export function exportChannels(tech: Technique, params: ParamValues, code: string, textureUrl: (n: string) => string): ExportChannel[] {
  const filter = (params.filter ?? 'mipmap') as ExportChannel['filter'];
  const out: ExportChannel[] = [];
  for (let c = 0; c < 4; c++) {
    if (!new RegExp(`\\biChannel${c}\\b`).test(code)) continue;
    const name = String(params[`ch${c}`] ?? tech.params.find((p) => p.name === `ch${c}`)?.default ?? 'stones') as TextureName;
    const stand = SHADERTOY_STAND_IN[name] ?? SHADERTOY_STAND_IN.stones;
    out.push({ channel: c, texture: textureUrl(name), shadertoy: stand.name, filter, wrap: 'repeat', vflip: true });
  }
  return out;
}

/** The sampler state Shadertoy gives a texture: no anisotropic filtering (filter, wrap as the lab's). */
export const SHADERTOY_SAMPLER = { aniso: 1 } as const;

/** The header lines that say how the lab's sampler differs from Shadertoy's, if it does. */
export function samplerNote(params: ParamValues): string[] {
  const aniso = Number(params.aniso ?? 1);
  if (!(aniso > 1) || (params.filter ?? 'mipmap') !== 'mipmap') return [];
  return [
    `// Anisotropy: the lab sampled with ${aniso}x anisotropic filtering; Shadertoy samples without it (1x), so the`,
    '// image there is blurrier at grazing angles (the ground toward the horizon). For the same pixels in the lab,',
    '// use "Shadertoy sampler state" in the panel (aniso=1 in the URL).',
  ];
}

function header(tech: Technique, params: ParamValues, channels: readonly ExportChannel[]): string[] {
  const lines = [
    `// ${tech.title} — exported from Texture Mapping Lab (${tech.slug})`,
    `// Technique: ${tech.summary}`,
    `// Source article: ${tech.source}`,
    '// Parameters (baked in as #defines below; edit them there):',
    ...tech.params.filter(isUniform).map((p) => `//   ${p.name} = ${String(params[p.name] ?? p.default)}`),
    '// Channels: bind in the Shadertoy editor:',
    ...channels.map((c) => `//   iChannel${c.channel}: "${c.shadertoy}" (filter ${c.filter}, wrap ${c.wrap}, vflip on) — the lab used ${c.texture}`),
    '// The lab shows its own textures; Shadertoy only has its built-in media, so the look differs there.',
    ...samplerNote(params),
    '// Mouse: dragging orbits the camera from the exported view (iMouse all zero = exactly the lab view).',
  ];
  // every GLSL line break (a lone CR too): an imported name or description must not end its comment
  return lines.map((l) => l.replace(/\r\n|\r|\n/g, ' '));
}

export function exportShadertoy(input: ExportInput): ShadertoyExport {
  const { tech, params } = input;
  const form = tech.shadertoyForm;
  const body = inlineSources(form ? { ...tech, file: form.file } : tech, input.lookup);
  const channels = exportChannels(tech, params, body, input.textureUrl);
  // a debug view exports with its read-outs compiled in, as the lab draws it
  const instrument = viewNeedsInstrument(params.view) ? [INSTRUMENT_DEFINE] : [];
  const substitute = form ? [`// NOT the lab's ${tech.slug}: ${form.why}.`, `// Exported instead, the closest faithful form: ${form.name}.`] : [];
  const code = [...header(tech, params, channels), ...substitute, '', '#define LAB_MOUSE_ORBIT 1', ...appDefines(), ...instrument, ...parameterDefines(tech, params), '', body, ''].join('\n');
  return { code, json: JSON.stringify(saveFormat(tech, code, channels), null, 2), channels };
}

/** The site's own save format (what its editor and the popular browser extension import). */
export function saveFormat(tech: Technique, code: string, channels: readonly ExportChannel[]): unknown[] {
  return [
    {
      ver: '0.1',
      info: {
        id: '-1',
        date: '0',
        viewed: 0,
        name: tech.title,
        username: 'texture-lab',
        description: `${tech.summary} Source: ${tech.source}`,
        likes: 0,
        published: 0,
        flags: 0,
        usePreview: 0,
        tags: ['texture', 'mapping', tech.slug],
        hasliked: 0,
      },
      renderpass: [
        {
          inputs: channels.map((c) => {
            const stand = Object.values(SHADERTOY_STAND_IN).find((s) => s.name === c.shadertoy) ?? SHADERTOY_STAND_IN.stones;
            return {
              id: `lab${c.channel}`,
              filepath: stand.filepath,
              previewfilepath: stand.filepath.replace('/media/a/', '/media/ap/'),
              type: 'texture',
              channel: c.channel,
              sampler: { filter: c.filter, wrap: c.wrap, vflip: 'true', srgb: 'false', internal: 'byte' },
              published: 1,
            };
          }),
          outputs: [{ id: IMAGE_OUTPUT_ID, channel: 0 }],
          code,
          name: 'Image',
          description: '',
          type: 'image',
        },
      ],
    },
  ];
}
