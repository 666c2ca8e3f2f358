// lab.measure() and the page's Measure button: for the current view and each selected technique,
// fetches per textured pixel, GPU time of the draw (interleaved, warmed up, median and min-max)
// beside the untextured scene, PSNR/SSIM against the ground-truth reference, and A against B.
import { type GL, rendererName } from '../gl/context';
import type { DrawCall, Drawer } from '../gl/draw';
import { RenderTarget } from '../gl/targets';
import { GpuTimer, type TimingMethod, type TimingSummary, summarize } from '../gl/timer';
import { psnr, ssim } from '../metrics/image-metrics';
import { applyValues } from '../param-values';
import { type ParamValues, carryOver } from '../params';
import { ONE_FETCH_BASELINE, UNTEXTURED } from '../registry/baselines';
import { formatError } from '../shaders/errors';
import { viewNeedsInstrument } from '../shaders/prelude';
import type { SourceError } from '../shaders/includes';
import { type Technique, findTechnique } from '../techniques';
import type { DrawCallFor, ProgramRun } from './program-run';
import type { Programs } from './programs';
import { type ReferenceImage, frozenAt, gridAspect, referenceImage, refineLevels } from './reference';

/** Renders a run offscreen and reads it back (bottom-up rows); undefined when there is nothing to draw. */
export type RenderOffscreen = (overrides: Record<string, unknown>, run?: ProgramRun) => Uint8Array | undefined;

/** What a measurement uses of the running page. */
export interface MeasureHost {
  gl: GL;
  programs: Pick<Programs, 'compile' | 'pin' | 'unpin' | 'pinnedBy'>;
  sources(): ReadonlyMap<string, string>;
  /** The state measured from: its technique, values, comparison, time and canvas size. */
  scene(): { tech: Technique; params: ParamValues; compare: Technique | undefined; time: number; width: number; height: number };
  /** Compile errors of what the page shows: a measurement refuses to run over them. */
  errors(): SourceError[];
  drawCall: DrawCallFor<DrawCall>;
  drawer: Pick<Drawer, 'draw'>;
  renderOffscreen: RenderOffscreen;
  /** Redraw the page when done (the measurement drew into its own targets). */
  invalidate(): void;
}

export interface FetchStats {
  mean: number;
  max: number;
  /** Textured (non-sky) pixels the statistics cover. */
  pixels: number;
  /** Textured pixels whose sampled albedo is NaN or Inf (0 is the only right answer). */
  nonFinite: number;
  /** Lookup-table reads per textured pixel (histogram-preserving tiling), apart from the texture fetches. */
  table?: { mean: number; max: number };
}

export interface MeasureRow {
  technique: string;
  title: string;
  fetches: FetchStats;
  gpu: TimingSummary;
  /** GPU time over the untextured scene's, and over the one-fetch plain repeat's. */
  vsUntextured: number;
  vsOneFetch?: number;
  /**
   * Against the ground-truth reference (absent when the reference was skipped), with the
   * reference's own noise floor over the same pixels: the reference at N/2 against the one at N.
   * A figure at or above its floor (PSNR) says only "as good as the reference can tell".
   */
  reference?: { psnr: number; ssim: number; floor?: { psnr: number; ssim: number } };
  /** With `instrumented`: the same program with the debug read-outs compiled in, timed in the same rounds. */
  instrumented?: { gpu: TimingSummary; vsPlain: number };
}

export interface Measurement {
  renderer: string;
  method: TimingMethod;
  size: { width: number; height: number };
  view: string;
  time: number;
  referenceN: number;
  untextured: TimingSummary;
  rows: MeasureRow[];
  /** A against B, when comparing. */
  ab?: { a: string; b: string; psnr: number; ssim: number };
}

