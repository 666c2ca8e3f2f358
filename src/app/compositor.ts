// What a frame shows: the technique alone, an A/B split (B right of the divider), the difference
// view |A - B|, or the ground-truth reference rendered progressively in strips (reference-view.ts).
// Moving the divider only changes a scissor rectangle: nothing recompiles.
import type { DrawCall } from '../gl/draw';
import type { ParamValues } from '../params';
import type { SourceError } from '../shaders/includes';
import type { Technique } from '../techniques';
import { carryOver } from '../params';
import type { Target } from './offscreen-target';
import type { DrawCallFor, ProgramRun } from './program-run';
import type { Programs } from './programs';
import { viewNeedsInstrument } from '../shaders/prelude';
import { compileReference, referenceMode } from './reference';
import { type ReferenceScene, ReferenceView, type ReferenceViewDeps } from './reference-view';

export type { Target } from './offscreen-target';

type Scissor = readonly [number, number, number, number];
type Framebuffer = WebGLFramebuffer | null;

/** What the compositor draws with: the GL side is handed in, so the decisions can be tested alone. */
export interface CompositorDeps {
  programs: Pick<Programs, 'compile' | 'current' | 'version' | 'pin'>;
  sources(): ReadonlyMap<string, string>;
  /** The state the frame shows, read once per frame. */
  scene(): CompositorScene;
  drawCall: DrawCallFor<DrawCall>;
  drawer: { draw(call: DrawCall, target?: Framebuffer, scissor?: Scissor): void };
  createTarget(opts?: { float?: boolean }): Target;
  /** The |A - B| heatmap pass onto the canvas (gl/diff-pass.ts), made on first use. */
  createDiff(): { draw(a: WebGLTexture, b: WebGLTexture, gain: number, width: number, height: number): void };
  /** A refinement mask texture for the reference view (gl/mask-texture.ts). */
  createMask: ReferenceViewDeps['createMask'];
}

/** The reference view's scene (channelGeneration restarts the reference), and how this frame is drawn. */
export interface CompositorScene extends ReferenceScene {
  /**
   * Set while the frame budget renders below full resolution: the canvas's size. The frame is then
   * drawn at width x height into the corner of an offscreen target as large as the canvas (so a
   * changing scale reallocates nothing) and scaled up onto the canvas.
   */
  output?: { width: number; height: number };
  /**
   * Set while a whole frame (at the size it renders at) costs more than the frame budget allows one
   * submission: draw it in this many strips, one per call, offscreen (one set of uniforms for all of
   * them), and show it when whole; the canvas keeps the last whole image meanwhile, and an input
   * waits for one strip, not a frame.
   */
  strips?: number;
  /** The whole frame's cost (ms) the strip count was laid out for: the frame loop's estimate. */
  stripsForMs?: number;
}

/** The compositor's pins in Programs: B or the reference, whichever the frame draws. */
const PIN_OWNER = 'compositor';

export class Compositor {
  /** Technique B of an A/B comparison. */
  compare: Technique | undefined;
  /** Divider position, 0..1 of the width: A left of it, B right. */
  split = 0.5;
  /** Compile errors of B or of the reference program (shown like any error). */
  errors: SourceError[] = [];
  private a: Target | undefined;
  private b: Target | undefined;
  private diff: ReturnType<CompositorDeps['createDiff']> | undefined;
  private low: Target | undefined;
  private whole: Target | undefined;
  /** The frame being drawn in strips: its draw call, what it shows, and the row the next strip ends at. */
  private strip: { call: DrawCall; key: string; row: number } | undefined;
  private reference: ReferenceView | undefined;
  /** The scene the last draw() showed (its size, strips): what the frame loop reads back. */
  drawn: CompositorScene | undefined;
  /**
   * Pixels the last draw() shaded with a technique's program (a strip's, both halves of a split,
   * both images of the difference view); 0 where its cost does not scale with them (the reference).
   */
  shaded = 0;

  constructor(private readonly deps: CompositorDeps) {}

  /** Technique B's run: its program and the shared values of A's state. */
  runB(view?: string, params: ParamValues = this.deps.scene().params): ProgramRun | undefined {
    const t = this.compare;
    if (!t) return undefined;
    const own = carryOver(t.params, params, this.deps.scene().tech.params);
    if (view) own.view = view;
    const built = this.deps.programs.compile(t, this.deps.sources(), { instrument: viewNeedsInstrument(own.view) });
    this.errors = built.errors.map((e) => ({ ...e, message: `(B: ${t.slug}) ${e.message}` }));
    if (!built.info) return undefined;
    return { info: built.info, tech: t, params: own };
  }

  /** Progress of the reference image, 0..1 (1 when none is shown). */
  get progress(): number {
    return referenceMode(this.deps.scene().params) ? (this.reference?.progress ?? 0) : 1;
  }

