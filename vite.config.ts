/// <reference types="vitest/config" />
import { defineConfig } from 'vite';

// The lab is a plain static app: shaders are pulled in as raw strings through import.meta.glob,
// so Vite's own HMR delivers every save under shaders/ to the running page.
export default defineConfig({
  server: { port: 5173 },
  build: { target: 'es2022' },
  test: { include: ['tests/**/*.test.ts'], environment: 'node' },
});
