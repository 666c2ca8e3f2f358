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
import { ReferenceView } from './reference-view';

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
  createTarget(): Target;
  /** The |A - B| heatmap pass onto the canvas (gl/diff-pass.ts), made on first use. */
  createDiff(): { draw(a: WebGLTexture, b: WebGLTexture, gain: number, width: number, height: number): void };
}

export interface CompositorScene {
  tech: Technique;
  params: ParamValues;
  time: number;
  width: number;
  height: number;
  /** Changes whenever a channel's texture can have changed (restarts the reference). */
  channelGeneration: number;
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
  private reference: ReferenceView | undefined;

  constructor(private readonly deps: CompositorDeps) {}

  /** Technique B's run: its program and the shared values of A's state. */
  runB(view?: string, params: ParamValues = this.deps.scene().params): ProgramRun | undefined {
    const t = this.compare;
    if (!t) return undefined;
    const own = carryOver(t.params, params);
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
    const { width: w, height: h, params } = scene;
    this.errors = [];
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
    if (!b) {
      drawer.draw(call);
      return true;
    }
    const callB = drawCall({}, b);
    if (!callB) return true;
    if (diff) {
      this.a ??= this.deps.createTarget();
      this.b ??= this.deps.createTarget();
      this.a.ensure(w, h);
      this.b.ensure(w, h);
      drawer.draw(call, this.a.framebuffer);
      drawer.draw(callB, this.b.framebuffer);
      this.diff ??= this.deps.createDiff();
      this.diff.draw(this.a.texture, this.b.texture, Number(params.gain ?? 8), w, h);
      return true;
    }
    const x = Math.round(Math.min(1, Math.max(0, this.split)) * w);
    drawer.draw(call, null, [0, 0, x, h]);
    drawer.draw(callB, null, [x, 0, w - x, h]);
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
      createTarget: () => d.createTarget(),
      createDiff: () => d.createDiff(),
      runReference: (t, p) => this.runReference(t, p),
      pin: (info) => this.pin(info),
      current: () => d.programs.current?.info,
      version: () => d.programs.version,
    });
    return this.reference;
  }
}
