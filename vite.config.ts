/// <reference types="vitest/config" />
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';
import { saveEndpoint } from './src/dev-server/save-endpoint.ts';

// The lab is a plain static app: shaders are pulled in as raw strings through import.meta.glob,
// so Vite's own HMR delivers every save under shaders/ to the running page. The dev server also
// serves the "save to disk" endpoint (writes inside shaders/ only).
export default defineConfig({
  plugins: [saveEndpoint(fileURLToPath(new URL('./shaders', import.meta.url)))],
  server: { port: 5173 },
  build: { target: 'es2022' },
  test: { include: ['tests/**/*.test.ts'], environment: 'node' },
});
