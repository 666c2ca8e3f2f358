// The running lab: current technique, parameter values, clock, size; one frame per
// requestAnimationFrame that never throws. Touches WebGL only through gl/. The compositor, safe
// mode, measure() and probes get the few collaborators they use from here, never the App itself.
import { type GL, contextLost } from '../gl/context';
import { MaskTexture } from '../gl/mask-texture';
import { DiffPass } from '../gl/diff-pass';
import { Drawer, type DrawCall } from '../gl/draw';
import { createFence } from '../gl/fence';
import { FrameGpuClock } from '../gl/frame-clock';
import { RenderTarget } from '../gl/targets';
import { type Filter, SamplerCache } from '../gl/textures';
import { applyValues } from '../param-values';
import { type FloatParam, type ParamValues, carryOver } from '../params';
import type { SourceError } from '../shaders/includes';
import { viewNeedsInstrument } from '../shaders/prelude';
import { SHADERS_EVENT, lastPush } from '../shaders/sources';
import { DEFAULT_TECHNIQUE, TECHNIQUES, type Technique, findTechnique } from '../techniques';
import { CHANNELS, Channels } from './channels';
import { Clock } from './clock';
import { Compositor, type CompositorScene } from './compositor';
import { type DrawInputs, drawCallFor } from './draw-call';
import { FrameBudget } from './frame-budget';
import { FIRST_FRAME_STRIP_MS, FrameCost, IDLE_STRIP_MS } from './frame-cost';
import { FramePacer } from './frame-pacing';
import { Mouse, type OrbitDelta } from './mouse';
import type { ProgramRun } from './program-run';
import { type ProgramEvent, Programs } from './programs';
import { SafeMode } from './safe-mode';
import type { Size } from './url-state';
import { Workspace } from './workspace';

export interface AppEvents {
  /** The technique changed (the parameter set is new): rebuild controls. */
  technique?: () => void;
  /** Errors or warnings changed. */
  messages?: () => void;
  /** Sources changed on disk (hot reload). */
  sources?: () => void;
  /** Any state a URL carries changed. */
  state?: () => void;
  /** An image the user loaded into a channel was replaced by the channel's texture. */
  userImages?: () => void;
}

export type { ProgramRun } from './program-run';

/** The longest the first frame waits for its textures before it draws without them (a stuck load). */
const FIRST_FRAME_TEXTURE_WAIT_MS = 3000;


/** Window event for each program compiled or evicted (detail: ProgramEvent); tests listen to it. */
export const PROGRAM_EVENT = 'lab:program';

/** What the page shows this frame (the compositor and measure() read it). */
export interface Scene extends CompositorScene {
  compare: Technique | undefined;
}

