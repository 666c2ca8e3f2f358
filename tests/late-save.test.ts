// The late-save guard re-reports a change the watcher's throttle dropped, and only then.
import { EventEmitter } from 'node:events';
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { RECHECK_MS, recheckLateSaves } from '../src/dev-server/late-save';

const root = mkdtempSync(join(tmpdir(), 'lab-late-save-'));
const shaders = join(root, 'shaders');
const file = join(shaders, 'a.glsl');
const outside = join(root, 'b.glsl');

/** A watcher double that records every "change" it carries (reported ones and re-reports). */
function watcher(): { w: EventEmitter; seen: string[] } {
  const w = new EventEmitter();
  const seen: string[] = [];
  w.on('change', (f: string) => seen.push(f));
  return { w, seen };
}

describe('recheckLateSaves', () => {
  let cancel = (): void => {};
  beforeEach(() => {
    vi.useFakeTimers();
    mkdirSync(shaders, { recursive: true });
    writeFileSync(file, 'v1');
    writeFileSync(outside, 'v1');
  });
  afterEach(() => {
    cancel();
    vi.useRealTimers();
  });

  it('re-reports a save that landed after the reported change (the dropped second write)', () => {
    const { w, seen } = watcher();
    cancel = recheckLateSaves(w, shaders);
    w.emit('change', file); // the watcher reports the first save…
    writeFileSync(file, 'v2'); // …and throttles away the event of the second
    vi.advanceTimersByTime(RECHECK_MS - 1);
    expect(seen).toEqual([file]);
    vi.advanceTimersByTime(1);
    expect(seen).toEqual([file, file]);
    vi.advanceTimersByTime(RECHECK_MS * 3); // the re-report finds the file settled: no more
    expect(seen).toEqual([file, file]);
  });

  it('stays quiet when the file did not move on, and ignores files outside shaders/', () => {
    const { w, seen } = watcher();
    cancel = recheckLateSaves(w, shaders);
    w.emit('change', file);
    w.emit('change', outside);
    writeFileSync(outside, 'v2');
    vi.advanceTimersByTime(RECHECK_MS * 4);
    expect(seen).toEqual([file, outside]);
  });

  it('a burst of saves ends on the last one, with one re-check per file at a time', () => {
    const { w, seen } = watcher();
    cancel = recheckLateSaves(w, shaders);
    w.emit('change', file);
    for (let i = 2; i <= 5; i++) {
      writeFileSync(file, `v${i}`);
      vi.advanceTimersByTime(10); // all inside the throttle window: none reported
    }
    vi.advanceTimersByTime(RECHECK_MS);
    expect(seen).toEqual([file, file]);
    vi.advanceTimersByTime(RECHECK_MS * 3);
    expect(seen).toEqual([file, file]);
  });

  it('a removed file is left to the watcher', () => {
    const { w, seen } = watcher();
    cancel = recheckLateSaves(w, shaders);
    w.emit('change', file);
    rmSync(file);
    vi.advanceTimersByTime(RECHECK_MS * 2);
    expect(seen).toEqual([file]);
  });
});
