import { describe, expect, it } from 'vitest';
import { FramePacer, MAX_WAIT_MS } from '../src/app/frame-pacing';
import { FrameGpuClock } from '../src/gl/frame-clock';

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

/** A WebGL2 context with EXT_disjoint_timer_query_webgl2 whose query results arrive when told. */
function timerGl() {
  const available = new Set<object>();
  const made: object[] = [];
  const calls: string[] = [];
  const state = { disjoint: false };
  const ext = { TIME_ELAPSED_EXT: 1, GPU_DISJOINT_EXT: 2 };
  const gl = {
    QUERY_RESULT_AVAILABLE: 3,
    QUERY_RESULT: 4,
    getExtension: () => ext,
    isContextLost: () => false,
    createQuery: () => {
      const q = {};
      made.push(q);
      return q;
    },
    beginQuery: (_target: number, q: object) => {
      available.delete(q); // a query begun again has no result until the GPU is through it
      calls.push('begin');
    },
    endQuery: () => calls.push('end'),
    deleteQuery: () => calls.push('delete'),
    flush: () => calls.push('flush'),
    getParameter: (p: number) => {
      calls.push(`param ${p}`);
      const d = state.disjoint;
      state.disjoint = false; // reading GPU_DISJOINT_EXT clears it
      return d;
    },
    getQueryParameter: (q: object, p: number) => (p === 3 ? available.has(q) : 5e6),
    fenceSync: () => calls.push('fenceSync'),
  };
  /** The GPU finishes the i-th query's frame. */
  const finish = (i: number): void => void available.add(made[i] ?? {});
  return { gl: gl as unknown as ConstructorParameters<typeof FrameGpuClock>[0], finish, calls, made, state };
}

describe('FrameGpuClock as the frame fence', () => {
  it("a timed frame's query is its fence: signaled when its time has come back, which poll() still hands out", () => {
    const { gl, finish, calls } = timerGl();
    const clock = new FrameGpuClock(gl);
    clock.begin();
    clock.end(100);
    const fence = clock.frameFence();
    expect(fence).toBeDefined();
    expect(calls).toEqual(['begin', 'end', 'flush']); // flushed like createFence, no sync object
    expect(clock.frameFence(), 'one fence per ended frame').toBeUndefined();
    expect(fence?.signaled()).toBe(false);
    finish(0);
    expect(fence?.signaled()).toBe(true);
    expect(clock.poll()).toEqual([{ tag: 100, ms: 5 }]);
    expect(clock.poll()).toEqual([]);
  });
  it('drives the pacer: the next frame waits for the query, not for a sync object', () => {
    const { gl, finish, calls } = timerGl();
    const clock = new FrameGpuClock(gl);
    const pacer = new FramePacer(() => clock.frameFence() ?? { signaled: () => true, dispose: () => {} });
    clock.begin();
    clock.end(1);
    pacer.drawn(0);
    expect(pacer.ready(16)).toBe(false);
    finish(0);
    expect(pacer.ready(32)).toBe(true);
    expect(calls).not.toContain('fenceSync');
  });
  it('an untimed frame (no query begun) has no query fence: the caller makes a sync object', () => {
    const { gl } = timerGl();
    const clock = new FrameGpuClock(gl);
    clock.end(1);
    expect(clock.frameFence()).toBeUndefined();
  });
  it('reuses the queries it has read: one query object for frame after frame, none deleted; clear() drops them', () => {
    const { gl, finish, calls, made } = timerGl();
    const clock = new FrameGpuClock(gl);
    for (let f = 0; f < 3; f++) {
      clock.begin();
      clock.end(f);
      expect(clock.poll(), 'no result before the GPU is through the frame').toEqual([]);
      finish(0);
      expect(clock.poll()).toEqual([{ tag: f, ms: 5 }]);
    }
    expect(made).toHaveLength(1);
    expect(calls).not.toContain('delete');
    // a query still in flight is not handed out again
    clock.begin();
    clock.end(3);
    clock.begin();
    clock.end(4);
    expect(made, 'the second frame needs a query of its own').toHaveLength(2);
    // context lost or restored: the pool's queries belong to the old context
    finish(0);
    finish(1);
    expect(clock.poll()).toHaveLength(2);
    clock.clear();
    clock.begin();
    expect(made).toHaveLength(3);
  });
  it('reads the disjoint flag only once a result has come back, so a disjoint period during a frame drops that frame', () => {
    const { gl, finish, calls, state } = timerGl();
    const clock = new FrameGpuClock(gl);
    clock.begin();
    clock.end(7);
    state.disjoint = true; // the GPU's clock jumped while the frame was in flight
    expect(clock.poll()).toEqual([]);
    expect(calls.filter((c) => c.startsWith('param')), 'a frame still in flight costs no disjoint read').toEqual([]);
    finish(0);
    expect(clock.poll(), 'the frame timed across the jump is dropped').toEqual([]);
    clock.begin();
    clock.end(8);
    finish(0);
    expect(clock.poll()).toEqual([{ tag: 8, ms: 5 }]);
  });
  it('a disjoint period drops every frame in flight across it, also those whose results come later', () => {
    const { gl, finish, state } = timerGl();
    const clock = new FrameGpuClock(gl);
    clock.begin();
    clock.end(1);
    clock.begin();
    clock.end(2);
    state.disjoint = true;
    finish(0);
    expect(clock.poll()).toEqual([]);
    finish(1);
    expect(clock.poll(), 'the second frame was in flight during the jump too').toEqual([]);
    clock.begin(); // takes the query read last (made[1]) from the pool
    clock.end(3);
    finish(1);
    expect(clock.poll()).toEqual([{ tag: 3, ms: 5 }]);
  });
});
