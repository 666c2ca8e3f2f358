// The one place that finds a Chromium for tests, benchmarks and the report, and the flags that
// make headless Chromium render WebGL2 on SwiftShader (see README "Testing").
import { existsSync } from 'node:fs';
import { createRequire } from 'node:module';

const CANDIDATES = ['/usr/lib/chromium/chromium', '/usr/bin/chromium', '/usr/bin/chromium-browser', '/usr/bin/google-chrome'];

/** CHROMIUM_PATH, then Debian's binary, then a browser Playwright installed itself. */
export function chromiumPath() {
  const env = process.env.CHROMIUM_PATH;
  if (env) {
    if (!existsSync(env)) throw new Error(`CHROMIUM_PATH=${env} does not exist`);
    return env;
  }
  for (const p of CANDIDATES) if (existsSync(p)) return p;
  try {
    const { chromium } = createRequire(import.meta.url)('playwright-core');
    const p = chromium.executablePath();
    if (p && existsSync(p)) return p;
  } catch {
    // no Playwright-managed browser either
  }
  throw new Error(
    'No Chromium found. Install one: `sudo apt-get install -y chromium` (Debian/Ubuntu), ' +
      'or set CHROMIUM_PATH to a Chromium/Chrome binary.',
  );
}

/** WebGL2 through ANGLE on SwiftShader; also exposes EXT_disjoint_timer_query_webgl2. */
export const GPU_ARGS = ['--use-gl=angle', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'];
