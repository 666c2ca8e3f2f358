// Parse what a user pastes or drops: Shadertoy code (a mainImage, optionally with a Common part
// marked by a "// Common" / "// Image" split) or JSON in either dialect (REST API {"Shader": ...},
// the site's save format [...], {"Shaders": [...]}). Never throws: returns a result with a clear
// message naming what is wrong or unsupported. Pure code.
import { clip } from '../params';
import type { TextureName } from '../scene-params';
import { textureForMedia } from './media';

export const MAX_IMPORT_BYTES = 1_000_000;

export interface ImportedChannel {
  channel: number;
  texture: TextureName;
  /** The media path or id it had on Shadertoy, for the notice. */
  from: string;
  filter?: 'nearest' | 'linear' | 'mipmap';
}

export interface ImportedShader {
  name: string;
  description: string;
  image: string;
  common?: string;
  channels: ImportedChannel[];
}

export type ImportResult = { ok: true; shader: ImportedShader } | { ok: false; message: string };

const fail = (message: string): ImportResult => ({ ok: false, message });
const isObj = (v: unknown): v is Record<string, unknown> => typeof v === 'object' && v !== null && !Array.isArray(v);
const str = (v: unknown): string | undefined => (typeof v === 'string' ? v : undefined);
const HAS_MAIN_IMAGE = /\bvoid\s+mainImage\s*\(/;
const PASS_NAMES: Record<string, string> = { buffer: 'a Buffer pass', sound: 'a Sound pass', cubemap: 'a Cubemap pass' };

export function parseShadertoy(text: unknown): ImportResult {
  if (typeof text !== 'string') return fail('Import expects text: Shadertoy code or a Shadertoy JSON file.');
  if (text.length > MAX_IMPORT_BYTES) return fail(`This is ${(text.length / 1e6).toFixed(1)} MB; imports are limited to ${MAX_IMPORT_BYTES / 1e6} MB.`);
  const t = text.trim();
  if (t === '') return fail('Nothing to import: the text is empty.');
  if (t.startsWith('{') || t.startsWith('[')) return parseJson(t);
  if (!HAS_MAIN_IMAGE.test(t)) return fail('No "void mainImage(out vec4, in vec2)" found: this does not look like Shadertoy code.');
  return { ok: true, shader: { name: 'Imported shader', description: '', image: text, channels: [] } };
}

function parseJson(t: string): ImportResult {
  let data: unknown;
  try {
    data = JSON.parse(t);
  } catch (e) {
    return fail(`Not valid JSON (${(e as Error).message.slice(0, 120)}). Paste Shadertoy code, or a complete JSON export.`);
  }
  // unwrap {"Shaders": [...]}, arrays and {"Shader": {...}}
  for (let depth = 0; depth < 4; depth++) {
    if (isObj(data) && Array.isArray(data.Shaders)) data = data.Shaders;
    if (Array.isArray(data)) {
      if (data.length === 0) return fail('The JSON holds an empty list of shaders.');
      data = data[0];
    }
    if (isObj(data) && isObj(data.Shader)) data = data.Shader;
  }
  if (!isObj(data)) return fail('The JSON is not a Shadertoy shader: expected an object with "renderpass".');
  const passes = data.renderpass;
  if (!Array.isArray(passes) || passes.length === 0) return fail('The JSON has no "renderpass" list: not a Shadertoy shader.');
  const info = isObj(data.info) ? data.info : {};

  let image: Record<string, unknown> | undefined;
  let common: string | undefined;
  const unsupported: string[] = [];
  for (const [i, p] of passes.entries()) {
    if (!isObj(p)) return fail(`renderpass[${i}] is not an object.`);
    const type = str(p.type) ?? '';
    const code = p.code;
    if (typeof code !== 'string') return fail(`renderpass[${i}] (${clip(type) || 'untyped'}) has no code string.`);
    if (type === 'image') image = p;
    else if (type === 'common') common = code;
    else unsupported.push(`${PASS_NAMES[type] ?? `a pass of type "${clip(type)}"`} ("${clip(str(p.name) ?? `#${i}`)}")`);
  }
  if (unsupported.length > 0) {
    const more = unsupported.length > 3 ? ` and ${unsupported.length - 3} more` : '';
    return fail(`Multipass shaders are not supported yet: this one has ${unsupported.slice(0, 3).join(', ')}${more}. Only an Image pass (plus Common) can be imported.`);
  }
  if (!image) return fail('The JSON has no Image pass.');
  const code = image.code as string;
  if (code.trim() === '') return fail('The Image pass has empty code.');
  if (!HAS_MAIN_IMAGE.test(code)) return fail('The Image pass has no mainImage function.');

  const channels: ImportedChannel[] = [];
  const inputs = Array.isArray(image.inputs) ? image.inputs : [];
  for (const [i, inp] of inputs.entries()) {
    if (!isObj(inp)) return fail(`Image input #${i} is not an object.`);
    const ctype = str(inp.ctype) ?? str(inp.type) ?? '';
    const channel = Number(inp.channel);
    if (!Number.isInteger(channel) || channel < 0 || channel > 3) return fail(`Image input #${i} has channel ${clip(String(inp.channel))}; expected 0..3.`);
    if (ctype !== 'texture') return fail(`iChannel${channel} is a ${clip(ctype) || 'typeless'} input; only textures are supported (no buffers, cubemaps, keyboard, video, webcam or sound).`);
    const src = str(inp.src) ?? str(inp.filepath) ?? str(inp.id) ?? '';
    const sampler = isObj(inp.sampler) ? inp.sampler : {};
    const f = str(sampler.filter);
    channels.push({ channel, texture: textureForMedia(src), from: src, filter: f === 'nearest' || f === 'linear' || f === 'mipmap' ? f : undefined });
  }
  return {
    ok: true,
    shader: {
      name: (str(info.name) ?? 'Imported shader').slice(0, 80) || 'Imported shader',
      description: (str(info.description) ?? '').slice(0, 500),
      image: code,
      common: common && common.trim() !== '' ? common : undefined,
      channels,
    },
  };
}
