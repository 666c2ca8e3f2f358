// The dev server sends the app as ONE bundled module instead of ~110 modules one request each
// (plus the chunks of its lazy imports, such as the recorder's muxer, loaded when first used).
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
import type { RolldownPlugin } from 'rolldown';
import { rolldown } from 'rolldown';
import type { Plugin, ViteDevServer } from 'vite';

/** Where the page loads the bundle from; its lazy chunks lie beside it. */
const BUNDLE_DIR = '/@lab/';
export const APP_BUNDLE_URL = `${BUNDLE_DIR}main.js`;
/** The entry the page's index.html names. */
const ENTRY_URL = '/src/main.ts';
/** Modules that stay Vite's (by path under the root), imported by the bundle as URLs. */
const KEPT = ['src/shaders/sources.ts'];

export interface Built {
  /** Served files by URL path: the entry, the lazy chunks and a source map of each. */
  served: Map<string, { type: string; body: string }>;
  /** Absolute paths of the modules in the bundle (a save of one rebuilds). */
  files: Set<string>;
}

/** A module that shows why the bundle did not build, in the page's fatal box and console. */
const failureModule = (message: string): string =>
  `const m = ${JSON.stringify(`The app bundle did not build:\n${message}`)};\nconsole.error(m);\nconst f = document.getElementById('fatal');\nif (f) { f.hidden = false; f.textContent = m; }\n`;

/** The app from src/main.ts as ES modules (entry main.js, lazy chunks, source maps), the kept modules left as URLs. */
export async function bundleApp(root: string, base = '/'): Promise<Built> {
  const kept = new Map(KEPT.map((p) => [resolve(root, p), `/${p}`]));
  const keep: RolldownPlugin = {
    name: 'texture-lab-kept-modules',
    async resolveId(source, importer) {
      if (!importer || !source.startsWith('.')) return null;
      const r = await this.resolve(source, importer, { skipSelf: true });
      const url = r ? kept.get(r.id) : kept.get(resolve(dirname(importer), source));
      // 'absolute': imported by exactly this URL (not made relative to the output)
      return url ? { id: url, external: 'absolute' } : null;
    },
  };
  const b = await rolldown({
    input: { main: join(root, ENTRY_URL) },
    cwd: root,
    platform: 'browser',
    plugins: [keep],
    transform: { define: { 'import.meta.env.BASE_URL': JSON.stringify(base), 'import.meta.env.DEV': 'true', 'import.meta.env.PROD': 'false', 'import.meta.env.MODE': '"development"' } },
    logLevel: 'warn',
  });
  try {
    const out = await b.generate({ format: 'esm', sourcemap: 'hidden', entryFileNames: '[name].js', chunkFileNames: '[name]-[hash].js' });
    const served = new Map<string, { type: string; body: string }>();
    const files = new Set<string>();
    for (const o of out.output) {
      if (o.type !== 'chunk') continue;
      const url = `${BUNDLE_DIR}${o.fileName}`;
      served.set(url, { type: 'text/javascript', body: `${o.code}\n//# sourceMappingURL=${url}.map\n` });
      served.set(`${url}.map`, { type: 'application/json', body: o.map?.toString() ?? '{}' });
      for (const id of o.moduleIds) if (!id.startsWith('\0')) files.add(id);
    }
    if (!served.has(APP_BUNDLE_URL)) throw new Error('the bundle has no main.js');
    return { served, files };
  } finally {
    await b.close();
  }
}

/**
 * A page with the app's entry script pointing at the bundle instead (Vite may have stamped it:
 * /src/main.ts?t=...); other pages (the tests' bare page) as they are.
 */
export function withBundleScript(html: string): string {
  return html.replace(new RegExp(`src="${ENTRY_URL.replaceAll('.', '\\.')}(?:\\?[^"]*)?"`), `src="${APP_BUNDLE_URL}"`);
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
        const path = req.url?.split('?')[0] ?? '';
        if (!path.startsWith(BUNDLE_DIR)) return next();
        void (built ?? rebuild()).then((r) => {
          const f = r instanceof Error ? (path === APP_BUNDLE_URL ? { type: 'text/javascript', body: failureModule(r.message) } : undefined) : r.served.get(path);
          if (!f) return next();
          res.setHeader('Cache-Control', 'no-cache');
          res.setHeader('Content-Type', f.type);
          res.end(f.body);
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
