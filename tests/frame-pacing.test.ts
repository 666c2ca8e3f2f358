import { describe, expect, it } from 'vitest';
import { FramePacer, MAX_WAIT_MS } from '../src/app/frame-pacing';

function fences() {
  const made: { done: boolean; disposed: boolean }[] = [];
  const make = () => {
    const f = { done: false, disposed: false };
    made.push(f);
    return { signaled: () => f.done, dispose: () => void (f.disposed = true) };
  };
  return { made, make };
}

describe('FramePacer', () => {
  it('draws the first frame, then waits until the GPU is through the previous one', () => {
    const { made, make } = fences();
    const p = new FramePacer(make);
    expect(p.ready(0)).toBe(true);
    p.drawn(0);
    expect(p.ready(16)).toBe(false);
    expect(p.ready(32)).toBe(false);
    expect(p.skipped).toBe(2);
    made[0]!.done = true;
    expect(p.ready(48)).toBe(true);
    expect(made[0]!.disposed).toBe(true);
    p.drawn(48);
    expect(made).toHaveLength(2);
  });
  it('never waits longer than MAX_WAIT_MS for a fence that does not signal', () => {
    const { made, make } = fences();
    const p = new FramePacer(make);
    p.drawn(0);
    expect(p.ready(MAX_WAIT_MS)).toBe(false);
    expect(p.ready(MAX_WAIT_MS + 1)).toBe(true);
    expect(made[0]!.disposed).toBe(true);
  });
  it('forgets the frame in flight on clear (context lost or restored)', () => {
    const { made, make } = fences();
    const p = new FramePacer(make);
    p.drawn(0);
    p.clear();
    expect(made[0]!.disposed).toBe(true);
    expect(p.ready(1)).toBe(true);
  });
});
