// `npm run report`: measures every technique on headless Chromium (SwiftShader) and writes
// docs/report.md with its images in docs/report/. Options:
//   --size WxH   render size (default 480x270)     --n N       reference N x N rays (default 8)
//   --draws D    timed draws per technique (21)    --out DIR   output folder (default docs)
//   --quick      the small CI version: 160x90, N=2, 5 draws (explicit options still win)
// The measuring code is TypeScript under src/report/ (args.ts, driver.ts, page.ts, ...): this script
// starts a Vite dev server, loads the driver through it (ssrLoadModule) and runs it against a page of
// that server, where page.ts runs next to window.lab.
import { createServer as netServer } from 'node:net';
import { resolve } from 'node:path';
import { chromium } from 'playwright-core';
import { createServer } from 'vite';
import { GPU_ARGS, chromiumPath } from './chromium.mjs';

const t0 = Date.now();

/** A free TCP port on 127.0.0.1. */
const freePort = () =>
  new Promise((ok, fail) => {
    const s = netServer();
    s.once('error', fail);
    s.listen(0, '127.0.0.1', () => {
      const { port } = s.address();
      s.close(() => ok(port));
    });
  });

const port = await freePort();
// no HMR and no watcher: edits others make in the checkout must not reload the page mid-run
const server = await createServer({ server: { port, strictPort: true, host: '127.0.0.1', hmr: false, watch: null }, logLevel: 'error' });
await server.listen();
let browser;
try {
  const { parseArgs } = await server.ssrLoadModule('/src/report/args.ts');
  const opts = parseArgs(process.argv.slice(2));
  const { runReport, writeReport } = await server.ssrLoadModule('/src/report/driver.ts');
  browser = await chromium.launch({ executablePath: chromiumPath(), args: GPU_ARGS });
  const page = await browser.newPage({ baseURL: `http://127.0.0.1:${port}/`, viewport: { width: Math.max(800, opts.width + 40), height: Math.max(500, opts.height + 40) } });
  const errors = [];
  page.on('console', (m) => {
    if (m.type() === 'error' && !/GPU stall due to ReadPixels/i.test(m.text())) errors.push(m.text());
  });
  page.on('pageerror', (e) => errors.push(e.message));
  console.log(`report: ${opts.width}x${opts.height}, N=${opts.n}, ${opts.draws} draws -> ${opts.out}`);
  const result = await runReport(page, opts, (l) => console.log(`  ${l}`));
  result.data.runtimeS = (Date.now() - t0) / 1000;
  const md = writeReport(resolve(opts.out), result);
  const bytes = result.shots.reduce((s, x) => s + x.png.length, 0);
  if (errors.length > 0) console.warn(`console errors in the page:\n  ${errors.join('\n  ')}`);
  console.log(`wrote ${md} and ${result.shots.length} images (${(bytes / 1024).toFixed(0)} KiB)`);
  console.log(`runtime: ${result.data.runtimeS.toFixed(1)} s`);
} catch (e) {
  console.error(`report failed: ${e.message}`);
  process.exitCode = 1;
} finally {
  await browser?.close();
  await server.close();
}
