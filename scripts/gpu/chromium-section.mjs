// The headless-Chromium attempt on the GPU machine (scripts/gpu/chromium-probe.py), as the GPU
// section shows it: per flag set the renderer string, Chromium's GPU feature status and its own GPU
// errors; where a flag set reached the GPU, lab.measure() beside the native harness on the same card
// and the responsiveness figures. Pure functions (tests/chromium-section.test.ts).
import { median } from '../stats.mjs';

export const reachedGpu = (renderer) => /NVIDIA/.test(String(renderer)) && !/SwiftShader|llvmpipe/i.test(String(renderer));

const cell = (s, n = 160) => String(s ?? '—').replace(/\|/g, '/').replace(/\s+/g, ' ').trim().slice(0, n);
const ms = (v) => (v === undefined || v === null || !Number.isFinite(v) ? '—' : v < 1 ? v.toFixed(3) : v.toFixed(2));
const ratio = (a, b) => (Number.isFinite(a) && Number.isFinite(b) && b > 0 ? `${(a / b).toFixed(2)}×` : '—');

function triesTable(tries) {
  const out = ['| flags | renderer string | WebGL (Chromium) | Chromium\'s GPU errors |', '| --- | --- | --- | --- |'];
  for (const t of tries) {
    const webgl = t.gpu?.featureStatus ? `webgl ${t.gpu.featureStatus.webgl ?? '?'}, ${t.gpu.aux?.glImplementationParts ?? ''}` : '—';
    const errs = (t.errors ?? []).slice(0, 3).map((e) => `\`${cell(e, 110)}\``).join('<br>') || 'none';
    out.push(`| ${t.try} | \`${cell(t.renderer)}\` | ${cell(webgl, 80)} | ${errs} |`);
  }
  return out;
}

/**
 * measures: chromium-<try>-<size>.json contents; harness: gpuSummary's sizes (the native run of the
 * same session). One table per size: harness ms, in-browser ms, their ratio.
 */
function sideBySide(measures, harness) {
  const out = [];
  for (const m of measures) {
    const rows = m.value?.m?.rows;
    if (!Array.isArray(rows)) {
      out.push(`${m.try} at ${m.size}: no measurement (\`${cell(JSON.stringify(m.value), 200)}\`)`, '');
      continue;
    }
    const [w, h] = m.size.split('x').map(Number);
    const native = harness?.find((s) => s.width === w && s.height === h)?.rows ?? {};
    out.push(
      `**${m.size}**: \`lab.measure()\` in the page (${m.value.m.method}; ${cell(m.value.renderer, 120)}) beside the native harness, same card, same view and parameters:`,
      '',
      '| technique | fetches/px | harness ms | in-browser ms (min–max) | browser / harness | × untextured (browser) |',
      '| --- | --- | --- | --- | --- | --- |',
    );
    const u = m.value.m.untextured;
    out.push(`| untextured | 0 | ${ms(native.untextured?.medianMs)} | ${ms(u?.medianMs)} (${ms(u?.minMs)}–${ms(u?.maxMs)}) | ${ratio(u?.medianMs, native.untextured?.medianMs)} | 1.00× |`);
    for (const r of rows) {
      const n = native[r.technique]?.medianMs;
      out.push(`| ${r.technique} | ${r.fetches.mean.toFixed(2)} | ${ms(n)} | ${ms(r.gpu.medianMs)} (${ms(r.gpu.minMs)}–${ms(r.gpu.maxMs)}) | ${ratio(r.gpu.medianMs, n)} | ${r.vsUntextured.toFixed(2)}× |`);
    }
    out.push('');
  }
  return out;
}

function responsiveness(bench) {
  const v = bench?.value;
  if (!v) return [];
  if (v.error) return [`Responsiveness: not measured (\`${cell(v.error, 200)}\`).`, ''];
  const out = [`**Responsiveness** on that GPU (${v.size} canvas as \`npm run bench\` uses; no dev server there, so no hot-reload-from-disk figure):`, ''];
  const ff = Array.isArray(v.firstFrameMs) ? v.firstFrameMs : [];
  if (ff.length) out.push(`- navigation → first complete frame (\`lab.ready\`): median ${ms(median(ff))} ms (first, cold ${ms(ff[0])} ms; n=${ff.length})`);
  else if (v.firstFrameMs?.error) out.push(`- navigation → first complete frame: not measured (${cell(v.firstFrameMs.error)})`);
  const edits = Array.isArray(v.edit?.edits) ? v.edit.edits.map((e) => e.ms) : [];
  if (edits.length) out.push(`- editing the running shader in the page (\`lab.edit\` → new program's frame drawn): median ${ms(median(edits))} ms (n=${edits.length}, all swapped: ${v.edit.edits.every((e) => e.swapped)})`);
  else if (v.edit?.error) out.push(`- editing in the page: not measured (${cell(v.edit.error)})`);
  // without cross-origin isolation the page's clock ticks in 0.1 ms: such figures are that tick
  const tick = v.frameStats?.isolated === false ? ' (the page was not cross-origin isolated: its clock ticks in 0.1 ms, so these are whole ticks)' : '';
  if (v.frameStats?.error) out.push(`- app JS per frame: not measured (${cell(v.frameStats.error)})`);
  else if (v.frameStats) out.push(`- app JS per frame outside the draw: median ${ms(v.frameStats.medianMs)} ms, p95 ${ms(v.frameStats.p95Ms)} ms over ${v.frameStats.frames} frames${tick}`);
  const comp = Array.isArray(v.compile) ? v.compile : [];
  if (comp.length) {
    // each technique was switched to twice: the second visit is the warm one
    const by = {};
    for (const c of comp) (by[c.technique] ??= []).push(c);
    const frames = comp.some((c) => Number.isFinite(c.frames));
    out.push('', `| technique | switch → frame, first visit (ms) | second visit (ms) | bare compile+link+draw (ms) | first switch / bare |${frames ? ' animation frames, first visit |' : ''}`, `| --- | --- | --- | --- | --- |${frames ? ' --- |' : ''}`);
    // the page opens on the first technique: its "first visit" compiles nothing
    const opened = v.opened ?? comp[0]?.technique;
    for (const [t, cs] of Object.entries(by)) {
      const raw = median(cs.map((c) => c.rawMs).filter((x) => x >= 0));
      out.push(`| ${t}${t === opened ? '*' : ''} | ${ms(cs[0]?.switchMs)} | ${ms(cs[1]?.switchMs)} | ${ms(raw)} | ${ratio(cs[0]?.switchMs, raw)} |${frames ? ` ${cs[0]?.frames ?? '—'} |` : ''}`);
    }
    out.push(`*: the page opened on ${opened}, so its first visit compiles nothing.`);
  }
  out.push('', ...compilePaths(v.compilePaths), ...cpuProfiles(v.profiles));
  return out;
}

