// `npm run bench`: the lab's speed figures, each printed beside the baseline it is judged against
// (measured in the same run) with their ratio, and written as JSON to bench.json (BENCH_JSON=path)
// for comparison between runs:
//   - hot reload: shader file written -> first frame drawn with the new program (dev server + HMR),
//     against compiling, linking and drawing the same source with raw WebGL in the same page;
//   - navigation -> first complete frame, from a blank tab and from a running lab, against raw
//     compile+link+draw plus the texture upload;
//   - typing in the editor and dragging the k slider: input event -> the frame after it is painted,
//     default layout (1400x860, editor open), per technique, against the 50 ms target;
//   - the app's own JS time per frame outside the draw call, against the 0.1 ms target;
//   - each technique's shaded program (instrumentation compiled out) against its instrumented
//     variant (fetch counter, weights, debug colours), interleaved in one lab.measure();
//   - capture: lab.screenshot at 320x180, 1920x1080 and 8192x4608 (tiled), time and peak memory
//     (resident memory of the whole browser process tree, sampled every 100 ms, above its level
//     before the shot), beside one plain frame at 320x180 plus readback in the same page;
//   - the histogram-preserving tables (src/tiling/histogram.ts) built from a 512x512 and a 2048x2048
//     image, in Node (the transform math alone: the page adds a read-back and an upload), beside
//     the 512x512 build (how it scales with the pixel count);
//   - the reference at 480x270, N = 8 (triplanar, orbit): the filtered reference alone, with its
//     noise estimate (N/2 too) and refined as lab.reference and the report render it (the default
//     refine levels), beside quality=brute, the former mode (every fetch at the finest mip),
//     interleaved so load drift hits all alike; and triplanar and tiling-hex refined beside their
//     plain reference + noise (refine=0, the design before refinement); triplanar refined with
//     reflight=linear (rays and material in linear light) beside the default, reflight=encoded; both
//     refined with the default grid (refgrid=adaptive) beside the N x N one (refgrid=square), and
//     with the default refinement rule (1, 2, 4 levels, refine 3) beside the one before (2, 2); and
//     triplanar and biplanar refined beside the same with every fetch read (lab.reference
//     everyFetch: blend terms of weight 0 read their texel too, as before session 23; same image).
// Renders on SwiftShader (CPU): absolute numbers are this machine's, ratios are the point.
// BENCH_RUNS (default 7) repeats; BENCH_ONLY=hot,first,typing,cpu,instrument,capture,histogram,reference picks sections;
// BENCH_TECHNIQUES=a,b the typing section's techniques (default all);
// BENCH_DRAWS (default 7) draws per program and round in the instrument section; BENCH_REF_RUNS
// (default 2) repeats of the reference section; BENCH_REF_TECHNIQUES=a,b its techniques (default
// triplanar,tiling-hex,biplanar); BENCH_PORT the server port; BENCH_TYPING_QUERY
// more URL parameters for the typing pages (e.g. &budget=20); BENCH_LATENCY_SAMPLES (default 40)
// inputs per typing and slider figure.
import { execFileSync } from 'node:child_process';
import { readFileSync, writeFileSync } from 'node:fs';
import { chromium } from 'playwright-core';
import { createServer } from 'vite';
import { GPU_ARGS, chromiumPath } from './chromium.mjs';
import { median } from './stats.mjs';

const RUNS = Number(process.env.BENCH_RUNS ?? 7);
const ONLY = (process.env.BENCH_ONLY ?? 'hot,first,typing,cpu,instrument,capture,histogram,reference').split(',');
const REF_RUNS = Number(process.env.BENCH_REF_RUNS ?? 2);
const FILE = 'shaders/techniques/triplanar.glsl';
const QUERY = '?technique=triplanar&size=480x270&gui=0';
const OUT = process.env.BENCH_JSON ?? 'bench.json';