export class App {
  readonly clock = new Clock();
  /** Fixed render size (URL size=WxH), else the canvas follows its CSS box. */
  size: Size | undefined;
  /** False for gui=0: no panel, editor or status line. */
  gui = true;
  readonly workspace: Workspace;
  readonly events: AppEvents = {};
  /** Milliseconds of JS work in the last frames' callbacks, excluding the draw submission. */
  readonly cpuMs: number[] = [];
  // changed only through the methods below (setTechnique, setParams, warn, restoreGpu...)
  private _tech: Technique;
  private _params: ParamValues;
  private _warnings: string[] = [];
  private appErrors: SourceError[] = [];
  private _programs: Programs;
  private _channels: Channels;
  private _drawer: Drawer;
  private _compositor: Compositor;
  private samplers: SamplerCache;
  /** True between webglcontextlost and webglcontextrestored: nothing is drawn. */
  private _lost = false;
  readonly safeMode: SafeMode;
  readonly mouse: Mouse;
  private dirty = true;
  /** iMouse of the frame being drawn: read once per frame, so every draw of it (A, B, diff, reference) sees the click. */
  private frameMouse: [number, number, number, number] | undefined;
  private compositorErrors = '[]';
  private afterFrame: (() => void)[] = [];
  /** Lower resolution while interacting when frames run over budget (app/frame-budget.ts). */
  readonly budget = new FrameBudget();
  /** At most one frame in flight on the GPU (app/frame-pacing.ts). */
  readonly pacer: FramePacer;
  /** GPU time of each submitted frame, for sizing strips (gl/frame-clock.ts). */
  private gpuClock: FrameGpuClock;
  /** What frames cost at any size, from the submissions drawn (app/frame-cost.ts). */
  private readonly cost = new FrameCost();
  /** Pixels the previous submission shaded (Compositor.shaded), for the wall-time estimate. */
  private lastShaded = 0;
  /** Strips of the frame drawn last (1: drawn whole). */
  drawnStrips = 1;
  /** The whole frame's cost (ms) the last frame's strips were laid out for. */
  drawnStripsForMs = 0;
  /** Program version of the last whole frame the canvas shows (a frame in strips counts once whole). */
  shownVersion = -1;
  /** Whole frames shown per second (a frame drawn in strips counts once), for the status line. */
  shownFps = 0;
  private lastShownAt: number | undefined;
  /** Render scale of the last frame drawn (1: full resolution). */
  drawnScale = 1;
  /** rAF time of the last frame that drew, for the frame time the budget sees. */
  private lastDrawAt: number | undefined;
  /**
   * The hops of the last hot reload, Date.now() clocks (the dev server's and the page's agree on one
   * machine): save seen by the dev server, its message in the page, the sources event, the rebuild
   * (include resolution and compile) done, the first frame drawn with the result. For the benchmark.
   */
  reload = { changedAt: NaN, receivedAt: NaN, eventAt: NaN, rebuiltAt: NaN, drawnAt: NaN };
  /** Work under way that needs the full resolution (measurements, references, captures). */
  private exact = 0;
  private firstFrame: (() => void) | undefined;
  /** When start() ran (performance.now()). */
  private startedAt = 0;
  /** prepare() ran: the program is built and its first draw submitted. */
  private prepared = false;
  readonly ready: Promise<void>;

  constructor(
    readonly gl: GL,
    readonly canvas: HTMLCanvasElement,
    storage: Storage | undefined,
  ) {
    this.workspace = new Workspace(storage, (m) => this.warn(m));
    this._tech = findTechnique(DEFAULT_TECHNIQUE) ?? (TECHNIQUES[0] as Technique);
    this._params = carryOver(this.tech.params, {});
    this._programs = this.newPrograms(0);
    this._channels = new Channels(gl, (m) => this.warn(m));
    this._drawer = new Drawer(gl);
    this._compositor = this.newCompositor();
    this.samplers = new SamplerCache(gl);
    this.mouse = new Mouse(canvas, (d) => this.orbit(d));
    this.gpuClock = new FrameGpuClock(gl);
    // a timed frame's query is its fence; an untimed one gets a sync object
    this.pacer = new FramePacer(() => this.gpuClock.frameFence() ?? createFence(gl));
    // the canvas's CSS size as layout leaves it: read in a frame, clientWidth would force a layout
    // of the whole page whenever anything changed (a status line, a typed character): ~1 ms here.
    // Until the observer first reports (after the first layout), frames read the bounding box.
    if (typeof ResizeObserver !== 'undefined') {
      new ResizeObserver((entries) => {
        const r = entries.at(-1)?.contentRect;
        if (r) this.box = { width: r.width, height: r.height };
      }).observe(canvas);
    }
    this.safeMode = new SafeMode(
      {
        workspace: this.workspace,
        running: () => ({ tech: this.tech, version: this.programs.version }),
        fence: () => createFence(gl),
        setTechnique: (slug) => this.setTechnique(slug),
        warn: (m) => this.warn(m),
        rebuild: () => this.rebuild(),
      },
      storage,
    );
    this.ready = new Promise((resolve) => (this.firstFrame = resolve));
    window.addEventListener(SHADERS_EVENT, (e) => this.reloadSources((e as CustomEvent<ReadonlyMap<string, string>>).detail));
  }

  get tech(): Technique {
    return this._tech;
  }
  /** The current values; change them with setParams (validated), never by writing here. */
  get params(): Readonly<ParamValues> {
    return this._params;
  }
  get programs(): Programs {
    return this._programs;
  }
  get channels(): Channels {
    return this._channels;
  }
  get drawer(): Drawer {
    return this._drawer;
  }
  get compositor(): Compositor {
    return this._compositor;
  }
  get warnings(): readonly string[] {
    return this._warnings;
  }
  get lost(): boolean {
    return this._lost;
  }

