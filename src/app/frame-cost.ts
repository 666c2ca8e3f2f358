// What a frame costs at any size, learnt from the frames drawn: the time each submission took over
// the pixels it shaded. It sizes strips (a frame too slow for one submission is drawn in several,
// app.ts) and gives the frame budget its frame times at the scale it renders at. Pure logic.

/**
 * A program's first frame (a hot reload, an edit, a switch) is drawn in strips of about this many ms
 * at most: whole up to 1.5x it. The user is waiting to see it, and strips of one budget would each
 * wait for the animation frame after the one before; the cap keeps an input (and a GPU watchdog)
 * from waiting on one draw of seconds.
 */
export const FIRST_FRAME_STRIP_MS = 200;

/**
 * While nobody interacts, a frame in strips takes strips of about this many ms (or the budget, if
 * larger): no input is waiting on them, and fewer, larger strips finish a whole frame sooner (an
 * animation at full resolution). An input that comes waits for at most one.
 */
export const IDLE_STRIP_MS = 33;

/** The most strips a frame is drawn in (each at least one row). */
export const MAX_STRIPS = 256;

export class FrameCost {
  /** ms per shaded pixel of the current program (0: not known yet). */
  msPerPixel = 0;

  /** A submission of `pixels` shaded pixels took `ms` on the GPU (timer query): the best measure. */
  gpu(ms: number, pixels: number): void {
    if (pixels > 0 && ms > 0) this.msPerPixel = ms / pixels;
  }

  /**
   * Without GPU timing: the interval until the next submission. It has a floor (the page's
   * compositing, the display's rate) that is no cost of the draw, so learnt from a strip it would
   * only ever grow the strip count: a strip's interval may lower the estimate, a whole frame's sets it.
   */
  interval(ms: number, pixels: number, wasStrip: boolean): void {
    if (pixels <= 0 || ms <= 0) return;
    const perPixel = ms / pixels;
    this.msPerPixel = wasStrip && this.msPerPixel > 0 ? Math.min(this.msPerPixel, perPixel) : perPixel;
  }

  /** A whole frame's cost (ms) at `width` x `height`. */
  frameMs(width: number, height: number): number {
    return this.msPerPixel * width * height;
  }

  /**
   * Strips for a frame of `width` x `height` under a budget of `budgetMs` per submission: 1 while it
   * costs at most 1.5 budgets, else about one budget each (0 turns strips off).
   */
  strips(width: number, height: number, budgetMs: number): number {
    if (budgetMs <= 0) return 1;
    const ms = this.frameMs(width, height);
    return ms > 1.5 * budgetMs ? Math.max(1, Math.min(MAX_STRIPS, height, Math.ceil(ms / budgetMs))) : 1;
  }
}
