// The frame budget: while the user interacts (types, drags a slider or the camera, scrubs time) and
// frames take longer than the budget, the lab renders at a lower resolution, so the page answers
// the next input quickly; once the user has been idle for IDLE_MS it refines to full resolution.
// Pure logic (no DOM, no WebGL): the app feeds it frame times and interactions and reads `scale`.
// Anything that must be exact (size=WxH, lab.set promises, screenshots, measurements, references)
// asks for full resolution, which the app honours whatever the budget says.

import { DEFAULT_BUDGET_MS } from '../scene-params';

/** Quiet time after the last input before the lab draws at full resolution again. */
export const IDLE_MS = 300;
/** The smallest linear render scale: a quarter of the width and height. */
export const MIN_SCALE = 0.25;

export class FrameBudget {
  /** Linear render scale in MIN_SCALE..1 (1 = full resolution). */
  scale = 1;
  /** The last frame time it was given (ms). */
  lastFrameMs = 0;
  private lastInput = -Infinity;

  /** `budgetMs`: the frame time to stay under while interacting; 0 turns the budget off. */
  constructor(public budgetMs = DEFAULT_BUDGET_MS) {}

  /**
   * An input event at time `now` (ms). The first of a burst starts at the scale the last frame time
   * asks for, so the frame that answers it is already within the budget.
   */
  interact(now: number): void {
    if (!this.interacting(now) && this.budgetMs > 0 && this.lastFrameMs > this.budgetMs) {
      this.scale = Math.round(Math.max(MIN_SCALE, Math.sqrt(this.budgetMs / this.lastFrameMs)) * 100) / 100;
    }
    this.lastInput = now;
  }

  /** Input within IDLE_MS, or within two frames where frames are slower than that (a slow frame holds the input back). */
  interacting(now: number): boolean {
    return now - this.lastInput < Math.max(IDLE_MS, 2 * this.lastFrameMs);
  }

  /**
   * A frame was drawn at the current scale and took `frameMs`. While interacting the scale moves so
   * the next frame fits the budget (cost taken as proportional to the pixel count); when idle it is
   * 1. Returns true when the scale changed (the caller redraws at the new size).
   */
  frameDone(frameMs: number, now: number): boolean {
    const before = this.scale;
    this.lastFrameMs = frameMs;
    if (this.budgetMs <= 0 || !this.interacting(now)) this.scale = 1;
    else if (frameMs > this.budgetMs) this.scale = Math.max(MIN_SCALE, this.scale * Math.sqrt(this.budgetMs / frameMs));
    else if (frameMs < 0.5 * this.budgetMs) this.scale = Math.min(1, this.scale * 1.25);
    this.scale = Math.round(this.scale * 100) / 100;
    return this.scale !== before;
  }

  /** Back to full resolution at once (context restore, a promise that needs exact pixels). */
  reset(): void {
    this.scale = 1;
    this.lastInput = -Infinity;
  }
}