  /** webglcontextlost: draw nothing until restoreGpu(). */
  markLost(): void {
    this._lost = true;
    this.pacer.clear();
    this.gpuClock.clear();
  }

  clearWarnings(): void {
    this._warnings = [];
    this.events.messages?.();
  }

  /**
   * Build the program, start its textures, and draw it into one pixel of the canvas: the GPU builds
   * the program's pipeline at its first draw (SwiftShader: several hundred ms), so it does that
   * while the page builds its editor and controls, not when the first frame is due. start() follows.
   */
  prepare(): void {
    this.prepared = true;
    // size the drawing buffer now, while the GPU process is idle: resized after the warm-up draw
    // below, the first frame's resize waited for the whole pipeline build (~200-400 ms on SwiftShader)
    this.resize();
    this.rebuild();
    const call = this.drawCall();
    if (!call || this.lost) return;
    this.safeMode.beforeDraw(); // the program's first draw: untrusted code opens its trial here
    this.drawer.warmUp(call);
    this.safeMode.afterDraw();
  }

  start(): void {
    this.startedAt = performance.now();
    // every state change since prepare() rebuilt by itself (setTechnique, a view needing the instrumented variant)
    if (!this.prepared) this.prepare();
    const loop = (now: number): void => {
      this.frame(now);
      requestAnimationFrame(loop);
    };
    requestAnimationFrame(loop);
  }

  /**
   * After a context restore every GL object is gone: make programs, textures, samplers, targets and
   * the vertex array anew. Technique, parameters, time, edits and the comparison are app state and
   * stay as they were.
   */
  restoreGpu(): void {
    const { compare, split } = this.compositor;
    this._programs = this.newPrograms(this.programs.version + 1);
    this._channels = this.channels.recreate(this.gl);
    this._drawer = new Drawer(this.gl);
    this.samplers = new SamplerCache(this.gl);
    this._compositor = this.newCompositor();
    this.compositor.compare = compare;
    this.compositor.split = split;
    this.pacer.clear();
    this.gpuClock.clear();
    // extensions must be asked for again on a restored context: the old timer's enums are refused
    this.gpuClock = new FrameGpuClock(this.gl);
    this._lost = false;
    this.rebuild();
  }

  private newPrograms(version: number): Programs {
    const report = (e: ProgramEvent): boolean => window.dispatchEvent(new CustomEvent(PROGRAM_EVENT, { detail: e }));
    return new Programs(this.gl, version, report);
  }

  private newCompositor(): Compositor {
    const gl = this.gl;
    const programs = this.programs;
    const drawer = this.drawer;
    return new Compositor({
      programs,
      drawer,
      sources: () => this.workspace.sources(),
      scene: () => this.scene(),
      drawCall: (o, r) => this.drawCall(o, r),
      createTarget: (o) => new RenderTarget(gl, o),
      createDiff: () => new DiffPass(gl),
      createMask: (w, h, bytes) => new MaskTexture(gl, w, h, bytes),
    });
  }

  /** The sources programs are built from: shipped files with the browser edits over them. */
  sources(): ReadonlyMap<string, string> {
    return this.workspace.sources();
  }

  /** What the page shows now. */
  scene(): Scene {
    const r = this.renderSize();
    const scaled = r.width !== this.canvas.width || r.height !== this.canvas.height;
    return {
      tech: this.tech,
      params: this.params,
      compare: this.compositor.compare,
      time: this.clock.time,
      paused: this.clock.paused,
      width: r.width,
      height: r.height,
      channelGeneration: this.channels.generation,
      ...(scaled ? { output: { width: this.canvas.width, height: this.canvas.height } } : {}),
      strips: this.stripCount(r.width, r.height),
      stripsForMs: this.cost.frameMs(r.width, r.height),
    };
  }