  /** The reference variant of a technique (N x N sub-pixel rays; reference.ts). */
  runReference(tech: Technique, params: ParamValues = this.deps.scene().params): ProgramRun | undefined {
    const built = compileReference(this.deps, tech, params.view);
    this.errors = built.errors;
    return built.info ? { info: built.info, tech, params } : undefined;
  }

  /** Draw this frame; returns false while a progressive image is still incomplete. */
  draw(): boolean {
    const { drawer, drawCall, programs } = this.deps;
    const scene = this.deps.scene();
    this.drawn = scene;
    const { width: w, height: h, params } = scene;
    this.errors = [];
    this.shaded = 0;
    if (referenceMode(params)) return this.referenceView().draw(scene);
    this.reference?.leave();
    const info = programs.current?.info;
    if (!info) return true;
    const diff = params.view === 'diff';
    const b = this.compare ? this.runB(diff ? 'shaded' : undefined, params) : undefined;
    this.pin(b?.info);
    // A: in the difference view its shaded image, else the current state as it is
    const call = drawCall({}, diff && b ? { info, tech: scene.tech, params: { ...params, view: 'shaded' } } : undefined);
    if (!call) return true;
    // below full resolution: into the corner of the offscreen target, scaled up at the end
    const out = scene.output && !(diff && b) ? scene.output : undefined;
    if (out) {
      this.low ??= this.deps.createTarget();
      this.low.ensure(out.width, out.height);
    }
    const target = out && this.low ? this.low.framebuffer : null;
    const done = (): boolean => {
      if (out) this.low?.blitScaled(w, h, null, out);
      return true;
    };
    if (!b) {
      if ((scene.strips ?? 1) > 1) return this.drawStrip(call, scene);
      this.strip = undefined;
      drawer.draw(call, target);
      this.shaded = w * h;
      return done();
    }
    this.strip = undefined;
    const callB = drawCall({}, b);
    if (!callB) return true;
    if (diff) {
      this.a ??= this.deps.createTarget();
      this.b ??= this.deps.createTarget();
      this.a.ensure(w, h);
      this.b.ensure(w, h);
      drawer.draw(call, this.a.framebuffer);
      drawer.draw(callB, this.b.framebuffer);
      this.shaded = 2 * w * h;
      this.diff ??= this.deps.createDiff();
      this.diff.draw(this.a.texture, this.b.texture, Number(params.gain ?? 8), w, h);
      return true;
    }
    const x = Math.round(Math.min(1, Math.max(0, this.split)) * w);
    drawer.draw(call, target, [0, 0, x, h]);
    drawer.draw(callB, target, [x, 0, w - x, h]);
    this.shaded = w * h;
    return done();
  }

  /**
   * The next strip of a frame drawn in strips (top to bottom); true when the frame is whole and
   * shown. A frame in strips is finished with the uniforms of its first strip: a parameter or the
   * time changing meanwhile does not restart it (a slider dragged on every event would otherwise
   * never show a frame); the next frame takes the new values. A new program, size or texture set
   * does restart it. Below full resolution it is built in the corner of the scaled-up target.
   */
  private drawStrip(call: DrawCall, scene: CompositorScene): boolean {
    const { width: w, height: h, output: out } = scene;
    const built = out ? (this.low ??= this.deps.createTarget()) : (this.whole ??= this.deps.createTarget());
    const fresh = built.ensure(out?.width ?? w, out?.height ?? h);
    const key = JSON.stringify([scene.tech.slug, scene.channelGeneration, w, h, out?.width, out?.height]);
    if (fresh || !this.strip || this.strip.key !== key || this.strip.call.info !== call.info) this.strip = { call, key, row: h };
    const rows = Math.ceil(h / Math.max(1, scene.strips ?? 1));
    const y = Math.max(0, this.strip.row - rows);
    this.deps.drawer.draw(this.strip.call, built.framebuffer, [0, y, w, this.strip.row - y]);
    this.shaded = w * (this.strip.row - y);
    this.strip.row = y;
    if (y > 0) return false;
    if (out) built.blitScaled(w, h, null, out);
    else built.blitTo(null);
    this.strip = undefined;
    return true;
  }

  /** Keep `info` (B, the reference) from eviction while it is drawn; a new set only when it changes. */
  private pin(info: ProgramRun['info'] | undefined): void {
    if (info !== this.pinned) this.deps.programs.pin(PIN_OWNER, info ? [info] : []);
    this.pinned = info;
  }

  private pinned: ProgramRun['info'] | undefined;

  private referenceView(): ReferenceView {
    const d = this.deps;
    this.reference ??= new ReferenceView({
      drawCall: d.drawCall,
      drawer: d.drawer,
      createTarget: (o) => d.createTarget(o),
      createDiff: () => d.createDiff(),
      createMask: (w, h, bytes) => d.createMask(w, h, bytes),
      runReference: (t, p) => this.runReference(t, p),
      pin: (info) => this.pin(info),
      current: () => d.programs.current?.info,
      version: () => d.programs.version,
    });
    return this.reference;
  }
}
