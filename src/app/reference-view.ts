// The page's reference view (quality=reference or brute): one strip per frame, top to bottom, over
// the plain image, then it holds. With view=noise it goes on to render the same reference at N/2
// and shows |R(N/2) - R(N)| x gain as a heatmap: the reference's own error, where it is.
import type { DrawCall } from '../gl/draw';
import type { ParamValues } from '../params';
import type { Technique } from '../techniques';
import type { Target } from './offscreen-target';
import type { DrawCallFor, ProgramRun } from './program-run';
import { frozenAt, halfN, referenceMode, referenceParams, referenceProgress, referenceStripRows, referenceUniforms, startProgress, stepProgress } from './reference';

type Scissor = readonly [number, number, number, number];

/** What the view draws with (the compositor hands in its own collaborators). */
export interface ReferenceViewDeps {
  drawCall: DrawCallFor<DrawCall>;
  drawer: { draw(call: DrawCall, target?: WebGLFramebuffer | null, scissor?: Scissor): void };
  createTarget(): Target;
  createDiff(): { draw(a: WebGLTexture, b: WebGLTexture, gain: number, width: number, height: number): void };
  /** The reference variant of a technique (compiled, its errors reported by the caller). */
  runReference(tech: Technique, params: ParamValues): ProgramRun | undefined;
  /** Keep the program drawn from eviction. */
  pin(info: ProgramRun['info'] | undefined): void;
  /** The program the page shows (the plain image under the strips). */
  current(): ProgramRun['info'] | undefined;
  /** Changes whenever a program can have changed. */
  version(): number;
}

/** What this frame shows. */
export interface ReferenceScene {
  tech: Technique;
  params: ParamValues;
  time: number;
  /** Time stands still: a new time (a scrub, a step) is a new image. Running, the image holds the instant it started at. */
  paused?: boolean;
  width: number;
  height: number;
  channelGeneration: number;
}

/** One progressively drawn reference image at N x N rays. */
interface Strips {
  target: Target | undefined;
  row: number;
}

export class ReferenceView {
  private readonly full: Strips = { target: undefined, row: 0 };
  private readonly half: Strips = { target: undefined, row: 0 };
  private diff: ReturnType<ReferenceViewDeps['createDiff']> | undefined;
  private key = '';
  /** The scene time the image is rendered at (every strip at the same instant). */
  private at = 0;
  private strip = 0;
  /** 0..1 of the strips this image needs. */
  progress = 1;
  private strips = 0;

  constructor(private readonly deps: ReferenceViewDeps) {}

  /** Draw this frame; returns false while the image is still incomplete. */
  draw(scene: ReferenceScene): boolean {
    const { drawCall, drawer } = this.deps;
    const { width: w, height: h } = scene;
    const mode = referenceMode(scene.params) ?? 'reference';
    const run = this.deps.runReference(scene.tech, scene.params);
    const n = Math.max(1, Math.round(Number(scene.params.samples ?? 8)));
    const noise = scene.params.view === 'noise';
    const params = referenceParams(mode, scene.params);
    // with time running a restart per frame would never finish: the image holds the instant it
    // started at (its progress label says which); paused, a new time is a new image
    const key = JSON.stringify([this.deps.version(), scene.channelGeneration, scene.tech.slug, scene.params, scene.paused ? scene.time : 'running', w, h]);
    const restart = key !== this.key;
    const at = frozenAt(restart ? scene.time : this.at);
    const call = run && drawCall({ ...at, ...referenceUniforms(mode, n) }, { ...run, params });
    const callHalf = noise && run ? drawCall({ ...at, ...referenceUniforms(mode, halfN(n)) }, { ...run, params }) : undefined;
    if (!call) {
      const plain = drawCall();
      if (plain) drawer.draw(plain);
      return true;
    }
    this.deps.pin(call.info);
    this.full.target ??= this.deps.createTarget();
    const resized = this.full.target.ensure(w, h);
    if (noise) (this.half.target ??= this.deps.createTarget()).ensure(w, h);
    if (resized || restart) {
      const plain = drawCall(at, { info: this.deps.current() ?? call.info, tech: scene.tech, params });
      if (!plain) return true;
      this.key = key;
      this.at = Number(at.iTime);
      this.full.row = h;
      this.half.row = noise ? h : 0;
      this.strip = 0;
      drawer.draw(plain, this.full.target.framebuffer); // the plain image until the strips cover it
      this.strips = Math.ceil(h / referenceStripRows(h, n)) + (noise ? Math.ceil(h / referenceStripRows(h, halfN(n))) : 0);
      startProgress(`${mode}, ${n}×${n} rays${noise ? ` + ${halfN(n)}×${halfN(n)} for the noise view` : ''}${scene.paused ? '' : ` at t = ${scene.time.toFixed(2)} s (time runs on; pause to follow it)`}`, this.strips);
    }
    if (this.full.row > 0) this.step(this.full, call, h, n);
    else if (callHalf && this.half.row > 0) this.step(this.half, callHalf, h, halfN(n));
    const complete = this.full.row === 0 && this.half.row === 0;
    this.progress = complete ? 1 : this.strip / Math.max(1, this.strips);
    if (noise && complete && this.half.target) {
      this.diff ??= this.deps.createDiff();
      this.diff.draw(this.full.target.texture, this.half.target.texture, Number(scene.params.gain ?? 8), w, h);
    } else {
      this.full.target.blitTo(null);
    }
    return complete;
  }

  /** The page left the reference view: an unfinished image restarts next time, and its bar goes. */
  leave(): void {
    if (this.full.row === 0 && this.half.row === 0) return;
    this.full.row = this.half.row = 0;
    this.key = '';
    referenceProgress.active = false;
  }

  private step(s: Strips, call: DrawCall, h: number, n: number): void {
    if (!s.target) return;
    const y = Math.max(0, s.row - referenceStripRows(h, n));
    this.deps.drawer.draw(call, s.target.framebuffer, [0, y, call.width, s.row - y]);
    s.row = y;
    stepProgress(++this.strip);
  }
}
