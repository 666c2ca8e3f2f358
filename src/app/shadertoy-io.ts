// Fork into Shadertoy and import from it, for the running app.
import { formatError } from '../shaders/errors';
import { type ShadertoyExport, exportShadertoy } from '../shadertoy/export';
import { parseShadertoy } from '../shadertoy/import';
import type { App } from './app';
import { textureUrl } from './channels';

/** The current technique, in its current state, as Shadertoy code + save-format JSON. */
export function exportCurrent(app: App): ShadertoyExport {
  const sources = app.workspace.sources();
  // absolute URLs: the export is used outside this page
  const abs = (name: string): string => new URL(textureUrl(name), window.location.href).href;
  return exportShadertoy({ tech: app.tech, params: app.params, lookup: (p) => sources.get(p), textureUrl: abs });
}

/**
 * Import Shadertoy code or JSON as a new technique and switch to it. Resolves with its slug once
 * its first frame is drawn; rejects with a clear message (and the running technique stays) when the
 * input is malformed, unsupported, or does not compile.
 */
export async function importInto(app: App, text: unknown): Promise<string> {
  const parsed = parseShadertoy(text);
  if (!parsed.ok) throw new Error(parsed.message);
  const tech = app.workspace.addImported(parsed.shader);
  const ok = app.programs.build(tech, app.workspace.sources());
  if (!ok) {
    const errs = app.programs.errors.slice(0, 5).map(formatError).join('\n');
    app.workspace.removeImported(tech.slug);
    app.rebuild(); // the failed build left the previous program current
    throw new Error(`The imported shader does not compile here:\n${errs || 'unknown compile error'}`);
  }
  app.setTechnique(tech.slug);
  // the imported shader's own bindings (and filter), not those carried over from the technique before it
  const own: Record<string, unknown> = Object.fromEntries(parsed.shader.channels.map((c) => [`ch${c.channel}`, tech.params.find((p) => p.name === `ch${c.channel}`)?.default]));
  if (parsed.shader.channels[0]?.filter) own.filter = parsed.shader.channels[0].filter;
  if (Object.keys(own).length > 0) app.setParams(own);
  const mapped = parsed.shader.channels.map((c) => `iChannel${c.channel} ← ${c.texture}`).join(', ');
  if (mapped) app.warn(`imported "${parsed.shader.name}": channels bound to our textures (${mapped}); change them under Texture`);
  await app.nextFrame();
  return tech.slug;
}
