// npm run report:gpu -- prepare | ingest <dir>
//
// The report's cost table measured on a real GPU. No browser reaches the lent NVIDIA machine's GPU
// reliably, so the same assembled fragment sources the page compiles are timed there by a small
// native EGL + OpenGL ES 3 harness (scripts/gpu/harness.c) with GPU timer queries.
//   prepare  drive the lab in headless Chromium here, dump for every technique its fragment source,
//            uniform values and channel textures, convert the textures to raw RGBA, build the
//            harness, and write it all to .gpu/ (ignored by git, a few MB) with .gpu/run.sh.
//   (then run .gpu/run.sh on the GPU machine, carrying .gpu and .gl; see README "GPU figures")
//   ingest   read the harness output (gpu-*.jsonl, gpu-info.txt) from <dir>, write docs/report-gpu.json
//            and the GPU section of docs/report.md.
import { execFileSync } from 'node:child_process';
import { cpSync, existsSync, mkdirSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { PNG } from 'pngjs';
import { chromium } from 'playwright-core';
import { createServer } from 'vite';
import { GPU_ARGS, chromiumPath } from '../chromium.mjs';
import { bandwidthSummary, instrumented } from './bandwidth-section.mjs';
import { variants } from './variants.mjs';
import { annotateClaims, annotateRepetition, gpuSummary, renderChromium, renderGpuSection, spliceGpuSection } from './gpu-section.mjs';

const OUT = '.gpu';
const PAYLOAD = join(OUT, 'payload');

/** A shipped texture's RGBA8 rows, bottom row first, as the page uploads it (Shadertoy's vflip). */
function readRows(name) {
  const png = PNG.sync.read(readFileSync(`public/textures/${name}.png`));
  const rows = Buffer.alloc(png.data.length);
  const stride = png.width * 4;
  for (let y = 0; y < png.height; y++) png.data.copy(rows, (png.height - 1 - y) * stride, y * stride, (y + 1) * stride);
  return { rows, width: png.width, height: png.height };
}

function writeTexture(name, rgba, width, height) {
  writeFileSync(join(PAYLOAD, 'tex', `${name}.rgba`), Buffer.from(rgba.buffer, rgba.byteOffset, rgba.byteLength));
  writeFileSync(join(PAYLOAD, 'tex', `${name}.size`), `${width} ${height}\n`);
}

async function prepare() {
  rmSync(OUT, { recursive: true, force: true });
  mkdirSync(join(PAYLOAD, 'tex'), { recursive: true });
  const server = await createServer({ server: { port: 5320, strictPort: true, host: '127.0.0.1' }, logLevel: 'error' });
  await server.listen();
  const browser = await chromium.launch({ executablePath: chromiumPath(), args: GPU_ARGS });
  try {
    const page = await browser.newPage();
    await page.goto('http://127.0.0.1:5320/?t=2&size=1920x1080&gui=0');
    await page.waitForFunction(() => window.lab !== undefined);
    await page.evaluate(() => window.lab.ready);
    const slugs = await page.evaluate(() => window.lab.techniques().filter((t) => !t.slug.startsWith('user-')).map((t) => t.slug));
    // every technique at its defaults, then the options whose cost the report compares
    const runs = [{ name: 'untextured', slug: 'untextured', params: {} }, ...slugs.map((slug) => ({ name: slug, slug, params: {} })), ...variants(slugs)];
    const { buildHistogramTables, LUT_SIZE } = await server.ssrLoadModule('/src/tiling/histogram.ts');
    const { INSTRUMENT_DEFINE } = await server.ssrLoadModule('/src/shaders/prelude.ts');
    const textures = new Set();
    for (const run of runs) {
      // the tiling methods as in the report's section 1: objects=dominant, each method's own cost
      if (run.slug !== 'untextured') {
        await page.evaluate(async ({ slug, params }) => {
          const t = window.lab.techniques().find((x) => x.slug === slug);
          const has = (n) => t?.params.some((p) => p.name === n);
          await window.lab.set({ technique: slug, params: { ...(has('objects') ? { objects: 'dominant' } : {}), ...params } });
        }, run);
      }
      const st = await page.evaluate((s) => window.lab.drawState(s === 'untextured' ? s : undefined), run.slug);
      if (!st.source) throw new Error(`no source for ${run.name}`);
      writeFileSync(join(PAYLOAD, `${run.name}.frag`), st.source);
      // the same program with the debug read-outs compiled in, for the bandwidth sweep's exact
      // fetch count (u_probe); the page draws (and the harness times) the uninstrumented one
      writeFileSync(join(PAYLOAD, `${run.name}.probe.frag`), instrumented(st.source, INSTRUMENT_DEFINE));
      const uni = Object.entries(st.uniforms)
        .filter(([k]) => !/^iChannel\d$/.test(k))
        .map(([k, v]) => `${k} ${(Array.isArray(v) ? v : [v]).join(' ')}`);
      writeFileSync(join(PAYLOAD, `${run.name}.uniforms`), `${uni.join('\n')}\n`);
      const channels = run.slug === 'untextured' ? [] : [...st.channels];
      // channels the lab fills with data it computes from iChannel0's image (histogram-preserving
      // tiling's Gaussianised texture and inverse table): computed here by the same module
      const derived = await page.evaluate(() => window.lab.techniques().find((t) => t.slug === window.lab.state().technique)?.derivedChannels ?? null);
      if (derived && run.slug !== 'untextured') {
        const src = channels.find((c) => c.unit === 0)?.texture;
        if (!src) throw new Error(`${run.name}: derived channels without an iChannel0 image`);
        if (!textures.has(`gauss-${src}`)) {
          const img = readRows(src);
          const t = buildHistogramTables(img.rows, img.width, img.height);
          writeTexture(`gauss-${src}`, t.gauss, t.width, t.height);
          writeFileSync(join(PAYLOAD, 'tex', `lut-${src}.f32`), Buffer.from(t.lut.buffer, t.lut.byteOffset, t.lut.byteLength));
          writeFileSync(join(PAYLOAD, 'tex', `lut-${src}.size`), `${LUT_SIZE} ${3 * t.levels} float\n`);
        }
        textures.add(`gauss-${src}`).add(`lut-${src}`);
        channels.push({ unit: derived.gauss, texture: `gauss-${src}`, derived: true }, { unit: derived.table, texture: `lut-${src}`, derived: true });
      }
      const unbound = [1, 2, 3].filter((u) => new RegExp(`tilingMethod[\\s\\S]*\\biChannel${u}\\b`).test(st.source) && !channels.some((c) => c.unit === u));
      if (unbound.length > 0) console.warn(`${run.name}: iChannel${unbound.join(', iChannel')} unbound: its GPU time would not be comparable`);
      writeFileSync(join(PAYLOAD, `${run.name}.channels`), channels.map((c) => `${c.unit} ${c.texture}\n`).join(''));
      for (const c of channels) {
        if (c.derived) continue;
        if (!textures.has(c.texture)) {
          const img = readRows(c.texture);
          writeTexture(c.texture, img.rows, img.width, img.height);
        }
        textures.add(c.texture);
      }
    }
    const list = runs.map((r) => r.name);
    writeFileSync(join(PAYLOAD, 'list.txt'), `${list.join('\n')}\n`);
    const renderer = await page.evaluate(() => window.lab.renderer());
    writeFileSync(join(OUT, 'prepared.json'), JSON.stringify({ techniques: list, textures: [...textures], swiftshaderRenderer: renderer, at: new Date().toISOString() }, null, 2));
  } finally {
    await browser.close();
    await server.close();
  }
  for (const f of ['harness.c', 'bandwidth.c', 'gl-common.h', 'run.sh']) cpSync(join('scripts/gpu', f), join(OUT, f));
  // the GPU machine has gcc but no EGL/GLES headers: carry them, for run.sh's fallback build there
  for (const h of ['EGL', 'GLES2', 'GLES3', 'KHR']) if (existsSync(`/usr/include/${h}`)) cpSync(`/usr/include/${h}`, join(OUT, 'include', h), { recursive: true });
  for (const bin of ['harness', 'bandwidth']) {
    try {
      execFileSync('gcc', ['-O2', '-o', join(OUT, bin), join(OUT, `${bin}.c`), '-lEGL', '-lGLESv2', '-lm'], { stdio: 'inherit' });
    } catch {
      console.warn(`gcc or the EGL/GLES headers are missing here (apt-get install gcc libegl-dev libgles-dev); run.sh compiles ${bin} on the GPU machine if it can`);
    }
  }
  const files = readdirSync(PAYLOAD).length;
  console.log(`prepared ${OUT}/ (${files} payload files). Next: on the GPU machine, carrying .gpu and .gl, run: bash .gpu/run.sh`);
}

/** The labels of the methods (and blends) that break all three tiling cues on every texture of the report's repetition table. */
async function allCueBreakers() {
  if (!existsSync('docs/repetition.json')) return null;
  const data = JSON.parse(readFileSync('docs/repetition.json', 'utf8'));
  const server = await createServer({ server: { middlewareMode: true }, appType: 'custom', logLevel: 'error' });
  try {
    const { breakingAllCues } = await server.ssrLoadModule('/src/report/markdown-repetition.ts');
    return breakingAllCues(data);
  } finally {
    await server.close();
  }
}

async function ingest(dir) {
  if (!dir || !existsSync(dir)) throw new Error(`ingest: folder "${dir}" with the harness output not found`);
  const info = existsSync(join(dir, 'gpu-info.txt')) ? readFileSync(join(dir, 'gpu-info.txt'), 'utf8') : '';
  const runs = readdirSync(dir)
    .filter((f) => /^gpu-.*\.jsonl$/.test(f))
    .map((f) => readFileSync(join(dir, f), 'utf8').split('\n').filter(Boolean).map((l) => JSON.parse(l)));
  if (runs.length === 0) throw new Error(`ingest: no gpu-*.jsonl in ${dir}`);
  const summary = gpuSummary(runs, info);
  // the headless-Chromium attempts of the same session, if any (.gpuprobe, see README)
  const json = (f) => JSON.parse(readFileSync(join(dir, f), 'utf8'));
  const files = readdirSync(dir).sort();
  const tries = files.includes('chromium-tries.json') ? json('chromium-tries.json') : [];
  const measures = files.filter((f) => /^chromium-.*-\d+x\d+\.json$/.test(f)).map(json);
  const bench = files.filter((f) => /^chromium-.*-bench\.json$/.test(f)).map(json)[0] ?? null;
  const facts = files.includes('chromium-facts.txt') ? readFileSync(join(dir, 'chromium-facts.txt'), 'utf8') : '';
  // the bandwidth sweep (bandwidth.c), if it ran
  const bw = files.filter((f) => /^bw-.*\.jsonl$/.test(f)).map((f) => readFileSync(join(dir, f), 'utf8').split('\n').filter(Boolean).map((l) => JSON.parse(l)));
  summary.bandwidth = bw.length ? bandwidthSummary(bw, info) : null;
  summary.chromium = tries;
  summary.deviceTries = files.includes('device-tries.txt') ? readFileSync(join(dir, 'device-tries.txt'), 'utf8').split('\n').filter((l) => l.trim()) : [];
  summary.chromiumMeasures = measures;
  summary.chromiumBench = bench;
  summary.breakers = await allCueBreakers();
  writeFileSync('docs/report-gpu.json', `${JSON.stringify(summary, null, 2)}\n`);
  summary.chromiumLines = renderChromium(tries, measures, bench, facts, summary.sizes);
  const report = existsSync('docs/report.md') ? readFileSync('docs/report.md', 'utf8') : '# Report\n';
  writeFileSync('docs/report.md', annotateRepetition(annotateClaims(spliceGpuSection(report, renderGpuSection(summary, tries)), summary), summary));
  console.log(`wrote docs/report-gpu.json and the GPU section of docs/report.md (${summary.renderer})`);
}

const [cmd, arg] = process.argv.slice(2);
if (cmd === 'prepare') await prepare();
else if (cmd === 'ingest') await ingest(arg);
else {
  console.error('usage: npm run report:gpu -- prepare | ingest <dir>');
  process.exit(2);
}
