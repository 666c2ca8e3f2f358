// The report's driver: runs in Node (scripts/report.mjs through Vite's module loader, and
// e2e/report.spec.ts in Playwright) against a lab page served by a Vite dev server. It loads the
// in-page measuring module (src/report/page.ts) into the page, runs each section there, takes the
// canvas screenshots, and returns the measurements; writeReport() turns them into files.
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { cpus, loadavg, release, totalmem, type } from 'node:os';
import { join } from 'node:path';
import type { Page } from '@playwright/test';
import type { Measurement } from '../app/measure';
import { THRESHOLDS } from './claims';
import { keepGpuSection, reportMarkdown } from './markdown';
// @ts-expect-error: plain ES module shared with the GPU report script, no type declarations
import { annotateClaims, annotateRepetition } from '../../scripts/gpu/gpu-section.mjs';
import { BLEND_KS, PROGRESS_PREFIX, REPEAT, type ReportData, type ReportImage, type ReportOptions, REPORT_TIME, TABLE_PARAMS, TILING_METHODS, VIEWS, type ViewName } from './types';

export interface Shot extends ReportImage {
  png: Buffer;
}

export interface RunResult {
  data: ReportData;
  shots: Shot[];
}

type Log = (line: string) => void;

/** Open the lab at the report's size and frozen time; the page module is loaded next to it. */
async function open(page: Page, o: ReportOptions): Promise<void> {
  await page.goto(`/?technique=triplanar&t=${REPORT_TIME}&gui=0&size=${o.width}x${o.height}&samples=${o.n}`);
  await page.waitForFunction(() => window.lab !== undefined);
  await page.evaluate(() => window.lab?.ready);
  // a string, so no transpiler rewrites the dynamic import; Vite serves the TypeScript module
  await page.evaluate("import('/src/report/page.ts').then((m) => { window.__report = m; })");
}

/** Call an export of src/report/page.ts in the page with window.lab and JSON arguments. */
function inPage<T>(page: Page, fn: string, ...args: unknown[]): Promise<T> {
  return page.evaluate(
    ([f, a]) => {
      const w = window as unknown as { __report: Record<string, (...x: unknown[]) => Promise<unknown>>; lab: unknown };
      const m = w.__report[f as string];
      if (!m) throw new Error(`src/report/page.ts has no export ${String(f)}`);
      return m(w.lab, ...(a as unknown[]));
    },
    [fn, args] as const,
  ) as Promise<T>;
}

async function set(page: Page, technique: string, params: Record<string, unknown>, compare: string | null = null): Promise<void> {
  await page.evaluate(([t, p, c]) => window.lab?.set({ technique: t as string, params: p as Record<string, unknown>, compare: c as string | null }), [technique, params, compare] as const);
}


/** The images of the report: fixed views, canvas screenshots (the reference: its pixels as a PNG). */
const IMAGES: { file: string; caption: string; technique: string; params: Record<string, unknown>; compare?: string }[] = [
  { file: 'triplanar-orbit.png', caption: 'triplanar, k = 8', technique: 'triplanar', params: { ...VIEWS.orbit, view: 'shaded', k: 8 } },
  { file: 'biplanar-orbit.png', caption: 'biplanar, k = 8', technique: 'biplanar', params: { ...VIEWS.orbit, view: 'shaded', k: 8 } },
  { file: 'biplanar-vs-triplanar-diff.png', caption: '|biplanar − triplanar|, k = 8', technique: 'biplanar', params: { ...VIEWS.orbit, view: 'diff', k: 8, gain: 8 }, compare: 'triplanar' },
  { file: 'biplanar-weights-seam.png', caption: 'biplanar, view=weights', technique: 'biplanar', params: { ...VIEWS.seam, view: 'weights', k: 8 } },
  { file: 'triplanar-weights-seam.png', caption: 'triplanar, view=weights', technique: 'triplanar', params: { ...VIEWS.seam, view: 'weights', k: 8 } },
  { file: 'biplanar-adaptive-weights-seam.png', caption: 'biplanar-adaptive, view=weights', technique: 'biplanar-adaptive', params: { ...VIEWS.seam, view: 'weights', k: 8 } },
  { file: 'biplanar-adaptive-fetches-seam.png', caption: 'biplanar-adaptive, view=fetches', technique: 'biplanar-adaptive', params: { ...VIEWS.seam, view: 'fetches', k: 8 } },
  { file: 'gradients-texture-mip.png', caption: 'texture(), view=mip', technique: 'gradients', params: { ...VIEWS.seam, view: 'mip', lookup: 'texture', derivatives: 'analytic', k: 8 } },
  { file: 'gradients-grad-mip.png', caption: 'textureGrad(), view=mip', technique: 'gradients', params: { ...VIEWS.seam, view: 'mip', lookup: 'grad', derivatives: 'analytic', k: 8 } },
  { file: 'ray-differentials-hardware-mip.png', caption: 'hardware derivatives, view=mip', technique: 'ray-differentials', params: { ...VIEWS.orbit, view: 'mip', left: 'same', derivatives: 'hardware' } },
  { file: 'ray-differentials-analytic-mip.png', caption: 'analytic ray differentials, view=mip', technique: 'ray-differentials', params: { ...VIEWS.orbit, view: 'mip', left: 'same', derivatives: 'analytic' } },
  ...[REPEAT, ...TILING_METHODS].map((t) => ({ file: `top-${t}.png`, caption: `${t}, top view`, technique: t, params: { ...VIEWS.top, view: 'shaded' } })),
];