// inputs per typing/slider figure: with 16 the p95 was the largest sample; with 40 it is the 39th
const LATENCY_SAMPLES = Number(process.env.BENCH_LATENCY_SAMPLES ?? 40);
const p95 = (xs) => [...xs].sort((a, b) => a - b)[Math.min(xs.length - 1, Math.floor(0.95 * xs.length))];
const spread = (xs) => ({ median: median(xs), min: Math.min(...xs), max: Math.max(...xs), p95: p95(xs), n: xs.length });
const figures = [];
/** One figure beside its baseline: printed as a line, kept for bench.json. */
function figure(name, value, baseline, unit = 'ms', baselineName = '') {
  const v = typeof value === 'number' ? spread([value]) : spread(value);
  const b = typeof baseline === 'number' ? spread([baseline]) : spread(baseline);
  const ratio = v.median / b.median;
  figures.push({ name, unit, value: v, baseline: { name: baselineName, ...b }, ratio });
  const d = unit === 'x' ? 2 : Math.abs(v.median) < 1 ? 3 : 1; // ratios and sub-millisecond figures (the app's JS per frame) keep their digits
  const f = (s) => (s.n > 1 ? `${s.median.toFixed(d)} ${unit} (min ${s.min.toFixed(d)}, p95 ${s.p95.toFixed(d)}, n=${s.n})` : `${s.median.toFixed(3)} ${unit}`);
  console.log(`${name.padEnd(44)} ${f(v).padEnd(40)} vs ${baselineName.padEnd(30)} ${f(b).padEnd(36)} ratio ${ratio.toFixed(2)}`);
}

// BENCH_PORT: another port, where a second checkout benches at the same time
const PORT = Number(process.env.BENCH_PORT ?? 5310);
const server = await createServer({ server: { port: PORT, strictPort: true, host: '127.0.0.1' }, logLevel: 'error' });
await server.listen();
const base = `http://127.0.0.1:${PORT}/`;
const browser = await chromium.launch({ executablePath: chromiumPath(), args: GPU_ARGS });
const original = readFileSync(FILE, 'utf8');
// the benchmark rewrites a shipped shader: put it back however the run ends
for (const sig of ['SIGINT', 'SIGTERM']) {
  process.on(sig, () => {
    writeFileSync(FILE, original);
    process.exit(130);
  });
}

/**
 * The assembled source of the current program, compiled, linked and drawn with bare WebGL; ms per
 * run. The draw is the lab's frame: the same uniforms (lab.drawState) and the same textures with
 * mipmaps and the page's sampler state, uploaded before the clock starts, so the baseline pays the
 * same GPU work (with uniforms left at 0 the camera collapses and the frame costs next to nothing).
 */
