// `npm run soak [-- --minutes N --seed S]`: a benchmark, not part of `npm test`. Renders the lab
// for N minutes (default 10) with time running while a seeded random walk changes parameters,
// switches techniques, toggles the A/B comparison and moves time; then reports errors (page
// errors, console errors, compile errors, calls that did not finish: must be 0), JS heap and live
// GL objects at start and end (after forced garbage collection), and frame time: the first vs the
// last minute of the walk, and a fixed probe view timed before and after it (the clean drift).
// Leaves out quality=reference (its N×N-ray strips are a different workload). Exit code 1 on errors.
import { readFileSync } from 'node:fs';
import { chromium } from 'playwright-core';
import { createServer } from 'vite';
import { GPU_ARGS, chromiumPath } from './chromium.mjs';

const arg = (name, def) => {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 && process.argv[i + 1] !== undefined ? Number(process.argv[i + 1]) : def;
};
const MINUTES = arg('minutes', 10);
const SEED = arg('seed', 1);
const PORT = arg('port', 5330);
const SIZE = '480x270';
const PROBE_MS = 5000;
const CALL_MS = 15_000; // a lab call slower than this counts as a frozen page
const PROBE = { technique: 'triplanar', params: { view: 'shaded', k: 8, yaw: 35, pitch: 16, dist: 7.5, ch0: 'stones' }, compare: null, paused: false };
const SKIP = new Set(['quality', 'samples']);
const HARMLESS = [/GPU stall due to ReadPixels/i, /Automatic fallback to software WebGL/i];

// mulberry32, as in tests/fuzz/gen.ts
let seed = SEED >>> 0;
const rand = () => {
  seed = (seed + 0x6d2b79f5) >>> 0;
  let t = seed;
  t = Math.imul(t ^ (t >>> 15), t | 1);
  t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
  return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
};
const pick = (xs) => xs[Math.floor(rand() * xs.length)];

const quantile = (xs, q) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length ? s[Math.min(s.length - 1, Math.floor(q * s.length))] : NaN;
};
const mb = (b) => (b / 1e6).toFixed(2);

// no HMR or file watching: edits elsewhere must not reload the soaking page
const server = await createServer({ server: { port: PORT, strictPort: true, host: '127.0.0.1', hmr: false, watch: null }, logLevel: 'error' });
await server.listen();
const browser = await chromium.launch({ executablePath: chromiumPath(), args: [...GPU_ARGS, '--enable-precise-memory-info', '--js-flags=--expose-gc'] });
const errors = { page: [], console: [], compile: [], frozen: [] };

