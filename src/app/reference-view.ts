// The page's reference view (quality=reference or brute): one strip per frame, top to bottom, over
// the plain image, then it holds. It goes on to render the same reference at N/2 (for view=noise,
// or to refine: `refine` levels), then draws again at 2N, 4N, ... the pixels where the two still
// disagree (reference.ts refine, the same rule as lab.reference); view=noise shows
// |R(N/2) - R(N)| x gain as a heatmap, where refined the last two levels': the reference's own
// error, where it is.
import type { DrawCall } from '../gl/draw';
import type { ParamValues } from '../params';
import { budget, diffGain } from '../scene-params';
import type { Technique } from '../techniques';
import type { Target } from './offscreen-target';
import type { DrawCallFor, ProgramRun } from './program-run';
import {
  type PixelMask,
  type ReferenceMode,
  applyRefinement,
  endProgress,
  extendProgress,
  frozenAt,
  gridAspect,
  halfN,
  passStrips,
  referenceMode,
  referenceParams,
  referenceStripRows,
  referenceUniforms,
  refineLevels,
  refineThreshold,
  refinementMask,
  refiningLabel,
  startProgress,
  stepProgress,
} from './reference';

type Scissor = readonly [number, number, number, number];

/** What the view draws with (the compositor hands in its own collaborators). */
export interface ReferenceViewDeps {
  drawCall: DrawCallFor<DrawCall>;
  drawer: { draw(call: DrawCall, target?: WebGLFramebuffer | null, scissor?: Scissor): void };
  /** `float`: RGBA32F where the GPU renders to it (gl/targets.ts): the reference's images. */
  createTarget(opts?: { float?: boolean }): Target;
  createDiff(): { draw(a: WebGLTexture, b: WebGLTexture, gain: number, width: number, height: number): void };
  /** A refinement level's mask as a texture (gl/mask-texture.ts). */
  createMask(width: number, height: number, bytes: Uint8Array): { texture: WebGLTexture; dispose(): void };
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

/** Parameters only the display reads (the heatmaps' gain, the frame budget): not part of what a reference image is drawn from. */
const DISPLAY_ONLY: readonly string[] = [diffGain.name, budget.name];
const drawnFrom = (params: Readonly<ParamValues>): ParamValues => Object.fromEntries(Object.entries(params).filter(([k]) => !DISPLAY_ONLY.includes(k)));

/** The refinement after both images: levels done, the one drawing, and which pixels the last one drew. */
interface Refining {
  done: number;
  settled: boolean;
  eligible?: Uint8Array;
  /** The estimate's coarser levels from the first level on, kept here: the N/2 target (written back for view=noise) would round-trip them through /255 and x255. */
  coarser?: Float32Array;
  level?: { n: number; mask: PixelMask; texture: { texture: WebGLTexture; dispose(): void }; strips: [number, number][]; next: number };
}

export class ReferenceView {
  private readonly full: Strips = { target: undefined, row: 0 };
  private readonly half: Strips = { target: undefined, row: 0 };
  private refining: Refining = { done: 0, settled: true };
  /** The image was complete at the last frame (its bar ended then). */
  private shownWhole = true;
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
    const levels = refineLevels(scene.params);
    const withHalf = noise || levels > 0;
    const params = referenceParams(mode, scene.params);
    // with time running a restart per frame would never finish: the image holds the instant it
    // started at (its progress label says which); paused, a new time is a new image
    // the image's key: what it is drawn from, not how it is shown (view=noise draws the shaded
    // image, its heatmap's gain is the display's): switching to the noise view, or dragging its gain,
    // shows the image already drawn instead of drawing it again
    const key = JSON.stringify([this.deps.version(), scene.channelGeneration, scene.tech.slug, drawnFrom(params), withHalf, scene.paused ? scene.time : 'running', w, h]);
    const restart = key !== this.key;
    const at = frozenAt(restart ? scene.time : this.at);
    const call = run && drawCall({ ...at, ...referenceUniforms(mode, n, false, gridAspect(scene.params)) }, { ...run, params });
    const callHalf = withHalf && run ? drawCall({ ...at, ...referenceUniforms(mode, halfN(n), false, gridAspect(scene.params)) }, { ...run, params }) : undefined;
    if (!call) {
      const plain = drawCall();
      if (plain) drawer.draw(plain);
      return true;
    }
    this.deps.pin(call.info);
    this.full.target ??= this.deps.createTarget({ float: true });
    const resized = this.full.target.ensure(w, h);
    if (withHalf) (this.half.target ??= this.deps.createTarget({ float: true })).ensure(w, h);
    if (resized || restart) {
      // u_refMasked, u_refEveryFetch: a program keeps its uniforms, and this may be the reference program itself
      const plain = drawCall({ ...at, u_refMasked: false, u_refEveryFetch: false }, { info: this.deps.current() ?? call.info, tech: scene.tech, params });
      if (!plain) return true;
      this.key = key;
      this.at = Number(at.iTime);
      this.full.row = h;
      this.half.row = withHalf ? h : 0;
      this.strip = 0;
      this.dropLevel();
      this.refining = { done: 0, settled: levels === 0 };
      drawer.draw(plain, this.full.target.framebuffer); // the plain image until the strips cover it
      this.strips = Math.ceil(h / referenceStripRows(h, n)) + (withHalf ? Math.ceil(h / referenceStripRows(h, halfN(n))) : 0);
      const half = withHalf ? ` + ${halfN(n)}×${halfN(n)} for ${noise ? 'the noise view' : 'where to refine'}` : '';
      startProgress(`${mode}, ${n}×${n} rays${half}${scene.paused ? '' : ` at t = ${scene.time.toFixed(2)} s (time runs on; pause to follow it)`}`, this.strips, this);
      this.shownWhole = false; // even an image done in this one frame ends its bar below
    }
    if (this.full.row > 0) this.step(this.full, call, h, n);
    else if (callHalf && this.half.row > 0) this.step(this.half, callHalf, h, halfN(n));
    else if (!this.refining.settled) this.refine(scene, mode, levels, n, at, run, params);
    const complete = this.full.row === 0 && this.half.row === 0 && this.refining.settled;
    if (complete && !this.shownWhole) endProgress(this);
    this.shownWhole = complete;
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
    if (this.full.row === 0 && this.half.row === 0 && this.refining.settled) return;
    this.full.row = this.half.row = 0;
    this.dropLevel();
    this.refining = { done: 0, settled: true };
    this.key = '';
    endProgress(this);
  }