const rawCompile = (page, runs) =>
  page.evaluate(async (runs) => {
    const st = window.lab.drawState();
    const src = st.source;
    const aniso = Number(window.lab.state().params.aniso ?? 1);
    const images = await Promise.all(st.channels.map(async (c) => ({ unit: c.unit, img: await createImageBitmap(await (await fetch(`/textures/${c.texture}.png`)).blob(), { imageOrientation: 'flipY' }) })));
    const vs = `#version 300 es\nvoid main(){vec2 p=vec2(float((gl_VertexID<<1)&2),float(gl_VertexID&2));gl_Position=vec4(p*2.0-1.0,0.0,1.0);}`;
    const out = [];
    for (let i = 0; i < runs; i++) {
      const c = document.createElement('canvas');
      c.width = 480; c.height = 270;
      const gl = c.getContext('webgl2', { preserveDrawingBuffer: true });
      const ext = gl.getExtension('EXT_texture_filter_anisotropic');
      for (const { unit, img } of images) {
        gl.activeTexture(gl.TEXTURE0 + unit);
        gl.bindTexture(gl.TEXTURE_2D, gl.createTexture());
        gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, gl.RGBA, gl.UNSIGNED_BYTE, img);
        gl.generateMipmap(gl.TEXTURE_2D);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR_MIPMAP_LINEAR);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.REPEAT);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.REPEAT);
        if (ext && aniso > 1) gl.texParameterf(gl.TEXTURE_2D, ext.TEXTURE_MAX_ANISOTROPY_EXT, aniso);
      }
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
      const t0 = performance.now();
      const mk = (type, s) => { const sh = gl.createShader(type); gl.shaderSource(sh, s); gl.compileShader(sh); return sh; };
      const p = gl.createProgram();
      gl.attachShader(p, mk(gl.VERTEX_SHADER, vs));
      gl.attachShader(p, mk(gl.FRAGMENT_SHADER, `${src}\n// run ${i} ${Math.random()}`)); // defeat the program cache
      gl.linkProgram(p);
      gl.useProgram(p);
      const n = gl.getProgramParameter(p, gl.ACTIVE_UNIFORMS) ?? 0;
      for (let u = 0; u < n; u++) {
        const info = gl.getActiveUniform(p, u);
        const name = info.name.replace(/\[0\]$/, '');
        const loc = gl.getUniformLocation(p, info.name);
        const m = /^iChannel(\d)$/.exec(name);
        if (m) { gl.uniform1i(loc, Number(m[1])); continue; }
        const v = st.uniforms[name];
        if (v === undefined) continue;
        const a = Array.isArray(v) ? v : [v];
        if (info.type === gl.INT || info.type === gl.BOOL) gl.uniform1iv(loc, a.map(Math.round));
        else if (info.type === gl.FLOAT) gl.uniform1fv(loc, a);
        else if (info.type === gl.FLOAT_VEC2) gl.uniform2fv(loc, a);
        else if (info.type === gl.FLOAT_VEC3) gl.uniform3fv(loc, a);
        else if (info.type === gl.FLOAT_VEC4) gl.uniform4fv(loc, a);
      }
      gl.bindVertexArray(gl.createVertexArray());
      gl.drawArrays(gl.TRIANGLES, 0, 3);
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
      out.push(performance.now() - t0);
      if (!gl.getProgramParameter(p, gl.LINK_STATUS)) throw new Error(gl.getProgramInfoLog(p));
      gl.getExtension('WEBGL_lose_context')?.loseContext();
    }
    return out;
  }, runs);

/** Decoding and uploading the current technique's textures with mipmaps, bare WebGL; ms per run. */
const rawUpload = (page, runs) =>
  page.evaluate(async (runs) => {
    const names = ['ch0', 'ch1', 'ch2', 'ch3'].map((k) => window.lab.state().params[k]).filter((n) => typeof n === 'string');
    const blobs = await Promise.all(names.map((n) => fetch(`/textures/${n}.png`).then((r) => r.blob())));
    const out = [];
    for (let i = 0; i < runs; i++) {
      const gl = document.createElement('canvas').getContext('webgl2');
      const t0 = performance.now();
      for (const b of blobs) {
        const img = await createImageBitmap(b);
        const t = gl.createTexture();
        gl.bindTexture(gl.TEXTURE_2D, t);
        gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, gl.RGBA, gl.UNSIGNED_BYTE, img);
        gl.generateMipmap(gl.TEXTURE_2D);
      }
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
      out.push(performance.now() - t0);
      gl.getExtension('WEBGL_lose_context')?.loseContext();
    }
    return out;
  }, runs);

/**
 * When the GPU is through the page's first frame (performance.now() in the page): lab.ready settles
 * when that frame is submitted, and a 1-pixel read of the canvas waits until it is done.
 */
const firstFrameDone = (page) =>
  page.evaluate(async () => {
    await window.lab.ready;
    const gl = document.getElementById('view').getContext('webgl2');
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
    return performance.now();
  });

/** Input event -> the frame after it is painted (the second animation frame after the event), ms. */
async function inputLatency(page, act, samples) {
  await page.evaluate(() => {
    window.__lat = [];
    const mark = (e) => {
      const t0 = e.timeStamp;
      requestAnimationFrame(() => requestAnimationFrame(() => window.__lat.push(performance.now() - t0)));
    };
    window.__latMark = mark;
    window.addEventListener('keydown', mark, true);
    window.addEventListener('pointermove', mark, true);
  });
  for (let i = 0; i < samples; i++) {
    await act(i);
    await page.waitForTimeout(120);
  }
  await page.waitForTimeout(500);
  return page.evaluate(() => {
    window.removeEventListener('keydown', window.__latMark, true);
    window.removeEventListener('pointermove', window.__latMark, true);
    return window.__lat;
  });
}

