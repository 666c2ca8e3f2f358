// A capture region is drawn over whole 2x2 quads of the image (src/capture/render-region.ts): from
// even x and y, to even ends or the image's edge, then cut back to the region asked for.
import { describe, expect, it } from 'vitest';
import { cutRect, evenRect } from '../src/app/quad-align';

describe('capture regions on whole quads', () => {
  it('grows a region to even image coordinates, clamped to the image', () => {
    const full = { width: 161, height: 91 };
    expect(evenRect(full, { x: 0, y: 26, width: 64, height: 64 })).toEqual({ x: 0, y: 26, width: 64, height: 64 }); // already whole quads
    expect(evenRect(full, { x: 1, y: 27, width: 64, height: 64 })).toEqual({ x: 0, y: 26, width: 66, height: 65 }); // the top: the image's edge (91 rows)
    expect(evenRect(full, { x: 128, y: 0, width: 33, height: 27 })).toEqual({ x: 128, y: 0, width: 33, height: 28 }); // the odd last column stays its own quad
    expect(evenRect(full, { x: 160, y: 90, width: 1, height: 1 })).toEqual({ x: 160, y: 90, width: 1, height: 1 });
  });

  it('cuts the region back out of the grown one, rows bottom-up', () => {
    const outer = { x: 0, y: 0, width: 4, height: 3 };
    const px = new Uint8Array(4 * 3 * 4).map((_, i) => Math.floor(i / 4)); // each pixel holds its index
    const cut = cutRect(px, outer, { x: 1, y: 1, width: 2, height: 2 });
    expect([...cut].filter((_, i) => i % 4 === 0)).toEqual([5, 6, 9, 10]);
  });
});