export interface MeasureOptions {
  /** Techniques to measure (default: A, and B when comparing). */
  techniques?: string[];
  /** Timed draws per technique (default 15). */
  draws?: number;
  /** Compute PSNR/SSIM against the reference (default true). */
  reference?: boolean;
  /**
   * Also time each technique's instrumented variant (fetch counter, weights, debug colours compiled
   * in), interleaved with the plain one: what the instrumentation would cost if it ran everywhere.
   */
  instrumented?: boolean;
  /**
   * Extra parameter values per technique slug, validated like any parameter (e.g. the report's
   * `{ 'ray-differentials': { left: 'same' } }`: measured from another technique it would otherwise
   * take its own defaults for the parameters the current one lacks).
   */
  params?: Record<string, Record<string, unknown>>;
  /**
   * Called with each technique's image and its reference (RGBA8, bottom-up) as they are compared,
   * and the seconds the reference took to render: lets a caller in the page (the report) add region
   * metrics, or reuse the reference, without rendering either again.
   */
  onReference?: (technique: string, params: Readonly<ParamValues>, image: Uint8Array, reference: ReferenceImage, seconds: number) => void;
  /** Called once the timed draws are done, before the first reference (the report's progress). */
  onTimed?: () => void;
}


/** Exact fetch counts from the u_probe read-out (r = fetches, g = textured, b = 128 if the albedo is not finite + table reads). */
export function fetchStats(render: RenderOffscreen, run?: ProgramRun): FetchStats {
  const px = render({ u_probe: 1 }, run);
  let sum = 0;
  let max = 0;
  let n = 0;
  let nonFinite = 0;
  let tableSum = 0;
  let tableMax = 0;
  for (let i = 0; px && i < px.length; i += 4) {
    if ((px[i + 1] ?? 0) < 128) continue; // sky: not textured
    const c = px[i] ?? 0;
    sum += c;
    max = Math.max(max, c);
    n++;
    const b = px[i + 2] ?? 0;
    if (b >= 128) nonFinite++;
    tableSum += b & 127;
    tableMax = Math.max(tableMax, b & 127);
  }
  return { mean: n ? sum / n : 0, max, pixels: n, nonFinite, table: { mean: n ? tableSum / n : 0, max: tableMax } };
}

/** The run of `t` for a measurement, pinned for `owner` as soon as it is compiled. */
function runFor(host: MeasureHost, owner: object, t: Technique, current: ParamValues, extra: Record<string, unknown> = {}): ProgramRun {
  const params = carryOver(t.params, current, host.scene().tech.params);
  applyValues(params, extra, { params: t.params, owner: t.slug }, { kind: 'throw', prefix: 'measure: ' });
  return { info: compiledFor(host, owner, t, viewNeedsInstrument(params.view)), tech: t, params };
}

/** `t`'s program, pinned for `owner` before the next one compiles, so a long measurement evicts none. */
function compiledFor(host: MeasureHost, owner: object, t: Technique, instrument: boolean): ProgramRun['info'] {
  const built = host.programs.compile(t, host.sources(), { instrument });
  if (!built.info) throw new Error(`${t.slug} does not compile: ${built.errors.map(formatError).join('; ')}`);
  host.programs.pin(owner, [...host.programs.pinnedBy(owner), built.info]);
  return built.info;
}

function instrumentedTiming(t: TimingSummary | undefined, plain: TimingSummary): MeasureRow['instrumented'] {
  const gpu = t ?? summarize([]);
  return { gpu, vsPlain: gpu.medianMs / Math.max(plain.medianMs, 1e-6) };
}

/** The same run with the fetch counter compiled in (its timing run does not pay for it). */
const counted = (host: MeasureHost, owner: object, run: ProgramRun): ProgramRun => ({ ...run, info: compiledFor(host, owner, run.tech, true) });