try {
  const page = await browser.newPage({ viewport: { width: 800, height: 500 } });
  const renderer = await (async () => {
    await page.goto(base + QUERY);
    await page.waitForFunction(() => window.lab !== undefined);
    await page.evaluate(() => window.lab.ready);
    return page.evaluate(() => window.lab.renderer());
  })();
  console.log(`renderer: ${renderer}\n`);
  const raw = await rawCompile(page, RUNS);

  if (ONLY.includes('first')) {
    // two ways in, interleaved: a link opened in a fresh tab (what a new user sees), and a reload
    // of a running lab, whose new page also waits for the old one to go (its WebGL context, the
    // frame in flight: ~300 ms here before the new page's HTML is even parsed)
    const opened = [];
    const reloaded = [];
    // until the GPU is through the first frame (the baseline's draw ends the same way), so the old
    // page is idle too when the next navigation starts
    for (let i = 0; i < RUNS; i++) {
      await page.goto('about:blank');
      await page.goto(base + QUERY + `&t=${i}`);
      await page.waitForFunction(() => window.lab !== undefined);
      opened.push(await firstFrameDone(page));
      await page.goto(base + QUERY + `&t=${i}.5`);
      await page.waitForFunction(() => window.lab !== undefined);
      reloaded.push(await firstFrameDone(page));
    }
    const upload = await rawUpload(page, RUNS);
    const baseline = raw.map((r, i) => r + (upload[i] ?? 0));
    figure('open in a new tab -> first complete frame', opened, baseline, 'ms', 'raw compile+draw + upload');
    figure('lab -> lab navigation -> first frame', reloaded, baseline, 'ms', 'raw compile+draw + upload');
  }

  if (ONLY.includes('hot')) {
    await page.goto(base + QUERY);
    await page.evaluate(() => window.lab.ready);
    const hot = [];
    const hmr = [];
    const hops = [];
    // the baseline interleaved, one raw compile before each reload (lab paused meanwhile, as for
    // the first baseline): this machine's speed drifts between minutes by as much as the target's margin
    const rawHot = [];
    await page.evaluate(() => window.addEventListener('lab:shaders', () => { window.__hmrAt = performance.timeOrigin + performance.now(); }));
    for (let i = 0; i < RUNS; i++) {
      await page.evaluate(() => window.lab.set({ paused: true }));
      rawHot.push(...(await rawCompile(page, 1)));
      await page.evaluate(() => window.lab.set({ paused: false }));
      await page.waitForTimeout(300); // time running: frames of the old program in flight
      const v0 = await page.evaluate(() => window.lab.programVersion());
      const waiter = page.evaluate((v) => new Promise((resolve) => {
        const canvas = document.getElementById('view');
        const gl = canvas.getContext('webgl2');
        const px = new Uint8Array(4);
        const poll = () => {
          // the whole new image on the canvas (an idle slow frame is drawn in strips: the last one)
          if (window.lab.frameStats().shownVersion > v) {
            // that frame has been submitted in this rAF turn; wait until it is done
            requestAnimationFrame(() => { gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px); resolve(performance.timeOrigin + performance.now()); });
          } else requestAnimationFrame(poll);
        };
        poll();
      }), v0);
      const written = Date.now();
      const edited = original.replace(/^(\s*fragColor = [^;]+);/m, `$1 * ${(1 - i * 0.01).toFixed(2)};`);
      if (edited === original) throw new Error(`bench: no "fragColor = ...;" line to edit in ${FILE}`);
      writeFileSync(FILE, edited);
      const done = await waiter;
      hot.push(done - written);
      hmr.push((await page.evaluate(() => window.__hmrAt)) - written);
      const t = await page.evaluate(() => window.lab.reloadTrace());
      hops.push({ watcher: t.changedAt - written, message: t.receivedAt - t.changedAt, event: t.eventAt - t.receivedAt, rebuild: t.rebuiltAt - t.eventAt, toFrame: t.drawnAt - t.rebuiltAt, gpu: done - t.drawnAt });
      await page.waitForTimeout(200); // the late-save guard looks at the file again after 120 ms
    }
    writeFileSync(FILE, original);
    figure('hot reload, time running (write -> frame)', hot, rawHot, 'ms', 'raw compile+link+draw');
    figure('  of it: write -> sources event in the page', hmr, rawHot, 'ms', 'raw compile+link+draw');
    // each reload over the raw compile measured just before it: steadier than the medians' ratio
    const paired = hot.map((h, i) => h / rawHot[i]);
    figure('  each reload over its own baseline', paired, 1.3, 'x', 'target');
    const hop = (k) => median(hops.map((h) => h[k]));
    console.log(`  hops (medians): save -> dev server ${hop('watcher').toFixed(1)} ms, -> page message ${hop('message').toFixed(1)} ms, -> sources event ${hop('event').toFixed(1)} ms, include resolution + compile ${hop('rebuild').toFixed(1)} ms, -> frame submitted ${hop('toFrame').toFixed(1)} ms, -> GPU done ${hop('gpu').toFixed(1)} ms`);
    figures.push({ name: 'hot reload hops', unit: 'ms', hops: Object.fromEntries(['watcher', 'message', 'event', 'rebuild', 'toFrame', 'gpu'].map((k) => [k, hop(k)])) });
  }

  if (ONLY.includes('cpu')) {
    // performance.now() is coarsened to 0.1 ms (plus jitter) unless the page is cross-origin
    // isolated: the lab's document is served here with COOP/COEP, so the clock ticks in 5 us
    const isolated = await browser.newPage({ viewport: { width: 800, height: 500 } });
    await isolated.route((u) => u.pathname === '/', async (route) => {
      const r = await route.fetch();
      await route.fulfill({ response: r, headers: { ...r.headers(), 'cross-origin-opener-policy': 'same-origin', 'cross-origin-embedder-policy': 'require-corp' } });
    });
    await page.goto('about:blank'); // no other lab draws meanwhile
    const runs = [];
    for (let i = 0; i < 3; i++) {
      await isolated.goto(base + QUERY);
      await isolated.evaluate(() => window.lab.ready);
      await isolated.evaluate(() => window.lab.set({ paused: false }));
      await isolated.waitForTimeout(4000);
      runs.push(await isolated.evaluate(() => ({ isolated: crossOriginIsolated, ...window.lab.frameStats() })));
    }
    if (!runs.every((r) => r.isolated)) console.log('  (the page was not cross-origin isolated: times are coarsened to 0.1 ms)');
    figure('app JS per frame outside the draw, p95', runs.map((r) => r.p95Ms), 0.1, 'ms', 'target');
    figure('app JS per frame outside the draw, median', runs.map((r) => r.medianMs), 0.1, 'ms', 'target');
    await isolated.close();
  }

  if (ONLY.includes('typing')) {
    // the other page's lab must not draw meanwhile: headless, every page is visible and animates,
    // and its frames would take the CPU (and the compositor) from the page being typed into
    await page.goto('about:blank');
    // the default layout a new user sees: editor open, panel, canvas in its column
    const big = await browser.newPage({ viewport: { width: 1400, height: 860 } });
    const slugs = await (async () => {
      await big.goto(base);
      await big.waitForFunction(() => window.lab !== undefined);
      await big.evaluate(() => window.lab.ready);
      const all = await big.evaluate(() => window.lab.techniques().map((t) => t.slug));
      const only = process.env.BENCH_TECHNIQUES?.split(',');
      return only ? all.filter((s) => only.includes(s)) : all;
    })();
    // the floor under every figure below: the same window with no lab, a textarea typed into,
    // alone and beside a WebGL canvas of the lab's canvas size presented every animation frame
    // (what a running lab makes the page composite each frame, whatever its shader costs)
    const canvasSize = await big.evaluate(() => { const c = document.getElementById('view'); return [c.width, c.height]; });
    for (const withCanvas of [false, true]) {
      await big.setContent(`<textarea id=t style="width:400px;height:300px"></textarea>${withCanvas ? `<canvas id=c width=${canvasSize[0]} height=${canvasSize[1]}></canvas>` : ''}`);
      if (withCanvas) await big.evaluate(() => { const gl = document.getElementById('c').getContext('webgl2'); const f = () => { gl.clearColor(Math.random(), 0.3, 0.3, 1); gl.clear(gl.COLOR_BUFFER_BIT); requestAnimationFrame(f); }; requestAnimationFrame(f); });
      await big.locator('#t').click();
      const floor = await inputLatency(big, () => big.keyboard.type('x'), LATENCY_SAMPLES);
      figure(`typing floor: bare page${withCanvas ? ` + ${canvasSize.join('x')} canvas` : ''}`, floor, 50, 'ms', 'target (p95 target 100)');
    }
    for (const slug of slugs) {
      await big.goto(`${base}?technique=${slug}${process.env.BENCH_TYPING_QUERY ?? ''}`);
      await big.waitForFunction(() => window.lab !== undefined);
      // typing into a loaded page: the first frame is drawn whole (at 1070x602 on SwiftShader, over
      // a second for the heavier techniques, during which every input waits)
      await firstFrameDone(big);
      // a comment line typed at the end of the file: compiles (debounced) to the same image
      await big.locator('#editor .cm-content').click();
      await big.keyboard.press('Control+End');
      await big.keyboard.type('\n// ', { delay: 20 });
      const typing = await inputLatency(big, () => big.keyboard.type('x'), LATENCY_SAMPLES);
      if (process.env.BENCH_SAMPLES_LOG) console.log(`  ${slug} typing samples: ${typing.map((x) => x.toFixed(0)).join(' ')}`);
      const k = big.locator('#panel .lil-slider, #panel .slider').first();
      const box = await k.boundingBox();
      const slider = box
        ? await inputLatency(big, async (i) => {
            await big.mouse.move(box.x + box.width * (0.2 + 0.03 * (i % 20)), box.y + box.height / 2);
            if (i === 0) await big.mouse.down();
          }, LATENCY_SAMPLES + 1).then((xs) => xs.slice(1)) // the first move only grabs the slider
        : [];
      await big.mouse.up();
      figure(`typing, keydown -> painted: ${slug}`, typing, 50, 'ms', 'target (p95 target 100)');
      if (slider.length > 0) figure(`dragging a slider, input -> painted: ${slug}`, slider, 50, 'ms', 'target (p95 target 100)');
      await big.evaluate(() => localStorage.clear());
    }
    await big.close();
  }

  if (ONLY.includes('instrument')) {
    await page.goto(base + '?technique=triplanar&size=480x270&gui=0&t=2');
    await page.evaluate(() => window.lab.ready);
    const slugs = await page.evaluate(() => window.lab.techniques().map((t) => t.slug));
    const rounds = [];
    // BENCH_DRAWS: draws per technique and variant in each of the 3 interleaved rounds
    const draws = Number(process.env.BENCH_DRAWS ?? 7);
    for (let r = 0; r < 3; r++) rounds.push(await page.evaluate(({ techniques, draws }) => window.lab.measure({ techniques, reference: false, instrumented: true, draws }), { techniques: slugs, draws }));
    for (const slug of slugs) {
      const rows = rounds.map((m) => m.rows.find((x) => x.technique === slug));
      figure(`shaded program: ${slug}`, rows.map((x) => x.gpu.medianMs), rows.map((x) => x.instrumented.gpu.medianMs), 'ms', 'instrumented variant');
    }
  }
  if (ONLY.includes('capture')) await benchCapture(page);
  if (ONLY.includes('histogram')) {
    const builds = await histogramBuilds();
    for (const [size, ms] of builds) figure(`histogram tables, ${size}x${size} image`, ms, builds[0][1], 'ms', 'the 512x512 build');
  }
  if (ONLY.includes('reference')) {
    // the plain N x N reference (refine 0, the design before refinement) and the default, refined
    // where N/2 and N disagree; triplanar, and tiling-hex (the most refined) beside its plain one;
    // and the default grid (refgrid=adaptive) beside the N x N one (aspect 1, before session 20)
    // and the default rule (thresholds 1, 2, 4 levels, refine 3) beside the one before session 21 (2 levels, refine 2)
    // `params`: page parameters the reference reads (reflight), set before the clock starts and reset after
    const BEFORE_RULE = { quality: 'reference', refine: 2, thresholds: [2, 2] };
    const time = (o) => page.evaluate(async ({ params, ...o }) => {
      if (params) await window.lab.set({ params });
      const t0 = performance.now();
      const r = await window.lab.reference(o);
      const ms = performance.now() - t0;
      if (params) await window.lab.set({ params: { reflight: 'encoded' } });
      return [ms, r.noise?.refined ?? []];
    }, o);
    const refinedAs = {};
    const EVERY = { quality: 'reference', everyFetch: true };
    const MODES = {
      triplanar: { brute: { quality: 'brute', noise: false }, reference: { quality: 'reference', noise: false, refine: 0 }, 'reference + noise': { quality: 'reference', noise: true, refine: 0 }, 'reference + noise, refined': { quality: 'reference' }, 'reference + noise, refined, rule before': BEFORE_RULE, 'reference + noise, refined, refgrid=square': { quality: 'reference', aspect: 1 }, 'reference + noise, refined, reflight=linear': { quality: 'reference', params: { reflight: 'linear' } }, 'reference + noise, refined, every fetch': EVERY },
      'tiling-hex': { 'reference + noise': { quality: 'reference', noise: true, refine: 0 }, 'reference + noise, refined': { quality: 'reference' }, 'reference + noise, refined, rule before': BEFORE_RULE, 'reference + noise, refined, refgrid=square': { quality: 'reference', aspect: 1 } },
      biplanar: { 'reference + noise, refined': { quality: 'reference' }, 'reference + noise, refined, every fetch': EVERY },
    };
    for (const slug of (process.env.BENCH_REF_TECHNIQUES ?? 'triplanar,tiling-hex,biplanar').split(',')) {
      if (!MODES[slug]) throw new Error(`BENCH_REF_TECHNIQUES: ${slug} is not one of ${Object.keys(MODES).join(', ')}`);
      await page.goto(`${base}?technique=${slug}&size=480x270&gui=0&t=2&samples=8`);
      await page.evaluate(() => window.lab.ready);
      const modes = MODES[slug];
      const took = Object.fromEntries(Object.keys(modes).map((k) => [k, []]));
      for (let i = 0; i < REF_RUNS; i++) {
        for (const [name, opts] of Object.entries(modes)) {
          const [ms, refined] = await time(opts);
          took[name].push(ms);
          if (refined.length > 0) refinedAs[opts.params ? 'linear' : opts.aspect === 1 ? `${slug} square` : opts.thresholds ? `${slug} before` : opts.everyFetch ? `${slug} every` : slug] = refined.map((l) => `${l.pixels} px at ${l.n}`).join(', ');
        }
      }
      if (slug === 'triplanar') for (const name of ['reference', 'reference + noise', 'reference + noise, refined']) figure(`reference 480x270 N=8, triplanar, ${name}`, took[name], took.brute, 'ms', 'brute force (quality=brute)');
      if (modes['reference + noise']) figure(`reference 480x270 N=8, ${slug}, refined (${refinedAs[slug] ?? 'nothing'})`, took['reference + noise, refined'], took['reference + noise'], 'ms', 'the plain reference + noise (refine=0)');
      if (modes['reference + noise, refined, rule before']) figure(`reference 480x270 N=8, ${slug}, refined, thresholds 1, 2, 4 (${refinedAs[slug] ?? 'nothing'})`, took['reference + noise, refined'], took['reference + noise, refined, rule before'], 'ms', `the rule before session 21, refine 2 at 2 levels each (${refinedAs[`${slug} before`] ?? 'nothing'})`);
      if (modes['reference + noise, refined, refgrid=square']) figure(`reference 480x270 N=8, ${slug}, refined, refgrid=adaptive (${refinedAs[slug] ?? 'nothing'})`, took['reference + noise, refined'], took['reference + noise, refined, refgrid=square'], 'ms', `the same, refgrid=square (N x N: ${refinedAs[`${slug} square`] ?? 'nothing'})`);
      if (modes['reference + noise, refined, every fetch']) figure(`reference 480x270 N=8, ${slug}, refined, weight-0 terms read nothing (${refinedAs[slug] ?? 'nothing'})`, took['reference + noise, refined'], took['reference + noise, refined, every fetch'], 'ms', `the same, every fetch read (everyFetch, before session 23: ${refinedAs[`${slug} every`] ?? 'nothing'})`);
      if (slug === 'triplanar') figure(`reference 480x270 N=8, triplanar, refined, reflight=linear (${refinedAs.linear ?? 'nothing'})`, took['reference + noise, refined, reflight=linear'], took['reference + noise, refined'], 'ms', 'the same, reflight=encoded (the default)');
    }
  }
  writeFileSync(OUT, `${JSON.stringify({ renderer, runs: RUNS, date: new Date().toISOString(), figures }, null, 2)}\n`);
  console.log(`\n${figures.length} figures written to ${OUT}`);
} finally {
  writeFileSync(FILE, original);
  await browser.close();
  await server.close();
}