  /**
   * One refinement strip a frame: at a level's start its mask (from both images read back), the
   * N/2 image takes the N one's pixels there; then its strips draw those pixels again, in place.
   */
  private refine(scene: ReferenceScene, mode: ReferenceMode, levels: number, n: number, at: Record<string, unknown>, run: ProgramRun | undefined, params: ParamValues): void {
    const r = this.refining;
    const full = this.full.target;
    const half = this.half.target;
    if (!run || !full || !half) return void (r.settled = true);
    if (!r.level) {
      const data = full.readLevels();
      const coarser = r.coarser ?? half.readLevels();
      const mask = r.done < levels ? refinementMask(scene.width, scene.height, data, coarser, refineThreshold(r.done + 1), r.eligible) : undefined;
      if (!mask || mask.count === 0) return void (r.settled = true);
      applyRefinement(mask, data, coarser, data); // where masked the N/2 image takes N's pixels (N's are drawn again)
      half.writeLevels(coarser);
      r.coarser = coarser;
      const fine = n * 2 ** (r.done + 1);
      const strips = passStrips(scene.width, scene.height, fine, 0, scene.height, mask);
      r.level = { n: fine, mask, texture: this.deps.createMask(scene.width, scene.height, mask.bytes), strips, next: 0 };
      this.strips += strips.length;
      extendProgress(strips.length, refiningLabel(mask.count, fine), this);
    }
    const l = r.level;
    const call = this.deps.drawCall({ ...at, ...referenceUniforms(mode, l.n, true, gridAspect(scene.params)) }, { ...run, params });
    const [y, rows] = l.strips[l.next] ?? [0, 0];
    if (call && rows > 0) this.deps.drawer.draw({ ...call, mask: l.texture.texture }, full.framebuffer, [0, y, call.width, rows]);
    stepProgress(++this.strip, this);
    if (++l.next < l.strips.length) return;
    r.eligible = l.mask.bytes;
    r.done++;
    this.dropLevel();
  }

  private dropLevel(): void {
    this.refining.level?.texture.dispose();
    this.refining.level = undefined;
  }

  private step(s: Strips, call: DrawCall, h: number, n: number): void {
    if (!s.target) return;
    // top down, each strip's bottom at a multiple of the (even) step: no 2x2 quad cut in two (passStrips)
    const step = referenceStripRows(h, n);
    const y = Math.max(0, Math.ceil(s.row / step) * step - step);
    this.deps.drawer.draw(call, s.target.framebuffer, [0, y, call.width, s.row - y]);
    s.row = y;
    stepProgress(++this.strip, this);
  }
}
