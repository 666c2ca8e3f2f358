// The dev server's app bundle (src/dev-server/app-bundle.ts): the app as one module, with the
// modules that must stay Vite's (the shader sources and their HMR) imported by URL.
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { APP_BUNDLE_URL, type Built, BundleBuilds, appBundle, bundleApp, withBundleScript } from '../src/dev-server/app-bundle';

const ROOT = fileURLToPath(new URL('..', import.meta.url));

describe('bundleApp', () => {
  it('bundles the app with its libraries into one module and keeps the shader sources a URL import', async () => {
    const b = await bundleApp(ROOT, '/base/');
    const main = b.served.get(APP_BUNDLE_URL)?.body ?? '';
    const imports = [...main.matchAll(/^import .* from "([^"]+)";$/gm)].map((m) => m[1]);
    expect(imports).toEqual(['/src/shaders/sources.ts']);
    expect(main).not.toMatch(/import\.meta\.env/);
    expect(main).toContain('`/base/textures/${name}.png`'); // BASE_URL, where channels.ts finds the textures
    expect(main.trimEnd().endsWith(`//# sourceMappingURL=${APP_BUNDLE_URL}.map`)).toBe(true);
    const rel = [...b.files].map((f) => f.slice(ROOT.length).replaceAll('\\', '/'));
    expect(rel).toEqual(expect.arrayContaining(['src/main.ts', 'src/app/app.ts', 'src/gl/context.ts', 'src/dev-server/routes.ts']));
    expect(rel).not.toContain('src/shaders/sources.ts');
    expect(rel.some((f) => f.includes('node_modules/twgl.js'))).toBe(true);
    const map = JSON.parse(b.served.get(`${APP_BUNDLE_URL}.map`)?.body ?? '{}') as { sources?: string[] };
    expect(map.sources?.some((s) => s.endsWith('src/app/app.ts'))).toBe(true);
    // the lazy imports stay lazy: chunks beside main.js that it names, each served with its map
    const chunks = [...b.served.keys()].filter((k) => k.endsWith('.js') && k !== APP_BUNDLE_URL);
    expect(chunks.length).toBeGreaterThan(0);
    for (const c of chunks) {
      expect(main).toContain(`./${c.slice('/@lab/'.length)}`);
      expect(b.served.has(`${c}.map`)).toBe(true);
    }
  }, 30_000);
});

describe('withBundleScript', () => {
  it('points the entry script at the bundle, also when Vite stamped it after an update', () => {
    for (const src of ['/src/main.ts', '/src/main.ts?t=1797782986583']) {
      expect(withBundleScript(`<body><script type="module" src="${src}"></script></body>`)).toBe(`<body><script type="module" vite-ignore src="${APP_BUNDLE_URL}"></script></body>`);
    }
  });
  it('rewrites the page before Vite\'s own HTML hook sees /src/main.ts (which would pre-transform the unbundled app on every load)', () => {
    const hook = appBundle(process.cwd()).transformIndexHtml;
    expect(typeof hook === 'object' && hook !== null && 'order' in hook ? hook.order : undefined).toBe('pre');
  });
  it('preloads the kept sources module beside the bundle', () => {
    const html = withBundleScript('<html><head><title>x</title></head><body><script type="module" src="/src/main.ts"></script></body></html>');
    const preloads = [...html.matchAll(/<link rel="modulepreload" href="([^"]+)" \/>/g)].map((m) => m[1]);
    expect(preloads).toEqual(['/src/shaders/sources.ts']);
    expect(html.indexOf('modulepreload')).toBeLessThan(html.indexOf('</head>'));
  });
  it('leaves pages without the entry script as they are', () => {
    for (const html of ['<script type="module" src="/src/mainXts"></script>', '<script type="module" src="./bare-render.ts"></script>']) expect(withBundleScript(html)).toBe(html);
  });
});

/** A build function whose calls finish when the test says, with a result or an error. */
function controlledBuilds() {
  const calls: { finish: (r: Built | Error) => void }[] = [];
  const build = () =>
    new Promise<Built>((ok, fail) => calls.push({ finish: (r) => (r instanceof Error ? fail(r) : ok(r)) }));
  const built = (name: string): Built => ({ served: new Map([[APP_BUNDLE_URL, { type: 'text/javascript', body: name }]]), files: new Set([`/repo/src/${name}.ts`]) });
  return { calls, build, built };
}
const tick = () => new Promise((r) => setTimeout(r, 0));

describe('BundleBuilds', () => {
  it('builds one at a time: saves during a build share one more build, and the newest result is served', async () => {
    const { calls, build, built } = controlledBuilds();
    const b = new BundleBuilds(build);
    const first = b.request();
    const second = b.request();
    const third = b.request();
    expect(second).toBe(third); // a burst of saves: one queued build
    expect(calls).toHaveLength(1);
    calls[0]?.finish(built('a'));
    expect(await first).toMatchObject({ files: new Set(['/repo/src/a.ts']) });
    expect(b.announces(await first)).toBe(false); // a newer build is on its way: one reload, not two
    await tick();
    expect(calls).toHaveLength(2); // the queued one starts when the first is done
    const served = b.current();
    calls[1]?.finish(built('b'));
    expect(await second).toBe(await served);
    expect(b.latest).toBe(await second);
    expect(b.announces(await second)).toBe(true);
  });
  it('after a failed build serves the error as latest, keeps the last good build, and rebuilds on any script under src/', async () => {
    const { calls, build, built } = controlledBuilds();
    const b = new BundleBuilds(build);
    const good = b.request();
    calls[0]?.finish(built('a'));
    await good;
    const bad = b.request();
    calls[1]?.finish(new Error('Unexpected token'));
    expect(await bad).toBeInstanceOf(Error);
    expect(b.latest).toBeInstanceOf(Error);
    expect(b.lastGood?.files.has('/repo/src/a.ts')).toBe(true);
    expect(b.wants('/repo/src/a.ts', '/repo/src')).toBe(true);
    expect(b.wants('/repo/src/new-module.ts', '/repo/src')).toBe(true); // a file the failed build never reached
    expect(b.wants('/repo/shaders/x.glsl', '/repo/src')).toBe(false);
    expect(b.wants('/repo/docs/report.md', '/repo/src')).toBe(false);
    const again = b.request();
    calls[2]?.finish(built('c'));
    expect(await again).toBe(b.latest);
    expect(b.lastGood).toBe(b.latest);
  });
});