  /**
   * Learn what earlier frames cost: the GPU's times of those whose results have come back (before
   * this frame is laid out, so a slow first frame is not followed by another whole one), else the
   * wall time since the last submission (after drawing, at `now`).
   */
  private learnCost(now: number | undefined): void {
    if (this.gpuClock.available) {
      // once a frame, before it is laid out: results that arrive meanwhile wait for the next one
      if (now === undefined) for (const r of this.gpuClock.poll()) this.cost.gpu(r.ms, r.tag);
    } else if (now !== undefined) {
      if (this.lastDrawAt !== undefined) this.cost.interval(now - this.lastDrawAt, this.lastShaded, this.drawnStrips > 1);
      this.lastShaded = this.compositor.shaded;
    }
  }

  /**
   * Frames that cost more than 1.5 budgets at the size they render at (below full resolution too,
   * once the budget's smallest scale is not enough) are drawn in strips of about one budget, so an
   * input waits for one strip, not a frame. Never for a caller waiting for a frame or anything exact.
   * A program's first whole frame (a hot reload, an edit, a switch) takes strips of
   * FIRST_FRAME_STRIP_MS, so it is mostly drawn whole: in strips of one budget each would wait for
   * the animation frame after the one before, while the user waits to see it (a reload's first frame
   * came ~1.3x the raw compile+link+draw in strips, ~1.05x whole: BENCH_ONLY=hot npm run bench).
   */
  private stripCount(width: number, height: number): number {
    if (this.cleared || this.firstFrame || this.afterFrame.length > 0 || this.exact > 0) return 1;
    const budget = this.budget.budgetMs;
    if (budget <= 0) return 1;
    // a program's first frame, else an input's frame (one budget), else an idle one; never under a budget
    const per = this.shownVersion !== this.programs.version ? FIRST_FRAME_STRIP_MS : this.budget.interacting(performance.now()) ? budget : IDLE_STRIP_MS;
    return this.cost.strips(width, height, Math.max(budget, per));
  }

  /**
   * The size frames render at: the drawing buffer's, scaled down by the frame budget while the user
   * interacts. A caller waiting for a frame (lab.set, lab.edit), a measurement, a reference, a
   * capture, size=WxH and the difference view get full resolution.
   */
  renderSize(): { width: number; height: number } {
    const c = this.canvas;
    const full = this.size !== undefined || this.afterFrame.length > 0 || this.exact > 0 || this.params.quality === 'reference' || this.params.quality === 'brute' || this.params.view === 'diff';
    const s = full ? 1 : this.budget.scale;
    if (s >= 1) return { width: c.width, height: c.height };
    return { width: Math.max(1, Math.round(c.width * s)), height: Math.max(1, Math.round(c.height * s)) };
  }

  /** Everything the frame needs to redraw; the next frame draws even with time paused. */
  invalidate(): void {
    this.dirty = true;
  }

  /** Resolves after the next frame that shows the current state has been drawn. */
  nextFrame(): Promise<void> {
    this.invalidate();
    return new Promise((resolve) => this.afterFrame.push(resolve));
  }

  setTechnique(slug: string): boolean {
    const t = findTechnique(slug);
    if (!t) {
      this.warn(`technique: "${slug}" does not exist; keeping "${this.tech.slug}"`);
      return false;
    }
    if (t !== this.tech) {
      const from = this.tech.params;
      this._tech = t;
      this._params = carryOver(t.params, this.params, from);
      this.rebuild();
      this.events.technique?.();
    }
    return true;
  }

  /** Show technique B beside the current one (undefined or 'none': no comparison). */
  setCompare(slug: string | undefined): boolean {
    if (slug === undefined || slug === '' || slug === 'none') {
      this.compositor.compare = undefined;
    } else {
      const t = findTechnique(slug);
      if (!t) {
        this.warn(`compare: "${slug}" does not exist; showing ${this.tech.slug} alone`);
        this.compositor.compare = undefined;
        this.changed();
        return false;
      }
      this.compositor.compare = t;
    }
    this.changed();
    return true;
  }

  setSplit(v: unknown): void {
    const n = Number(v);
    if (!Number.isFinite(n) || n < 0 || n > 1) this.warn(`split: "${String(v)}" must be between 0 and 1; keeping ${this.compositor.split}`);
    else this.compositor.split = n;
    this.changed();
  }