async function screenshots(page: Page): Promise<Shot[]> {
  const shots: Shot[] = [];
  for (const im of IMAGES) {
    await set(page, im.technique, im.params, im.compare ?? null);
    // the picture and its legend only: a warning left by an earlier step must not cover it
    shots.push({ file: im.file, caption: im.caption, png: await page.locator('#view').screenshot({ style: '#warnings { visibility: hidden !important; }' }) });
  }
  return shots;
}

async function machine(page: Page): Promise<ReportData['machine']> {
  const c = cpus();
  return {
    cpu: c[0]?.model.trim() ?? 'unknown CPU',
    cores: c.length,
    memoryGiB: totalmem() / 2 ** 30,
    os: `${type()} ${release()}`,
    node: process.versions.node,
    chromium: page.context().browser()?.version() ?? 'unknown',
  };
}

/** Run every measurement of the report on `page` (whose baseURL is a lab dev server). */
export async function runReport(page: Page, o: ReportOptions, log: Log = () => {}): Promise<RunResult> {
  const t0 = Date.now();
  const loadBefore = loadavg()[0] ?? NaN;
  const step = async <T>(name: string, f: () => Promise<T>): Promise<T> => {
    const s = Date.now();
    log(`${name} … (${((s - t0) / 1000).toFixed(0)} s in)`); // the long steps (references) show they started
    const r = await f();
    log(`${name}: ${((Date.now() - s) / 1000).toFixed(1)} s`);
    return r;
  };
  // the long steps say how far they are: the page's measuring code logs a line per reference
  const onConsole = (m: { text(): string }): void => {
    if (m.text().startsWith(PROGRESS_PREFIX)) log(`  ${m.text().slice(PROGRESS_PREFIX.length)}`);
  };
  page.on('console', onConsole);
  try {
    return await measureAll(page, o, step, t0, loadBefore);
  } finally {
    page.off('console', onConsole);
  }
}

async function measureAll(page: Page, o: ReportOptions, step: <T>(name: string, f: () => Promise<T>) => Promise<T>, t0: number, loadBefore: number): Promise<RunResult> {
  await step('open', () => open(page, o));
  const renderer = await page.evaluate(() => window.lab?.renderer() ?? '');
  const settings = await page.evaluate(() => {
    const p = window.lab?.state().params ?? {};
    return { texture: String(p.ch0), filter: String(p.filter), aniso: Number(p.aniso), scale: Number(p.scale) };
  });
  const registry = await page.evaluate(() => window.lab?.techniques().map((t) => ({ slug: t.slug, title: t.title, fetches: t.fetches })) ?? []);
  const table = await step('table (all techniques, with references)', () =>
    inPage<{ measurement: Measurement; interior: ReportData['tableInterior'] }>(page, 'table', registry.map((t) => t.slug), o.draws, TABLE_PARAMS),
  );
  const { png: referencePng, ...referenceConvergence } = await step('reference convergence', () =>
    inPage<ReportData['referenceConvergence'] & { png: string }>(page, 'convergence', o.n),
  );
  const blend = await step('biplanar vs triplanar', () => inPage<ReportData['blend']>(page, 'blendRows', BLEND_KS, ['orbit', 'seam'] satisfies ViewName[]));
  const gradients = await step('gradients', () => inPage<ReportData['gradients']>(page, 'gradients'));
  const rayDiff = await step('ray differentials', () => inPage<ReportData['rayDiff']>(page, 'rayDifferentials', o.draws));
  const weights = await step('weights', () => inPage<ReportData['weights']>(page, 'weights', THRESHOLDS.weightJump));
  const adaptive = await step('biplanar-adaptive', () => inPage<ReportData['adaptive']>(page, 'adaptive', THRESHOLDS.weightJump));
  const normals = await step('normal maps', () => inPage<ReportData['normals']>(page, 'normals'));
  const tiling = await step('tiling (top view)', () => inPage<ReportData['tiling']>(page, 'tiling', o.draws));
  const repetition = await step('repetition: every method and blend, stones and bricks', () => inPage<ReportData['repetition']>(page, 'repetition', o.draws));
  const shots = await step('images', () => screenshots(page));
  shots.push({ file: 'reference-triplanar.png', caption: 'triplanar reference', png: Buffer.from(referencePng.replace(/^data:image\/png;base64,/, ''), 'base64') });
  const data: ReportData = {
    options: o,
    date: new Date().toISOString().replace('T', ' ').slice(0, 16) + ' UTC',
    renderer,
    machine: await machine(page),
    registry,
    settings,
    table: table.measurement,
    tableInterior: table.interior,
    referenceConvergence,
    blend,
    gradients,
    rayDiff,
    tiling,
    repetition,
    weights,
    adaptive,
    normals,
    images: shots.map(({ file, caption }) => ({ file, caption })),
    runtimeS: (Date.now() - t0) / 1000,
    load: { before: loadBefore, after: loadavg()[0] ?? NaN },
  };
  return { data, shots };
}

/** Write `<out>/report.md` and `<out>/report/*.png`; returns the Markdown path. */
export function writeReport(out: string, r: RunResult): string {
  mkdirSync(join(out, 'report'), { recursive: true });
  for (const s of r.shots) writeFileSync(join(out, 'report', s.file), s.png);
  const md = join(out, 'report.md');
  let text = keepGpuSection(reportMarkdown(r.data), existsSync(md) ? readFileSync(md, 'utf8') : '');
  // the GPU verdicts of claims 3 and 8 and the GPU cost of each repetition method stand beside
  // the SwiftShader ones (npm run report:gpu)
  const gpu = join(out, 'report-gpu.json');
  if (existsSync(gpu)) {
    const summary = JSON.parse(readFileSync(gpu, 'utf8')) as unknown;
    text = annotateRepetition(annotateClaims(text, summary), summary);
  }
  writeFileSync(md, text);
  return md;
}
