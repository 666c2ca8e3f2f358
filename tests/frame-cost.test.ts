// FrameCost: the cost per pixel learnt from submissions, and the strips a frame is cut into.
import { describe, expect, it } from 'vitest';
import { FrameCost, MAX_STRIPS } from '../src/app/frame-cost';

describe('FrameCost', () => {
  it('scales a measured GPU time to any size and cuts a slow frame into strips of about one budget', () => {
    const c = new FrameCost();
    expect(c.strips(1000, 600, 33)).toBe(1); // nothing known yet: drawn whole, then measured
    c.gpu(400, 1000 * 600); // a whole frame took 400 ms
    expect(c.frameMs(500, 300)).toBeCloseTo(100);
    expect(c.strips(1000, 600, 33)).toBe(13);
    expect(c.strips(250, 150, 33)).toBe(1); // 25 ms at a quarter of the size: whole
    expect(c.strips(500, 300, 33)).toBe(4); // 100 ms
    expect(c.strips(1000, 600, 0)).toBe(1); // budget off
    c.gpu(60, 1000 * 10); // a strip of ten rows took 60 ms: the frame now costs 3.6 s
    expect(c.strips(1000, 600, 33)).toBe(110);
    expect(c.strips(1000, 20000, 1)).toBe(MAX_STRIPS);
    expect(c.strips(1000, 40, 1)).toBe(40); // never less than a row each
  });

  it('from wall time: a strip may lower the estimate, only a whole frame raises it (the interval has a floor)', () => {
    const c = new FrameCost();
    c.interval(400, 1000 * 600, false);
    expect(c.frameMs(1000, 600)).toBeCloseTo(400);
    // 13 strips of 46 rows: each waits at least a display frame and the page's compositing (50 ms
    // here), which as a cost would make the frame 650 ms, then more strips, then more
    c.interval(50, 1000 * 46, true);
    expect(c.frameMs(1000, 600)).toBeCloseTo(400);
    c.interval(20, 1000 * 46, true); // a strip faster than the estimate: the program got cheaper
    expect(c.frameMs(1000, 600)).toBeCloseTo(20 * 600 / 46);
    c.interval(900, 1000 * 600, false); // a whole frame: taken as it is
    expect(c.frameMs(1000, 600)).toBeCloseTo(900);
    c.interval(0, 1000, false);
    c.interval(10, 0, false);
    expect(c.frameMs(1000, 600)).toBeCloseTo(900); // nothing learnt from nothing
  });
});
