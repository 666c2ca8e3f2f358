// Shadertoy time: iTime, iTimeDelta, iFrame, iFrameRate, with pause, resume, restart and step.
// Pure: the caller passes the wall clock in milliseconds.
export class Clock {
  time = 0;
  delta = 0;
  frame = 0;
  /** Frames per second, smoothed over about half a second of frames. */
  fps = 0;
  paused = false;
  private last: number | undefined;

  /** Advance to wall-clock `now` (ms). Paused time stands still but frames still count. */
  tick(now: number): void {
    const dt = this.last === undefined ? 0 : Math.min(Math.max((now - this.last) / 1000, 0), 0.25);
    this.last = now;
    if (dt > 0) this.fps = this.fps === 0 ? 1 / dt : this.fps + (1 / dt - this.fps) * 0.1;
    this.delta = this.paused ? 0 : dt;
    this.time += this.delta;
    this.frame++;
  }

  /** Jump to a time (seconds); negative or non-finite values are ignored. */
  seek(t: number): void {
    if (Number.isFinite(t) && t >= 0) this.time = t;
  }

  pause(): void {
    this.paused = true;
  }

  resume(): void {
    this.paused = false;
  }

  restart(): void {
    this.time = 0;
    this.frame = 0;
  }

  /** One frame forward while paused (1/60 s unless told otherwise). */
  step(dt = 1 / 60): void {
    this.paused = true;
    this.time += dt;
  }
}
