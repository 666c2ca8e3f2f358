/// <reference types="vitest/config" />
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';
import { appBundle } from './src/dev-server/app-bundle.ts';
import { CSP_HEADER, cspMeta } from './src/dev-server/csp.ts';
import { lateSaveGuard } from './src/dev-server/late-save.ts';
import { saveEndpoint } from './src/dev-server/save-endpoint.ts';
import { shaderPush } from './src/dev-server/shader-push.ts';
import { shaderSources } from './src/dev-server/shader-sources.ts';

// The lab is a plain static app: shaders are pulled in as raw strings, all in one module
// (src/dev-server/shader-sources.ts), and a save under shaders/ reaches the running page as the file's new text (shader-push.ts). The dev server also
// serves the "save to disk" endpoint (writes inside shaders/ only) and re-reports saves that the
// file watcher's 50 ms throttle would drop (src/dev-server/late-save.ts). The build carries a
// Content-Security-Policy (no inline script, no eval; see src/dev-server/csp.ts); preview sends it too.
const ROOT = fileURLToPath(new URL('.', import.meta.url));
const SHADERS = fileURLToPath(new URL('./shaders', import.meta.url));
const SRC = fileURLToPath(new URL('./src', import.meta.url));

export default defineConfig({
  plugins: [appBundle(ROOT), shaderSources(SHADERS), saveEndpoint(SHADERS), lateSaveGuard(SHADERS, SRC), shaderPush(SHADERS), cspMeta()],
  server: { port: 5173 },
  preview: { headers: { 'Content-Security-Policy': CSP_HEADER } },
  build: { target: 'es2022' },
  test: { include: ['tests/**/*.test.ts'], environment: 'node' },
});
