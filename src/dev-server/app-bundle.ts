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
// HMR). Builds run one at a time (BundleBuilds); a second save inside the watcher's 50 ms window
// is caught by the late-save guard, which watches src/ too. Written for the config's base '/':
// the bundle imports the kept modules at /src/... and Vite's define/alias settings do not reach it.
// Node-only code, loaded by vite.config.ts.
import { dirname, join, resolve } from 'node:path';
import { type RolldownPlugin, rolldown } from 'rolldown';
import { type Plugin, type ViteDevServer, normalizePath } from 'vite';
import { inside } from './paths.ts';

/** Where the page loads the bundle from; its lazy chunks lie beside it. */
const BUNDLE_DIR = '/@lab/';
export const APP_BUNDLE_URL = `${BUNDLE_DIR}main.js`;
/** The entry the page's index.html names. */
const ENTRY_URL = '/src/main.ts';
/** Modules that stay Vite's (by path under the root), imported by the bundle as URLs. */
const KEPT = ['src/shaders/sources.ts'];
/**
 * The kept modules, preloaded by the page beside the bundle (the browser then fetches their imports
 * by the URLs Vite wrote into them): without this they came one round after another once the bundle
 * had been parsed (~200 ms after it arrived, the sources module, then its imports ~100 ms later).
 */
const PRELOADED = KEPT.map((p) => `/${p}`);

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
      for (const id of o.moduleIds) if (!id.startsWith('\0')) files.add(normalizePath(id));
    }
    if (!served.has(APP_BUNDLE_URL)) throw new Error('the bundle has no main.js');
    return { served, files };
  } finally {
    await b.close();
  }
}

/**
 * A page with the app's entry script pointing at the bundle instead (a stamped /src/main.ts?t=...
 * too); other pages (the tests' bare page) as they are. `vite-ignore` keeps Vite's HTML hook off
 * the script (it would pre-transform /@lab/main.js, which is not one of its modules) and is
 * removed by it.
 */
export function withBundleScript(html: string): string {
  const entry = new RegExp(`src="${ENTRY_URL.replaceAll('.', '\\.')}(?:\\?[^"]*)?"`);
  if (!entry.test(html)) return html;
  const preloads = PRELOADED.map((u) => `<link rel="modulepreload" href="${u}" />`).join('');
  return html.replace(entry, `vite-ignore src="${APP_BUNDLE_URL}"`).replace('</head>', `${preloads}</head>`);
}

/**
 * Builds one at a time: a save during a build queues one more build (saves in a burst share it), and
 * only the newest result is served and announced. While the newest build failed, the page keeps the
 * last good build's lazy chunks.
 */
export class BundleBuilds {
  private running: Promise<Built | Error> | undefined;
  private queued: Promise<Built | Error> | undefined;
  latest: Built | Error | undefined;
  lastGood: Built | undefined;

  constructor(private readonly build: () => Promise<Built>) {}

  /** The newest build: the one queued, running, or done. */
  current(): Promise<Built | Error> {
    return this.queued ?? this.running ?? Promise.resolve(this.latest ?? new Error('not built yet'));
  }

  /** Ask for a build of what is on disk now; resolves with it (or with a newer one's result). */
  request(): Promise<Built | Error> {
    if (this.queued) return this.queued;
    const start = (): Promise<Built | Error> => {
      const b = this.build().then(
        (r) => ((this.lastGood = r), r),
        (e: unknown) => (e instanceof Error ? e : new Error(String(e))),
      );
      this.running = b.then((r) => {
        this.latest = r;
        this.running = undefined;
        return r;
      });
      return this.running;
    };
    if (!this.running) return start();
    const next = this.running.then(() => {
      this.queued = undefined;
      return start();
    });
    this.queued = next;
    return next;
  }

  /** Whether `r` is the result to tell the pages about: the newest, with no newer build queued or running (each would reload them again). */
  announces(r: Built | Error): boolean {
    return r === this.latest && this.running === undefined && this.queued === undefined;
  }

  /** Whether a saved file rebuilds: one the last good bundle holds, or any script under src/ (new imports, a build that failed before reaching it). */
  wants(file: string, srcRoot: string): boolean {
    const f = normalizePath(file);
    return this.lastGood?.files.has(f) === true || (/\.(ts|js|mjs)$/.test(f) && inside(srcRoot, f));
  }

  /** The served file at `path`: after a failed build main.js says why, and the page already running keeps its lazy chunks. */
  file(r: Built | Error, path: string): { type: string; body: string } | undefined {
    if (!(r instanceof Error)) return r.served.get(path);
    return path === APP_BUNDLE_URL ? { type: 'text/javascript', body: failureModule(r.message) } : this.lastGood?.served.get(path);
  }
}

export function appBundle(root: string): Plugin {
  const off = process.env.LAB_DEV_BUNDLE === '0';
  const src = normalizePath(join(root, 'src'));
  let base = '/';
  const builds = new BundleBuilds(() => bundleApp(root, base));
  /** Build, then tell the pages (a newer build tells them itself): reload for a good build; one that failed keeps the page (and its unsaved work) and shows why. */
  const rebuild = async (s: ViteDevServer): Promise<void> => {
    const r = await builds.request();
    if (!builds.announces(r)) return;
    s.ws.send(r instanceof Error ? { type: 'error', err: { message: `app bundle: ${r.message}`, stack: '' } } : { type: 'full-reload' });
  };
  return {
    name: 'texture-lab-app-bundle',
    apply: 'serve',
    configureServer(s) {
      if (off) return;
      base = s.config.base;
      void builds.request(); // at start: the first page load finds it ready
      s.middlewares.use((req, res, next) => {
        const path = req.url?.split('?')[0] ?? '';
        if (!path.startsWith(BUNDLE_DIR)) return next();
        void builds.current().then((r) => {
          const f = builds.file(r, path);
          if (!f) return next();
          res.setHeader('Cache-Control', 'no-cache');
          res.setHeader('Content-Type', f.type);
          res.end(f.body);
        });
      });
      // a new or deleted module: Vite reports only changes to hot-update hooks
      const touched = (file: string): void => {
        if (builds.wants(file, src)) void rebuild(s);
      };
      s.watcher.on('add', touched);
      s.watcher.on('unlink', touched);
    },
    // 'pre': before Vite's own HTML hook, which would otherwise see /src/main.ts, pre-transform it
    // and, import by import, warm the whole unbundled graph on every page load (a second copy of
    // the app's work competing with its first frame, a broken save logged as a "Pre-transform error")
    transformIndexHtml: { order: 'pre', handler: (html) => (off ? html : withBundleScript(html)) },
    async handleHotUpdate({ file, server: s }) {
      if (off || !builds.wants(file, src)) return undefined;
      await rebuild(s);
      return [];
    },
  };
}