  /** Validated parameter update from any source (URL, GUI, console, orbit); unknown names and bad values warn. */
  setParams(values: Record<string, unknown>): void {
    const instrumented = viewNeedsInstrument(this._params.view);
    const textures = Array.from({ length: CHANNELS }, (_, i) => this._params[`ch${i}`]);
    applyValues(this._params, values, { params: this.tech.params, owner: this.tech.slug }, { kind: 'warn', warn: (m) => this.warn(m) });
    // picking another texture for a channel replaces an image the user loaded there
    textures.forEach((t, i) => {
      if (this._params[`ch${i}`] !== t) this.clearUserImage(i);
    });
    // a view that reads the debug read-outs runs the instrumented variant of the program (cached)
    if (viewNeedsInstrument(this._params.view) !== instrumented) this.rebuild();
    this.changed();
  }

  /** Back to the channel's named texture where the user had loaded an image (nothing otherwise). */
  clearUserImage(channel: number): void {
    if (this.channels.userImage(channel) === undefined) return;
    this.channels.clearFile(channel);
    this.events.userImages?.();
    this.changed();
  }

  /** A state change that a URL carries (time, pause, a texture that arrived). */
  changed(): void {
    this.invalidate();
    this.events.state?.();
  }

  warn(message: string): void {
    this._warnings = [...this._warnings.filter((w) => w !== message), message].slice(-8);
    this.events.messages?.();
  }

  errors(): SourceError[] {
    return [...this.programs.errors, ...this.compositor.errors, ...this.appErrors];
  }

  private reloadSources(next: ReadonlyMap<string, string>): void {
    const at = Date.now();
    this.workspace.setShipped(next);
    this.rebuild();
    this.reload = { ...lastPush, eventAt: at, rebuiltAt: Date.now(), drawnAt: NaN };
    this.events.sources?.();
  }

  rebuild(): void {
    if (this.lost) return;
    this.prefetchChannels();
    const opts = { instrument: viewNeedsInstrument(this._params.view) };
    this.programs.build(this.tech, this.workspace.sources(), opts);
    if (!this.programs.current) {
      // nothing good yet (an edit kept in storage or a shared link that does not compile): run the
      // shipped version meanwhile, and keep showing the errors of the code as edited
      const errors = this.programs.errors;
      this.programs.build(this.tech, this.workspace.shipped, opts);
      this.programs.errors = errors;
    }
    this.invalidate();
    this.events.messages?.();
  }

  /**
   * Start loading the textures the parameters name, so they arrive while the program compiles
   * (otherwise the first draw asks for them, and the first whole frame waits for a draw, the loads,
   * and a second draw).
   */
  private prefetchChannels(): void {
    for (let i = 0; i < CHANNELS; i++) this.channels.resolve(i, this.params[`ch${i}`] as string | undefined);
  }

  /** Drag and wheel: yaw wraps around, pitch and distance stay inside their parameters' ranges. */
  private orbit(d: OrbitDelta): void {
    const p = this.params;
    const range = (name: string): FloatParam | undefined => this.tech.params.find((x): x is FloatParam => x.name === name && x.kind === 'float');
    const clamp = (name: string, x: number): number => {
      const r = range(name);
      return r ? Math.min(r.max, Math.max(r.min, x)) : x;
    };
    const v: Record<string, number> = {};
    if (d.yaw !== undefined && typeof p.yaw === 'number') v.yaw = ((((p.yaw + d.yaw + 180) % 360) + 360) % 360) - 180;
    if (d.pitch !== undefined && typeof p.pitch === 'number') v.pitch = clamp('pitch', p.pitch + d.pitch);
    if (d.zoom !== undefined && typeof p.dist === 'number') v.dist = clamp('dist', p.dist * d.zoom);
    // three decimals: what the panel and the address bar show (a wheel step is ~0.15% of the distance)
    for (const k of Object.keys(v)) v[k] = Math.round((v[k] ?? 0) * 1000) / 1000;
    if (Object.keys(v).length > 0) this.setParams(v);
  }