try {
  const page = await browser.newPage({ viewport: { width: 800, height: 500 } });
  page.on('pageerror', (e) => errors.page.push(e.message));
  page.on('console', (m) => {
    if (m.type() === 'error' && !HARMLESS.some((h) => h.test(m.text()))) errors.console.push(m.text());
  });
  await page.addInitScript({ content: readFileSync(new URL('./gl-objects.js', import.meta.url), 'utf8') });
  await page.addInitScript(() => {
    const w = window;
    w.__intervals = [];
    let last;
    const tick = (t) => {
      if (last !== undefined) w.__intervals.push(t - last);
      last = t;
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  });
  await page.goto(`http://127.0.0.1:${PORT}/?technique=triplanar&size=${SIZE}`);
  await page.waitForFunction(() => window.lab !== undefined);
  await page.evaluate(() => window.lab.ready);

  const call = async (what, fn, argument) => {
    const r = await Promise.race([page.evaluate(fn, argument).then(() => 'ok', (e) => `threw: ${e.message}`), new Promise((res) => setTimeout(() => res('timeout'), CALL_MS))]);
    if (r !== 'ok') errors.frozen.push(`${what}: ${r}`);
    const errs = await page.evaluate(() => window.lab.errors());
    if (errs.length > 0) errors.compile.push(`${what}: ${errs.map((e) => `${e.file}:${e.line}: ${e.message}`).join('; ')}`);
  };
  const set = (s) => call(JSON.stringify(s), (x) => window.lab.set(x), s);
  const drain = () => page.evaluate(() => window.__intervals.splice(0));
  const measure = () =>
    page.evaluate(async () => {
      for (let i = 0; i < 3; i++) {
        window.gc();
        await new Promise((r) => setTimeout(r, 50));
      }
      return { heap: performance.memory.usedJSHeapSize, gl: window.__glObjects() };
    });
  const probe = async () => {
    await set(PROBE);
    await drain();
    await page.waitForTimeout(PROBE_MS);
    return drain();
  };
  const techniques = await page.evaluate(() => window.lab.techniques().map((t) => ({ slug: t.slug, params: t.params })));
  const renderer = await page.evaluate(() => window.lab.renderer());

  // warm-up: every technique once (compiles), then the baseline
  for (const t of techniques) await set({ technique: t.slug });
  const probeBefore = await probe();
  const start = await measure();

  const counts = { technique: 0, param: 0, compare: 0, time: 0 };
  const minutes = [];
  const t0 = Date.now();
  const end = t0 + MINUTES * 60_000;
  let minuteEnd = t0 + 60_000;
  await drain();
  while (Date.now() < end) {
    const state = await page.evaluate(() => window.lab.state());
    const tech = techniques.find((t) => t.slug === state.technique) ?? techniques[0];
    const r = rand();
    if (r < 0.15) {
      counts.technique++;
      await set({ technique: pick(techniques).slug });
    } else if (r < 0.75) {
      counts.param++;
      const p = pick(tech.params.filter((x) => !SKIP.has(x.name)));
      const v = p.kind === 'choice' ? pick(p.options) : Number((p.min + Math.floor(rand() * ((p.max - p.min) / p.step + 1)) * p.step).toFixed(4));
      await set({ params: { [p.name]: v } });
    } else if (r < 0.87) {
      counts.compare++;
      await set({ compare: rand() < 0.4 ? null : pick(techniques).slug });
    } else {
      counts.time++;
      const x = rand();
      await set(x < 0.5 ? { time: Math.floor(rand() * 1200) / 10 } : x < 0.75 ? { paused: true } : { paused: false });
    }
    if (rand() < 0.3) await set({ paused: false }); // mostly running: every frame renders
    await page.waitForTimeout(200 + Math.floor(rand() * 400));
    if (Date.now() >= minuteEnd || Date.now() >= end) {
      const iv = await drain();
      const heap = await page.evaluate(() => performance.memory.usedJSHeapSize);
      minutes.push({ frames: iv.length, median: quantile(iv, 0.5), p95: quantile(iv, 0.95), heap });
      console.log(`  minute ${minutes.length}: ${iv.length} frames, frame interval median ${quantile(iv, 0.5).toFixed(1)} ms (p95 ${quantile(iv, 0.95).toFixed(1)}), heap ${mb(heap)} MB`);
      minuteEnd += 60_000;
    }
  }
  const walkMinutes = (Date.now() - t0) / 60_000;
  const probeAfter = await probe();
  const last = await measure();

  const first = minutes[0];
  const lastMin = minutes[minutes.length - 1];
  const pb = quantile(probeBefore, 0.5);
  const pa = quantile(probeAfter, 0.5);
  const total = errors.page.length + errors.console.length + errors.compile.length + errors.frozen.length;
  console.log(`\nsoak: ${walkMinutes.toFixed(1)} min of random walk (seed ${SEED}), ${SIZE}, ${renderer}`);
  console.log(`actions: ${Object.values(counts).reduce((a, b) => a + b, 0)} (${counts.technique} technique switches, ${counts.param} parameter changes, ${counts.compare} compare changes, ${counts.time} time/pause changes)`);
  console.log(`errors: ${total} (page errors ${errors.page.length}, console errors ${errors.console.length}, compile errors ${errors.compile.length}, calls that did not finish ${errors.frozen.length})`);
  for (const [k, list] of Object.entries(errors)) for (const e of list.slice(0, 5)) console.log(`  ${k}: ${e.slice(0, 300)}`);
  console.log(`JS heap after gc: ${mb(start.heap)} MB -> ${mb(last.heap)} MB (${last.heap >= start.heap ? '+' : ''}${((last.heap - start.heap) / 1e3).toFixed(0)} kB)`);
  console.log(`live GL objects: ${start.gl.total} -> ${last.gl.total} ${JSON.stringify(last.gl.live)}`);
  if (first && lastMin) {
    console.log(`frame interval, random walk: first minute median ${first.median.toFixed(1)} ms (p95 ${first.p95.toFixed(1)}, ${first.frames} frames), last minute median ${lastMin.median.toFixed(1)} ms (p95 ${lastMin.p95.toFixed(1)}, ${lastMin.frames} frames): ${(((lastMin.median - first.median) / first.median) * 100).toFixed(1)}%`);
  }
  console.log(`frame interval, fixed probe view (${PROBE_MS / 1000} s each): before ${pb.toFixed(1)} ms (${probeBefore.length} frames), after ${pa.toFixed(1)} ms (${probeAfter.length} frames): drift ${(((pa - pb) / pb) * 100).toFixed(1)}%`);
  process.exitCode = total > 0 ? 1 : 0;
} finally {
  await browser.close();
  await server.close();
}
