// Every shipped shader file's text in ONE module, `virtual:shader-sources` (default export: path
// under shaders/ -> text), instead of one `?raw` module per file through import.meta.glob: the ~60
// shader files were 62 of the page's 166 module requests (120-170 ms each while the page loads).
// The rest of the app now comes bundled too (app-bundle.ts); this module stays Vite's for its HMR.
// A saved file reaches a running page through shader-push.ts; Vite invalidates this module then (its
// files are watch files), so the next page load reads the new text. A new or deleted file updates
// the module, and Vite's HMR re-runs src/shaders/sources.ts with the new list. Node-only code.
import { readFileSync, readdirSync } from 'node:fs';
import { join, relative } from 'node:path';
import type { Plugin } from 'vite';
import { inside } from './paths.ts';

const SHADER_SOURCES_ID = 'virtual:shader-sources';
const RESOLVED_ID = `\0${SHADER_SOURCES_ID}`;

/** The .glsl files under `root`, sorted, as absolute paths. */
export function glslFiles(root: string): string[] {
  const out: string[] = [];
  const walk = (dir: string): void => {
    for (const e of readdirSync(dir, { withFileTypes: true })) {
      const p = join(dir, e.name);
      if (e.isDirectory()) walk(p);
      else if (e.name.endsWith('.glsl')) out.push(p);
    }
  };
  walk(root);
  return out.sort();
}

/** Every file's text keyed by its path under `root`, as src/shaders/sources.ts keys them (unit tests read the shipped files with it too). */
export function shaderTexts(root: string, files: readonly string[] = glslFiles(root)): Map<string, string> {
  return new Map(files.map((f) => [relative(root, f).split('\\').join('/'), readFileSync(f, 'utf8')]));
}

export function shaderSources(shadersRoot: string): Plugin {
  return {
    name: 'texture-lab-shader-sources',
    resolveId: (id) => (id === SHADER_SOURCES_ID ? RESOLVED_ID : undefined),
    load(id) {
      if (id !== RESOLVED_ID) return undefined;
      const files = glslFiles(shadersRoot);
      for (const f of files) this.addWatchFile(f);
      // no source map: Vite would inline one (base64, ~370 KB of the module's 580) for a module
      // that is one JSON literal, and every page load would fetch and parse it
      return { code: `export default ${JSON.stringify(Object.fromEntries(shaderTexts(shadersRoot, files)))};\n`, map: { mappings: '' } };
    },
    // A new or deleted shader file updates this module alone (src/shaders/sources.ts takes the new
    // list). Left to Vite, a file deleted and created again would be a leftover watch-file node
    // with no importer, and its update a full page reload.
    hotUpdate(options) {
      if (options.type === 'update' || !options.file.endsWith('.glsl') || !inside(shadersRoot, options.file)) return undefined;
      const m = this.environment.name === 'client' ? this.environment.moduleGraph.getModuleById(RESOLVED_ID) : undefined;
      return m ? [m] : [];
    },
  };
}