export async function measure(host: MeasureHost, opts: MeasureOptions = {}): Promise<Measurement> {
  const errs = host.errors();
  if (errs[0]) throw new Error(`Fix the compile error first (${formatError(errs[0])}); the last good program keeps running.`);
  const scene = host.scene();
  const slugs = opts.techniques ?? [scene.tech.slug, ...(scene.compare ? [scene.compare.slug] : [])];
  const techs = slugs.map((s) => {
    const t = findTechnique(s);
    if (!t) throw new Error(`measure: technique "${s}" does not exist`);
    return t;
  });
  // this measurement's own pins: frames the page draws meanwhile pin and unpin only theirs
  const owner = {};
  const gl = host.gl;
  const { width, height } = scene;
  // every image of one measurement shows the same instant: with time running the page's clock moves
  // on while the measurement draws (seconds, on a software renderer)
  const at = frozenAt(scene.time);
  const render: RenderOffscreen = (o, r) => host.renderOffscreen({ ...at, ...o }, r);
  const target = new RenderTarget(gl);
  try {
    const runs = techs.map((t) => runFor(host, owner, t, scene.params, opts.params?.[t.slug]));
    const baseline = findTechnique(ONE_FETCH_BASELINE);
    const extra = baseline && !slugs.includes(baseline.slug) ? [runFor(host, owner, baseline, scene.params)] : [];
    const untextured = runFor(host, owner, UNTEXTURED, scene.params);
    const withCounters = opts.instrumented ? runs.map((r) => counted(host, owner, r)) : [];
    const all = [untextured, ...runs, ...extra, ...withCounters];
    target.ensure(width, height);
    const timer = new GpuTimer(gl);
    const calls = all.map((r) => host.drawCall(at, r));
    const draws = calls.map((c) => () => {
      if (c) host.drawer.draw(c, target.framebuffer);
    });
    const times = (await timer.interleaved(draws, opts.draws ?? 15)).map(summarize);
    opts.onTimed?.();
    const base = times[0] ?? summarize([]);
    const oneFetch = baseline ? times[all.findIndex((r) => r.tech.slug === baseline.slug)] : undefined;
    const n = Math.round(Number(scene.params.samples ?? 8));
    const images: Uint8Array[] = runs.map((r) => render({}, r) ?? new Uint8Array(0));
    const rows: MeasureRow[] = [];
    for (const [i, r] of runs.entries()) {
      const gpu = times[i + 1] ?? summarize([]);
      const row: MeasureRow = {
        technique: r.tech.slug,
        title: r.tech.title,
        fetches: fetchStats(render, counted(host, owner, r)),
        gpu,
        vsUntextured: gpu.medianMs / Math.max(base.medianMs, 1e-6),
        instrumented: withCounters[i] ? instrumentedTiming(times[1 + runs.length + extra.length + i], gpu) : undefined,
        vsOneFetch: oneFetch ? gpu.medianMs / Math.max(oneFetch.medianMs, 1e-6) : undefined,
      };
      if (opts.reference !== false) {
        const t0 = performance.now();
        const ref = await referenceImage(host, r, { width, height }, { n, pinOwner: owner, time: scene.time, refine: refineLevels(scene.params), aspect: gridAspect(scene.params) });
        const seconds = (performance.now() - t0) / 1000;
        const img = images[i] ?? new Uint8Array(0);
        // against the unrounded levels: the reference's own, not its 8-bit copy's rounding
        const [exact, half] = [ref.levels, ref.noise?.levels];
        row.reference = {
          psnr: psnr(img, exact),
          ssim: ssim(img, exact, width, height),
          ...(half ? { floor: { psnr: psnr(half, exact), ssim: ssim(half, exact, width, height) } } : {}),
        };
        opts.onReference?.(r.tech.slug, r.params, img, ref, seconds);
      }
      rows.push(row);
    }
    const [ia, ib] = images;
    const ab = runs.length >= 2 && ia && ib ? { a: runs[0]?.tech.slug ?? '', b: runs[1]?.tech.slug ?? '', psnr: psnr(ia, ib), ssim: ssim(ia, ib, width, height) } : undefined;
    return {
      renderer: rendererName(gl),
      method: timer.method,
      size: { width, height },
      view: String(scene.params.view ?? 'shaded'),
      time: scene.time, // every image was drawn at this instant (the page may have run on meanwhile)
      referenceN: n,
      untextured: base,
      rows,
      ab,
    };
  } finally {
    target.dispose();
    host.programs.unpin(owner);
    host.invalidate();
  }
}
