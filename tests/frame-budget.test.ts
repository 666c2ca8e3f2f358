import { describe, expect, it } from 'vitest';
import { FrameBudget, IDLE_MS, MIN_SCALE } from '../src/app/frame-budget';

describe('FrameBudget', () => {
  it('stays at full resolution without interaction, however slow the frames', () => {
    const b = new FrameBudget(33);
    expect(b.frameDone(400, 1000)).toBe(false);
    expect(b.scale).toBe(1);
  });

  it('lowers the scale while interacting and frames run over budget, in proportion to the pixel count', () => {
    const b = new FrameBudget(33);
    b.interact(1000);
    expect(b.frameDone(132, 1010)).toBe(true);
    // 4x over budget: half the width and height, a quarter of the pixels
    expect(b.scale).toBe(0.5);
    b.frameDone(1000, 1020);
    expect(b.scale).toBe(MIN_SCALE); // never below a quarter
  });

  it('creeps back up while frames are well under budget, and jumps to 1 once idle', () => {
    const b = new FrameBudget(33);
    b.interact(0);
    b.frameDone(132, 10);
    b.frameDone(10, 20);
    expect(b.scale).toBeCloseTo(0.63, 2);
    expect(b.interacting(IDLE_MS + 1)).toBe(false);
    expect(b.frameDone(10, IDLE_MS + 1)).toBe(true);
    expect(b.scale).toBe(1);
  });

  it('budget 0 turns it off; reset restores full resolution', () => {
    const off = new FrameBudget(0);
    off.interact(0);
    off.frameDone(500, 1);
    expect(off.scale).toBe(1);
    const b = new FrameBudget(33);
    b.interact(0);
    b.frameDone(500, 1);
    b.reset();
    expect(b.scale).toBe(1);
    expect(b.interacting(2)).toBe(false);
  });

  it('the first input of a burst starts at the scale the last frame time asks for', () => {
    const b = new FrameBudget(33);
    b.frameDone(528, 1000); // idle: full resolution, but 16x over budget
    expect(b.scale).toBe(1);
    b.interact(1100);
    expect(b.scale).toBe(0.25);
    b.frameDone(30, 1120);
    b.interact(1130); // within the burst: the scale follows the frames, not the old frame time
    expect(b.scale).toBe(0.25);
  });
});
