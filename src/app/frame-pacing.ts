// Frame pacing: at most one frame in flight on the GPU. The page's requestAnimationFrame keeps
// coming while a heavy shader's frame is still being rendered (on SwiftShader, for hundreds of
// milliseconds); a frame drawn then only queues behind it, and everything after it waits too: a
// compile's status query, a hot reload's first frame, the next input's frame. So a frame is drawn
// only once the GPU is through the previous one (a fence), or after MAX_WAIT_MS whatever the fence
// says, so a fence that never signals cannot stop the page.
import type { Fence } from '../gl/fence';

/** The longest a frame waits for the previous one's fence before drawing anyway. */
export const MAX_WAIT_MS = 2000;

export class FramePacer {
  private inFlight: { fence: Fence; at: number } | undefined;
  /** Frames skipped because the previous one was still on the GPU. */
  skipped = 0;

  constructor(private readonly fence: () => Fence) {}

  /** May a frame be drawn at `now`? False while the previous frame is still on the GPU. */
  ready(now: number): boolean {
    const f = this.inFlight;
    if (!f) return true;
    if (f.fence.signaled() || now - f.at > MAX_WAIT_MS) {
      this.clear();
      return true;
    }
    this.skipped++;
    return false;
  }

  /** A frame was submitted at `now`: fence it. */
  drawn(now: number): void {
    this.clear();
    this.inFlight = { fence: this.fence(), at: now };
  }

  /** Forget the frame in flight (context lost or restored: its fence means nothing). */
  clear(): void {
    this.inFlight?.fence.dispose();
    this.inFlight = undefined;
  }
}
