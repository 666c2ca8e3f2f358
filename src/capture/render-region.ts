// Offscreen rendering of any rectangle of the image the canvas would show at any size: the whole
// composition (technique, A/B split, difference view, reference) with iResolution of the full
// image and u_tileOffset at the rectangle's corner, so each pixel sees the fragCoord, camera and
// aspect it has in the untiled image. Time can be given per frame (offline recording).
import type { App } from '../app/app';
import { applyRefinement, gridAspect, halfN, passStrips, referenceMode, referenceParams, referenceUniforms, refineLevels, refineThreshold, refinementMask } from '../app/reference';
import { type Rect, cutRect, evenRect } from '../app/quad-align';
import type { Size } from '../app/url-state';
import type { DrawCall } from '../gl/draw';
import { DiffPass } from '../gl/diff-pass';
import { MaskTexture } from '../gl/mask-texture';
import { RenderTarget } from '../gl/targets';

/** Pixels of the full image, GL convention: x from the left, y from the bottom. */
export type Region = Rect;

/** The Shadertoy time uniforms of one recorded frame. */
export interface FrameTime {
  time: number;
  delta: number;
  frame: number;
  fps: number;
}

export class RegionRenderer {
  private readonly out: RenderTarget;
  private a: RenderTarget | undefined;
  private b: RenderTarget | undefined;
  /** The reference at N and N/2: float where the GPU renders to it, as on the page (gl/targets.ts). */
  private refFull: RenderTarget | undefined;
  private refHalf: RenderTarget | undefined;
  private diff: DiffPass | undefined;

  constructor(private readonly app: App) {
    this.out = new RenderTarget(app.drawer.gl);
  }

  /**
   * Region `r` of the image at `full` size, rows bottom-up. Throws when nothing can be drawn.
   * Drawn over the region widened to even image coordinates and cut back: a GPU runs 2x2 quads from
   * the target's corner, so only a region from an even x and y has the image's quads, for the
   * implicit derivatives and for the reference's refinement (whole quads), whatever the tiling.
   */
  render(full: Size, r: Region, t?: FrameTime): Uint8Array {
    const e = evenRect(full, r);
    if (e.x === r.x && e.y === r.y && e.width === r.width && e.height === r.height) return this.renderExact(full, r, t);
    return cutRect(this.renderExact(full, e, t), e, r);
  }

  private renderExact(full: Size, r: Region, t?: FrameTime): Uint8Array {
    const app = this.app;
    const gl = app.drawer.gl;
    const ov: Record<string, unknown> = { iResolution: [full.width, full.height, 1], u_tileOffset: [r.x, r.y] };
    if (t) Object.assign(ov, { iTime: t.time, iTimeDelta: t.delta, iFrame: t.frame, iFrameRate: t.fps, iChannelTime: [t.time, t.time, t.time, t.time] });
    const sized = (c: DrawCall | undefined): DrawCall => {
      if (!c) throw new Error('no program to draw (see the error list)');
      return { ...c, width: r.width, height: r.height };
    };
    this.out.ensure(r.width, r.height);
    const fb = this.out.framebuffer;
    const c = app.compositor;
    const mode = referenceMode(app.params);
    if (mode) {
      // the reference itself, refined as on the page (view=noise, the page's comparison of N/2
      // with N, is not captured)
      const run = c.runReference(app.tech);
      const n = Math.max(1, Math.round(Number(app.params.samples ?? 8)));
      const at = (k: number, masked = false): DrawCall =>
        sized(run ? app.drawCall({ ...ov, ...referenceUniforms(mode, k, masked, gridAspect(app.params)) }, { ...run, params: referenceParams(mode, app.params) }) : app.drawCall(ov));
      const full = (this.refFull ??= new RenderTarget(gl, { float: true }));
      full.ensure(r.width, r.height);
      app.drawer.draw(at(n), full.framebuffer);
      const levels = refineLevels(app.params);
      if (!run || levels === 0) return full.read();
      const half = (this.refHalf ??= new RenderTarget(gl, { float: true }));
      half.ensure(r.width, r.height);
      app.drawer.draw(at(halfN(n)), half.framebuffer);
      this.refined(at, n, levels, full, half.readLevels(), r);
      return full.read(); // its bytes as the GPU rounds them, as the page's and lab.reference's
    }
    const info = app.programs.current?.info;
    if (!info) throw new Error('no program to draw (see the error list)');
    const diff = app.params.view === 'diff';
    const b = c.compare ? c.runB(diff ? 'shaded' : undefined) : undefined;
    const callA = sized(app.drawCall(ov, diff && b ? { info, tech: app.tech, params: { ...app.params, view: 'shaded' } } : undefined));
    if (!b) {
      app.drawer.draw(callA, fb);
      return this.out.read();
    }
    const callB = sized(app.drawCall(ov, b));
    if (diff) {
      this.a ??= new RenderTarget(gl);
      this.b ??= new RenderTarget(gl);
      this.a.ensure(r.width, r.height);
      this.b.ensure(r.width, r.height);
      app.drawer.draw(callA, this.a.framebuffer);
      app.drawer.draw(callB, this.b.framebuffer);
      this.diff ??= new DiffPass(gl);
      this.diff.draw(this.a.texture, this.b.texture, Number(app.params.gain ?? 8), r.width, r.height, fb);
      return this.out.read();
    }
    // the divider where the canvas puts it, in full-image pixels, then into this region
    const x = Math.min(r.width, Math.max(0, Math.round(Math.min(1, Math.max(0, c.split)) * full.width) - r.x));
    if (x > 0) app.drawer.draw(callA, fb, [0, 0, x, r.height]);
    if (x < r.width) app.drawer.draw(callB, fb, [x, 0, r.width - x, r.height]);
    return this.out.read();
  }

  /**
   * The reference of a region refined like lab.reference's (app/reference.ts refine), on its
   * unrounded levels: every level drawn over the region at once, into `full` in place (unmasked
   * pixels are discarded). Each 2x2 quad's decision is its own and the region starts on even image
   * coordinates (render), so a tiled capture refines exactly as an untiled one.
   */
  private refined(at: (n: number, masked: boolean) => DrawCall, n: number, levels: number, full: RenderTarget, coarser: Float32Array, r: Region): void {
    const data = full.readLevels();
    let eligible: Uint8Array | undefined;
    for (let level = 1; level <= levels; level++) {
      const mask = refinementMask(r.width, r.height, data, coarser, refineThreshold(level), eligible);
      if (mask.count === 0) break;
      const tex = new MaskTexture(this.app.drawer.gl, r.width, r.height, mask.bytes);
      const fine = n * 2 ** level;
      const call = { ...at(fine, true), mask: tex.texture };
      try {
        // in strips of a plain strip's rays, each submitted alone: no one draw runs for long
        for (const [y, rows] of passStrips(r.width, r.height, fine, 0, r.height, mask)) {
          this.app.drawer.draw(call, full.framebuffer, [0, y, r.width, rows]);
          this.app.drawer.submit();
        }
      } finally {
        tex.dispose();
      }
      applyRefinement(mask, data, coarser, full.readLevels());
      eligible = mask.bytes;
    }
  }

  dispose(): void {
    this.out.dispose();
    this.a?.dispose();
    this.b?.dispose();
    this.refFull?.dispose();
    this.refHalf?.dispose();
  }
}
