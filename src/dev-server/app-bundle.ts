// The dev server sends the app as ONE bundled module instead of ~110 modules one request each.
// Unbundled, the page's first frame waited on module loading alone for ~285 ms (111 requests, six
// at a time; about 0.75x of the raw compile + draw + upload the first frame is judged against,
// issue #15). Vite's own bundled dev mode (experimental.bundledDev) is not an option: it skips the
// plugins' hot-update hooks, so the shader push and the late-save guard would stop working.
//
// What stays a Vite module, served and hot-updated as before:
//   src/shaders/sources.ts   the shader sources and their HMR (virtual:shader-sources, shader push);
//                            the bundle imports it by URL, so the page has one instance of it
//   everything a test imports into the page by URL (/src/report/page.ts and so on): a separate copy
//                            of the pure modules it needs, talking to the app through window.lab
// A save of a TypeScript file the bundle holds rebuilds the bundle and reloads the page (the app's
// state lives in the URL and in local storage); a save that does not build shows Vite's error
// overlay and keeps the page. LAB_DEV_BUNDLE=0 turns the bundle off (Vite's per-module serving and
// HMR). Node-only code, loaded by vite.config.ts.
import { dirname, join, resolve } from 'node:path';
import type { OutputChunk, RolldownPlugin } from 'rolldown';
import { rolldown } from 'rolldown';
import type { Plugin, ViteDevServer } from 'vite';

/** Where the page loads the bundle from. */
export const APP_BUNDLE_URL = '/@lab/main.js';
/** The entry the page's index.html names. */
const ENTRY_URL = '/src/main.ts';
/** Modules that stay Vite's (by path under the root), imported by the bundle as URLs. */
const KEPT = ['src/shaders/sources.ts'];

interface Built {
  code: string;
  map: string;
  /** Absolute paths of the modules in the bundle (a save of one rebuilds). */
  files: Set<string>;
}

/** A module that shows why the bundle did not build, in the page's fatal box and console. */
const failureModule = (message: string): string =>
  `const m = ${JSON.stringify(`The app bundle did not build:\n${message}`)};\nconsole.error(m);\nconst f = document.getElementById('fatal');\nif (f) { f.hidden = false; f.textContent = m; }\n`;

/** The app from src/main.ts as one ES module (with its source map), the kept modules left as URLs. */
export async function bundleApp(root: string, base = '/'): Promise<Built> {
  const kept = new Map(KEPT.map((p) => [resolve(root, p), `/${p}`]));
  const keep: RolldownPlugin = {
    name: 'texture-lab-kept-modules',
    async resolveId(source, importer) {
      if (!importer || !source.startsWith('.')) return null;
      const r = await this.resolve(source, importer, { skipSelf: true });
      const url = r ? kept.get(r.id) : kept.get(resolve(dirname(importer), source));
      return url ? { id: url, external: 'absolute' } : null;
    },
  };
  const b = await rolldown({
    input: join(root, ENTRY_URL),
    cwd: root,
    platform: 'browser',
    plugins: [keep],
    transform: { define: { 'import.meta.env.BASE_URL': JSON.stringify(base), 'import.meta.env.DEV': 'true', 'import.meta.env.PROD': 'false', 'import.meta.env.MODE': '"development"' } },
    logLevel: 'warn',
  });
  try {
    const out = await b.generate({ format: 'esm', sourcemap: 'hidden' });
    const chunk = out.output.find((o): o is OutputChunk => o.type === 'chunk' && o.isEntry);
    if (!chunk) throw new Error('no entry chunk');
    return { code: `${chunk.code}\n//# sourceMappingURL=${APP_BUNDLE_URL}.map\n`, map: chunk.map?.toString() ?? '', files: new Set(chunk.moduleIds.filter((id) => !id.startsWith('\0'))) };
  } finally {
    await b.close();
  }
}

/** index.html with its entry script pointing at the bundle (Vite may have stamped it: /src/main.ts?t=...). */
export function withBundleScript(html: string): string {
  const out = html.replace(new RegExp(`src="${ENTRY_URL.replaceAll('.', '\\.')}(?:\\?[^"]*)?"`), `src="${APP_BUNDLE_URL}"`);
  if (out === html) throw new Error(`app-bundle: index.html has no script ${ENTRY_URL}`);
  return out;
}

export function appBundle(root: string): Plugin {
  const off = process.env.LAB_DEV_BUNDLE === '0';
  let built: Promise<Built | Error> | undefined;
  let files = new Set<string>();
  let server: ViteDevServer | undefined;
  const rebuild = (): Promise<Built | Error> => {
    const b = bundleApp(root, server?.config.base ?? '/').then(
      (r) => {
        files = r.files;
        return r;
      },
      (e: unknown) => (e instanceof Error ? e : new Error(String(e))),
    );
    built = b;
    return b;
  };
  return {
    name: 'texture-lab-app-bundle',
    apply: 'serve',
    configureServer(s) {
      if (off) return;
      server = s;
      void rebuild(); // at start: the first page load finds it ready
      s.middlewares.use((req, res, next) => {
        const path = req.url?.split('?')[0];
        if (path !== APP_BUNDLE_URL && path !== `${APP_BUNDLE_URL}.map`) return next();
        void (built ?? rebuild()).then((r) => {
          res.setHeader('Cache-Control', 'no-cache');
          if (path.endsWith('.map')) {
            res.setHeader('Content-Type', 'application/json');
            res.end(r instanceof Error ? '{}' : r.map);
            return;
          }
          res.setHeader('Content-Type', 'text/javascript');
          res.end(r instanceof Error ? failureModule(r.message) : r.code);
        });
      });
    },
    transformIndexHtml: (html) => (off ? html : withBundleScript(html)),
    async handleHotUpdate({ file, server: s }) {
      if (off || !files.has(file)) return undefined;
      const r = await rebuild();
      // a save that does not build keeps the page (and its unsaved work) and shows why
      s.ws.send(r instanceof Error ? { type: 'error', err: { message: `app bundle: ${r.message}`, stack: '' } } : { type: 'full-reload' });
      return [];
    },
  };
}
