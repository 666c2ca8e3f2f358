// window.lab: the automation API the tests and power users drive from the console.
import type { ParamValues, Param } from '../params';
import type { SourceError } from '../shaders/includes';
import { allTechniques } from '../techniques';
import { type Periodicity, luminance, periodicity, tilePeriodPx } from '../metrics/periodicity';
import type { ShadertoyExport } from '../shadertoy/export';
import type { App, ProgramRun } from './app';
import { UNTEXTURED } from '../registry/baselines';
import { carryOver } from '../params';
import { CHANNELS } from './channels';
import { type FetchStats, type MeasureOptions, type Measurement, fetchStats, measure } from './measure';
import { type ReferenceImage, type ReferenceRequest, checkReferenceRequest, referenceImage } from './reference';
import { type ProbeResult, renderProbe } from './probes';
import { measureHost, probeHost } from './hosts';
import { shareLink } from './share-link';
import { exportCurrent, importInto } from './shadertoy-io';
import type { Size } from './url-state';
import { type ShotOptions, screenshot } from '../capture/screenshot';
import { type RecordOptions, record } from '../capture/record';

export interface LabState {
  technique: string;
  params: ParamValues;
  time: number;
  paused: boolean;
  size: Size | { width: number; height: number };
  /** Technique B of the A/B split, or null. */
  compare: string | null;
  split: number;
}

export interface LabSet {
  technique?: string;
  params?: Record<string, unknown>;
  time?: number;
  paused?: boolean;
  /** Technique B of the A/B split; null or 'none' ends the comparison. */
  compare?: string | null;
  split?: number;
}


export interface Lab {
  ready: Promise<void>;
  /** `derivedChannels`: units the lab fills with data computed from iChannel0's image. */
  techniques(): { slug: string; title: string; fetches: number; params: readonly Param[]; derivedChannels?: { gauss: number; table: number } }[];
  state(): LabState;
  set(s: LabSet): Promise<LabState>;
  errors(): SourceError[];
  warnings(): string[];
  fetches(): FetchStats;
  /**
   * Render a hidden probe shader (registry/probes.ts: references and masks for the tests) offscreen
   * with the current settings plus `params`; the running program and the canvas stay as they are.
   */
  probe(slug: string, params?: Record<string, unknown>): ProbeResult;
  /** Shadertoy's iMouse as the next frame gets it. */
  mouse(): [number, number, number, number];
  /** The canvas's pixels, rows bottom-up (GL order). */
  pixels(): { width: number; height: number; data: Uint8Array };
  renderer(): string;
  /** Successful program swaps so far (hot reload and technique switches). */
  programVersion(): number;
  /**
   * How strongly the current image repeats: normalised autocorrelation of its luminance at a lag of
   * one tile period, height / (dist * scale) pixels (see metrics/periodicity.ts). Meaningful with
   * camera=top, where that period is exact; warns otherwise.
   */
  periodicity(): Periodicity;
  /** Fetches, GPU time, error against the reference (and A vs B) for the current view. */
  measure(opts?: MeasureOptions): Promise<Measurement>;
  /**
   * The ground-truth reference image of the current state, bottom-up rows: N x N sub-pixel rays
   * (N = `samples`), each filtering its own share of the pixel (`quality` reference, the default) or
   * every fetch at the finest mip (`brute`); with its noise estimate (the same at N/2 against N, per
   * pixel and over the image) unless `noise: false`. `crop` [x, y, w, h] (GL rows) draws that region only.
   * `refine` (default the page's, 3) levels draw again at 2N, 4N, 8N the pixels where N/2 and N disagree
   * (`noise.refined` says how many, at which N); with `noise: false` too, so the image is the page's.
   * `thresholds` (one per level, default 1, 2, 4 levels: refineThreshold) only here, to compare rules:
   * the page's view and PNG capture always take the default.
   * `data` is RGBA8 as the page shows it; `levels` the same unrounded (8-bit levels, RGBA32F where
   * the GPU renders float: `float`), what the estimate, the refinement and metrics read.
   */
  reference(opts?: ReferenceRequest): Promise<ReferenceImage>;
  /** Edit a shader file from the console (kept like a browser edit); resolves after the next frame. */
  edit(path: string, text: string): Promise<void>;
  /** Drop the browser edit of a file. */
  revert(path: string): Promise<void>;
  /** The current technique as Shadertoy code, save-format JSON, and the channel bindings. */
  exportShadertoy(): ShadertoyExport;
  /** Import Shadertoy code or JSON as a new technique; resolves with its slug after its first frame. */
  importShadertoy(text: string): Promise<string>;
  /**
   * Load an image file into a channel, as "load image…" does; resolves after the frame that shows
   * it, or rejects with the message the page shows (the channel keeps what it had).
   */
  loadImage(channel: number, data: Blob | Uint8Array, name?: string): Promise<void>;
  /** A link carrying technique, parameters, time and the edited code. */
  shareLink(): string;
  /**
   * Everything a harness outside the browser needs to draw the current frame the same way: the
   * assembled fragment source, every uniform's value (iMouse zero), and the texture on each unit.
   */
  drawState(slug?: string): { source: string; uniforms: Record<string, number | number[]>; channels: { unit: number; texture: string }[] };
  /** The assembled fragment source of the running program (prelude, inlined includes, main). */
  source(): string;
  /**
   * `medianMs`, `p95Ms`: the app's JS time per animation frame outside the draw, over the last 240
   * (ms); the draw is laying out and submitting the frame: uniforms, draw calls, the pacer's fence
   * and its flush. `scale`: the frame budget's current render scale (1 = full).
   * `drawnScale`: the render scale of the last frame drawn (`scale` is the one the next frame gets);
   * `strips`: how many animation frames the last whole frame was drawn over (idle, slow frames);
   * `stripsForMs`: the whole frame's cost (ms) the frame loop estimated at that frame's last strip,
   * which `strips` was reckoned from;
   * `frameMs`: what a whole frame costs; `shownVersion`: the program version (programVersion()) of
   * the last whole frame on the canvas.
   */
  frameStats(): { frames: number; medianMs: number; p95Ms: number; scale: number; drawnScale: number; strips: number; stripsForMs: number; frameMs: number; shownVersion: number };
  /**
   * Beside renderer(): how this context compiles (KHR_parallel_shader_compile: in the background,
   * the previous program drawing meanwhile; without it, in place) and whether a compile is running.
   */
  compileInfo(): { parallel: boolean; compiling: boolean; note: string };
  /** The last hot reload's hops (Date.now() times): dev server, page, sources event, rebuilt, drawn. */
  reloadTrace(): { changedAt: number; receivedAt: number; eventAt: number; rebuiltAt: number; drawnAt: number };
  /**
   * The current view as a PNG of any size (tiled above the GPU's limit or `tile`), carrying the
   * share link; at the canvas's size (the default) its pixels are the canvas's. `crop`: only that part.
   */
  screenshot(opts?: ShotOptions): Promise<Blob>;
  /** Offline recording from the current time, 1/fps per frame: a zip of PNGs or a WebM video. */
  record(opts: RecordOptions): Promise<Blob>;
}