/** Resident memory (MB) of every process descended from this one: the browser and its helpers. */
function treeRssMb() {
  const rows = execFileSync('ps', ['-e', '-o', 'pid=,ppid=,rss='], { encoding: 'utf8' }).trim().split('\n').map((l) => l.trim().split(/\s+/).map(Number));
  const kids = new Map();
  for (const [pid, ppid] of rows) kids.set(ppid, [...(kids.get(ppid) ?? []), pid]);
  const rss = new Map(rows.map(([pid, , kb]) => [pid, kb]));
  let kb = 0;
  const walk = (pid) => {
    for (const c of kids.get(pid) ?? []) {
      kb += rss.get(c) ?? 0;
      walk(c);
    }
  };
  walk(process.pid);
  return kb / 1024;
}

async function benchCapture(page) {
  await page.goto(`${base}?technique=triplanar&t=2&size=320x180&gui=0`);
  await page.evaluate(() => window.lab.ready);
  const frame = [];
  for (let i = 0; i < RUNS; i++) frame.push(await page.evaluate(async () => { const t = performance.now(); await window.lab.set({}); window.lab.pixels(); return performance.now() - t; }));
  for (const [w, h, runs] of [[320, 180, RUNS], [1920, 1080, 3], [8192, 4608, 1]]) {
    const times = [];
    let peak = 0;
    let bytes = 0;
    for (let i = 0; i < runs; i++) {
      await page.evaluate(() => new Promise((r) => setTimeout(r, 300))); // let the last shot's buffers go
      const before = treeRssMb();
      let high = before;
      const poll = setInterval(() => (high = Math.max(high, treeRssMb())), 100);
      const r = await page.evaluate(async ([width, height]) => {
        const t = performance.now();
        const b = await window.lab.screenshot({ width, height });
        return { ms: performance.now() - t, bytes: b.size };
      }, [w, h]);
      clearInterval(poll);
      high = Math.max(high, treeRssMb());
      times.push(r.ms);
      bytes = r.bytes;
      peak = Math.max(peak, high - before);
    }
    figure(`screenshot ${w}x${h} (peak memory +${peak.toFixed(0)} MB, PNG ${(bytes / 1e6).toFixed(2)} MB)`, times, frame, 'ms', 'one 320x180 frame + readback');
  }
}

/** Build times of the histogram tables: the stones (512x512) and the stones tiled 4x4 (2048x2048). */
async function histogramBuilds() {
  const { PNG } = await import('pngjs');
  const { buildHistogramTables } = await server.ssrLoadModule('/src/tiling/histogram.ts');
  const stones = PNG.sync.read(readFileSync('public/textures/stones.png'));
  const big = new Uint8Array(2048 * 2048 * 4);
  for (let y = 0; y < 2048; y++) for (let x = 0; x < 2048; x++) big.set(stones.data.subarray(4 * ((y % 512) * 512 + (x % 512)), 4 * ((y % 512) * 512 + (x % 512)) + 4), 4 * (y * 2048 + x));
  const out = [];
  for (const [size, px] of [[512, stones.data], [2048, big]]) {
    const ms = [];
    for (let i = 0; i < Math.min(RUNS, 5); i++) {
      const t0 = performance.now();
      buildHistogramTables(px, size, size);
      ms.push(performance.now() - t0);
    }
    out.push([size, ms]);
  }
  return out;
}