  /** The canvas's CSS content box, kept by a ResizeObserver (undefined until it reports). */
  private box: { width: number; height: number } | undefined;
  /** The drawing buffer was resized (and so cleared) and no whole frame has been drawn since. */
  private cleared = false;

  /** Drawing-buffer size: fixed by size=WxH, else the canvas's CSS box x devicePixelRatio x res. */
  private resize(): void {
    const c = this.canvas;
    let w: number;
    let h: number;
    if (this.size) {
      ({ width: w, height: h } = this.size);
    } else {
      // the frame budget's scale does not touch the drawing buffer (a resize stalls the GPU
      // process): scene() draws the frame smaller and the compositor scales it up
      const s = (typeof this.params.res === 'number' ? this.params.res : 1) * (window.devicePixelRatio || 1);
      // until the observer reports: the same fractional CSS box it will report (clientWidth is
      // rounded, and at a fractional pixel ratio a later frame would resize to the observer's size)
      const box = this.box ?? c.getBoundingClientRect();
      w = Math.max(1, Math.round(box.width * s));
      h = Math.max(1, Math.round(box.height * s));
    }
    if (c.width !== w || c.height !== h) {
      c.width = w;
      c.height = h;
      this.dirty = true;
      // the canvas is blank now: the next frame is drawn whole (a frame in strips would show
      // nothing until its last one), at the budget's scale once a first frame has been shown
      this.cleared = true;
      if (this.shownVersion >= 0) this.budget.interact(performance.now());
    }
  }

  /**
   * Run `work` at the full resolution: the frame budget's lower resolution is dropped at once and
   * held off until `work` settles (measurements and references compare pixels at the size asked for).
   */
  async atFullResolution<T>(work: () => Promise<T> | T): Promise<T> {
    this.exact++;
    this.budget.reset();
    this.resize();
    try {
      return await work();
    } finally {
      this.exact--;
    }
  }

  /** The same for synchronous read-outs (probes, fetch counts, periodicity). */
  fullResolutionNow(): void {
    if (this.budget.scale === 1) return;
    this.budget.reset();
    this.resize();
  }

  /** The draw call for the current state; `overrides` replace uniforms (probes, metrics). */
  drawCall(overrides: Record<string, unknown> = {}, run?: ProgramRun): DrawCall | undefined {
    const info = run?.info ?? this.programs.current?.info;
    if (!info) return undefined;
    const r = this.renderSize();
    const m = this.frameMouse ?? this.mouse.peek(); // outside a frame (probes, lab calls): leave the click for it
    // iMouse in the pixels the frame renders at (drawing-buffer pixels scaled like iResolution)
    const k = r.width / Math.max(1, this.canvas.width);
    const inputs: DrawInputs = {
      width: r.width,
      height: r.height,
      clock: this.clock,
      mouse: k === 1 ? m : [m[0] * k, m[1] * k, m[2] * k, m[3] * k],
      date: new Date(),
      channels: this.channels,
      sampler: (filter, aniso) => this.samplers.get(filter as Filter, aniso),
    };
    return drawCallFor({ info, tech: run?.tech ?? this.tech, params: run?.params ?? this.params }, inputs, overrides);
  }

  /** Render the current state offscreen with uniform overrides and return its pixels (bottom-up). */
  renderOffscreen(overrides: Record<string, unknown>, run?: ProgramRun): Uint8Array | undefined {
    const call = this.drawCall(overrides, run);
    return call ? this.drawer.drawAndRead(call) : undefined;
  }

  /** The canvas's current pixels (bottom-up rows). */
  readCanvas(): Uint8Array {
    return this.drawer.readCanvas(this.canvas.width, this.canvas.height);
  }