export function createLab(app: App, renderer: string): Lab {
  const state = (): LabState => ({
    technique: app.tech.slug,
    params: { ...app.params },
    time: app.clock.time,
    paused: app.clock.paused,
    size: app.size ?? { width: app.canvas.width, height: app.canvas.height },
    compare: app.compositor.compare?.slug ?? null,
    split: app.compositor.split,
  });
  return {
    ready: app.ready,
    techniques: () => allTechniques().map((t) => ({ slug: t.slug, title: t.title, fetches: t.fetches, params: t.params, derivedChannels: t.derivedChannels })),
    state,
    async set(s: LabSet): Promise<LabState> {
      if (s.technique !== undefined) app.setTechnique(String(s.technique));
      if (s.params) app.setParams(s.params);
      if (s.compare !== undefined) app.setCompare(s.compare ?? undefined);
      if (s.split !== undefined) app.setSplit(s.split);
      if (s.time !== undefined) {
        const t = Number(s.time);
        if (Number.isFinite(t) && t >= 0) app.clock.seek(t);
        else app.warn(`time: "${String(s.time)}" is not a time in seconds; unchanged`);
      }
      if (s.paused === true) app.clock.pause();
      if (s.paused === false) app.clock.resume();
      app.changed();
      await app.nextFrame();
      return state();
    },
    errors: () => app.errors(),
    warnings: () => [...app.warnings],
    fetches: () => {
      app.fullResolutionNow();
      // the counter exists only in instrumented programs: count with that variant of the current state
      const built = app.programs.compile(app.tech, app.workspace.sources(), { instrument: true });
      const run = built.info ? { info: built.info, tech: app.tech, params: app.params } : undefined;
      return fetchStats((o, r) => app.renderOffscreen(o, r), run);
    },
    probe: (slug, params) => {
      app.fullResolutionNow();
      return renderProbe(probeHost(app), slug, params);
    },
    mouse: () => app.mouse.peek(),
    pixels: () => ({ width: app.canvas.width, height: app.canvas.height, data: app.readCanvas() }),
    renderer: () => renderer,
    programVersion: () => app.programs.version,
    periodicity(): Periodicity {
      app.fullResolutionNow();
      const { width, height } = app.canvas;
      const lag = tilePeriodPx(height, Number(app.params.dist), Number(app.params.scale));
      if (app.params.camera !== 'top') app.warn('periodicity: the tile period in pixels is only exact with camera=top');
      const px = app.renderOffscreen({});
      return px ? periodicity(luminance(px, width, height), width, height, lag) : { value: NaN, x: NaN, y: NaN, lag };
    },
    source: () => app.programs.current?.code ?? '',
    drawState(slug?: string) {
      // 'untextured' is the measurement baseline, not a registry technique
      let run: ProgramRun | undefined;
      if (slug === UNTEXTURED.slug) {
        const built = app.programs.compile(UNTEXTURED, app.workspace.sources());
        if (built.info) run = { info: built.info, tech: UNTEXTURED, params: carryOver(UNTEXTURED.params, app.params) };
      }
      const call = app.drawCall({ iMouse: [0, 0, 0, 0] }, run);
      const uniforms: Record<string, number | number[]> = {};
      for (const [k, v] of Object.entries(call?.uniforms ?? {})) {
        if (typeof v === 'number') uniforms[k] = v;
        else if (Array.isArray(v) && v.every((x) => typeof x === 'number')) uniforms[k] = v as number[];
      }
      const channels = [0, 1, 2, 3]
        .map((unit) => ({ unit, texture: String(app.params[`ch${unit}`] ?? '') }))
        .filter((c) => c.texture !== '' && app.tech.params.some((p) => p.name === `ch${c.unit}`));
      const source = run ? (app.programs.compile(UNTEXTURED, app.workspace.sources()).code ?? '') : (app.programs.current?.code ?? '');
      return { source, uniforms, channels };
    },
    exportShadertoy: () => exportCurrent(app),
    async edit(path: string, text: string) {
      if (typeof path !== 'string' || typeof text !== 'string') throw new Error('lab.edit(path, text) takes two strings');
      app.workspace.edit(path, text);
      app.rebuild();
      app.events.sources?.();
      await app.nextFrame();
    },
    async revert(path: string) {
      app.workspace.revert(String(path));
      app.rebuild();
      app.events.sources?.();
      await app.nextFrame();
    },
    measure: (opts?: MeasureOptions) => app.atFullResolution(() => measure(measureHost(app), opts)),
    reference(opts: ReferenceRequest = {}) {
      return app.atFullResolution(async () => {
        const info = app.programs.current?.info;
        if (!info) throw new Error('no program');
        const { width, height } = app.canvas;
        const o = checkReferenceRequest(opts, app.params, width, height, app.clock.time);
        return referenceImage(measureHost(app), { info, tech: app.tech, params: app.params }, { width, height }, o);
      });
    },
    importShadertoy: (text: string) => importInto(app, text),
    async loadImage(channel: number, data: Blob | Uint8Array, name = 'image') {
      const c = Number(channel);
      if (!Number.isInteger(c) || c < 0 || c >= CHANNELS) throw new Error(`lab.loadImage: channel must be 0..${CHANNELS - 1}`);
      const blob = data instanceof Blob ? data : new Blob([data as Uint8Array<ArrayBuffer>]);
      try {
        await app.channels.loadFile(c, blob, String(name));
      } catch (e) {
        app.warn((e as Error).message);
        throw e;
      }
      app.changed();
      await app.nextFrame();
    },
    shareLink() {
      const r = shareLink(app);
      if (!r.ok) throw new Error(r.message);
      return r.url;
    },
    reloadTrace: () => ({ ...app.reload }),
    compileInfo() {
      const parallel = app.programs.parallel;
      return {
        parallel,
        compiling: app.programs.compiling,
        note: parallel
          ? 'KHR_parallel_shader_compile: edits compile in the background while the last program keeps drawing'
          : 'no KHR_parallel_shader_compile in this context: edits compile in place, on the main thread',
      };
    },
    frameStats() {
      const xs = [...app.cpuMs].sort((a, b) => a - b);
      const at = (q: number): number => xs[Math.min(xs.length - 1, Math.floor(q * xs.length))] ?? 0;
      return { frames: xs.length, medianMs: at(0.5), p95Ms: at(0.95), scale: app.budget.scale, drawnScale: app.drawnScale, strips: app.drawnStrips, stripsForMs: app.drawnStripsForMs, frameMs: app.budget.lastFrameMs, shownVersion: app.shownVersion };
    },
    screenshot: (opts: ShotOptions = {}) => app.atFullResolution(() => screenshot(app, opts)),
    record: (opts: RecordOptions) => app.atFullResolution(() => record(app, opts)),
  };
}
