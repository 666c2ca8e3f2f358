// The dev server's app bundle (src/dev-server/app-bundle.ts): the app as one module, with the
// modules that must stay Vite's (the shader sources and their HMR) imported by URL.
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { APP_BUNDLE_URL, bundleApp, withBundleScript } from '../src/dev-server/app-bundle';

const ROOT = fileURLToPath(new URL('..', import.meta.url));

describe('bundleApp', () => {
  it('bundles the app with its libraries into one module and keeps the shader sources a URL import', async () => {
    const b = await bundleApp(ROOT, '/base/');
    const imports = [...b.code.matchAll(/^import .* from "([^"]+)";$/gm)].map((m) => m[1]);
    expect(imports).toEqual(['/src/shaders/sources.ts']);
    expect(b.code).not.toMatch(/import\.meta\.env/);
    expect(b.code).toContain('`/base/textures/${name}.png`'); // BASE_URL, where channels.ts finds the textures
    expect(b.code).toContain(`//# sourceMappingURL=${APP_BUNDLE_URL}.map`);
    const rel = [...b.files].map((f) => f.slice(ROOT.length).replaceAll('\\', '/'));
    expect(rel).toEqual(expect.arrayContaining(['src/main.ts', 'src/app/app.ts', 'src/gl/context.ts', 'src/dev-server/routes.ts']));
    expect(rel).not.toContain('src/shaders/sources.ts');
    expect(rel.some((f) => f.includes('node_modules/twgl.js'))).toBe(true);
    const map = JSON.parse(b.map) as { sources: string[] };
    expect(map.sources.some((s) => s.endsWith('src/app/app.ts'))).toBe(true);
  }, 30_000);
});

describe('withBundleScript', () => {
  it('points the entry script at the bundle, also when Vite stamped it after an update', () => {
    for (const src of ['/src/main.ts', '/src/main.ts?t=1797782986583']) {
      expect(withBundleScript(`<body><script type="module" src="${src}"></script></body>`)).toBe(`<body><script type="module" src="${APP_BUNDLE_URL}"></script></body>`);
    }
  });
  it('says so when index.html has no entry script', () => {
    expect(() => withBundleScript('<script type="module" src="/src/mainXts"></script>')).toThrow(/no script \/src\/main\.ts/);
  });
});