  private frame(now: number): void {
    const t0 = performance.now();
    let drawMs = 0;
    try {
      this.clock.tick(now);
      this.budget.budgetMs = typeof this.params.budget === 'number' ? this.params.budget : this.budget.budgetMs;
      if (this.budget.scale < 1 && !this.budget.interacting(now) && this.budget.frameDone(0, now)) this.dirty = true; // idle: refine
      this.resize();
      this.safeMode.poll();
      if (this.lost || contextLost(this.gl)) return;
      // a background compile that finished: swap it in (or show its errors) and draw
      const built = this.programs.poll();
      if (built === 'swapped' || built === 'failed') {
        this.dirty = true;
        this.events.messages?.();
      }
      if (!this.dirty && this.clock.paused) {
        this.lastDrawAt = undefined; // an idle gap is no frame time
        this.lastShownAt = undefined;
        return;
      }
      if (!this.programs.current) {
        // no program at all (an imported shader that never compiled): promises must not hang
        this.settleFrame(true);
        return;
      }
      // the GPU is still on the last frame: queue nothing behind it (the frame comes next turn)
      if (!this.pacer.ready(now)) return;
      // the first frame waits for its textures (loading since rebuild) rather than drawing one
      // without them first: on a slow GPU that draw costs as much as the frame itself
      if (this.firstFrame && this.channels.pending() && now - this.startedAt < FIRST_FRAME_TEXTURE_WAIT_MS) return;
      this.learnCost(undefined);
      this.safeMode.beforeDraw();
      const d0 = performance.now();
      this.frameMouse = this.mouse.uniform();
      this.gpuClock.begin();
      const complete = this.compositor.draw();
      this.gpuClock.end(this.compositor.shaded);
      const scene = this.compositor.drawn;
      this.drawnScale = (scene?.width ?? this.canvas.width) / Math.max(1, this.canvas.width);
      const strips = scene?.strips ?? 1;
      // the pacer's fence flushes the frame's commands to the GPU: part of submitting the draw
      this.pacer.drawn(now);
      drawMs = performance.now() - d0;
      this.safeMode.afterDraw();
      const waiting = this.channels.pending(); // after drawing, which starts any new loads
      this.dirty = !complete; // a progressive reference keeps drawing until it is complete
      if (complete) {
        this.cleared = false;
        this.shownVersion = this.programs.version;
        if (this.lastShownAt !== undefined && now > this.lastShownAt) {
          const fps = 1000 / (now - this.lastShownAt);
          this.shownFps = this.shownFps === 0 ? fps : this.shownFps + (fps - this.shownFps) * 0.2;
        }
        this.lastShownAt = now;
      }
      this.learnCost(now);
      // the scale moves once per whole frame (mid-frame, a new size would restart its strips)
      if (complete && this.cost.msPerPixel > 0 && this.budget.frameDone(this.cost.frameMs(scene?.width ?? this.canvas.width, scene?.height ?? this.canvas.height), now)) this.dirty = true;
      this.drawnStrips = strips;
      this.drawnStripsForMs = scene?.stripsForMs ?? 0;
      this.lastDrawAt = now;
      const errs = this.compositor.errors;
      const sig = errs.length === 0 ? '[]' : JSON.stringify(errs);
      if (sig !== this.compositorErrors) {
        this.compositorErrors = sig;
        this.events.messages?.();
      }
      if (waiting) {
        // promises wait for the textures; their arrival redraws
        void this.channels.settled().then(() => this.invalidate());
        return;
      }
      this.settleFrame();
    } catch (e) {
      this.appErrors = [{ file: '<app>', line: 0, message: `frame failed: ${(e as Error).message}` }];
      this.events.messages?.();
    } finally {
      this.frameMouse = undefined;
      this.cpuMs.push(performance.now() - t0 - drawMs);
      if (this.cpuMs.length > 240) this.cpuMs.shift();
    }
  }

  /** `failed`: no frame could be drawn; waiting callers are released anyway (errors() says why). */
  private settleFrame(failed = false): void {
    // a caller waiting for "the frame that shows the current state" waits for a compile in flight
    if (this.programs.compiling && !failed) {
      this.dirty = true;
      return;
    }
    if (this.firstFrame && (this.programs.current || failed)) {
      this.firstFrame();
      this.firstFrame = undefined;
    }
    if (Number.isNaN(this.reload.drawnAt) && !Number.isNaN(this.reload.rebuiltAt)) this.reload.drawnAt = Date.now();
    const done = this.afterFrame;
    this.afterFrame = [];
    for (const f of done) f();
  }
}