const PROFILED = {
  'switch-gui0': 'first visit of tiling-hex (`lab.set`, then a readPixels), gui=0',
  'edit-gui0': 'an edit of triplanar.glsl (`lab.edit`, then a readPixels), gui=0',
  'switch-default': 'first visit of tiling-hex, default layout (panel built)',
  'edit-default': 'an edit of triplanar.glsl, default layout',
};
/** Frames that only wrap the measured expression or are not code: left out of the lists. */
const WRAPPER = /^\((root|program|idle|anonymous)\) :[01]$/;

/** The page's main thread during a first visit and an edit, from the unminified build's CPU profiles. */
export function cpuProfiles(p) {
  if (!p || typeof p !== 'object' || Object.keys(p).length === 0) return [];
  if (typeof p.error === 'string') return [`CPU profiles of the page: not taken (\`${cell(p.error, 200)}\`).`, ''];
  const out = ['CPU profiles of the page (the same lab built without minifying, sampled every 100 µs; ms of main-thread time per function, inclusive / self; a WebGL call that waits for the GPU process counts as its own). Both programs had been compiled earlier in the run (the switch table, the first edit), so the driver\'s cache answers: what is left is the lab\'s own time around a compile:', ''];
  const list = (rows, n) => (rows ?? []).filter(([k]) => !WRAPPER.test(k)).slice(0, n).map(([k, v]) => `\`${cell(k, 80)}\` ${ms(v)}`).join(', ');
  for (const [key, what] of Object.entries(PROFILED)) {
    const r = p[key];
    if (!r) continue;
    const t = typeof r.ms === 'number' ? r.ms : r.ms?.edits?.[0]?.ms;
    out.push(`- ${what}: **${ms(t)} ms**, ${ms(r.sampledMs)} ms sampled. Inclusive: ${list(r.inclusive, 8)}. Self: ${list(r.self, 6)}.`);
  }
  out.push('');
  return out;
}

/**
 * The same source compiled in a fresh context in place, and with KHR_parallel_shader_compile polled
 * once per animation frame (the app's way) or from a message-channel loop: where a switch's time goes.
 */
export function compilePaths(p) {
  if (!p || !Array.isArray(p.rows) || p.rows.length === 0) return p?.error ? [`Compile paths: not measured (\`${cell(p.error, 200)}\`).`, ''] : [];
  const iv = median(p.rafIntervalMs ?? []);
  const out = [`Compile paths (fresh context, the running technique's source, ${p.rows[0].parallel ? 'KHR_parallel_shader_compile offered' : 'no KHR_parallel_shader_compile: all three are in place'}; animation frame every ${ms(iv)} ms):`, '', '| technique | path | compile+link+draw ms (median) | linked after ms | status polls |', '| --- | --- | --- | --- | --- |'];
  const NAME = { sync: 'in place', raf: 'parallel, polled per animation frame', spin: 'parallel, polled from a message loop' };
  for (const t of [...new Set(p.rows.map((r) => r.technique))]) {
    for (const mode of ['sync', 'raf', 'spin']) {
      const rs = p.rows.filter((r) => r.technique === t && r.mode === mode && r.ms >= 0);
      if (rs.length === 0) continue;
      out.push(`| ${t} | ${NAME[mode]} | ${ms(median(rs.map((r) => r.ms)))} | ${ms(median(rs.map((r) => r.linkedMs)))} | ${median(rs.map((r) => r.polls))} |`);
    }
  }
  out.push('');
  return out;
}

/** tries: chromium-tries.json; measures: chromium-<try>-<WxH>.json; bench: chromium-<try>-bench.json; facts: chromium-facts.txt. */
export function renderChromium(tries, measures = [], bench = null, facts = '', harness = []) {
  if (!tries || tries.length === 0) return [];
  const reached = tries.find((t) => reachedGpu(t.renderer));
  const out = ['### Headless Chromium on that machine', ''];
  out.push(reached ? `The flag set **${reached.try}** reached the GPU.` : '**No flag set reached the GPU**: the renderer strings and Chromium\'s own GPU errors per flag set follow, so the next attempt starts from them.', '');
  out.push(...triesTable(tries), '');
  if (facts.trim()) out.push('```', facts.trim(), '```', '');
  if (reached) out.push(...sideBySide(measures, harness), ...responsiveness(bench));
  return out;
}
