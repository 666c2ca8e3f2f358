// A GPU runs fragments in 2x2 quads from the target's corner: implicit derivatives are differences
// within one, and the reference refines whole ones (app/reference.ts). A region drawn alone (a
// capture tile, a reference crop) has the image's quads only from even coordinates, so it is drawn
// over this grown region and cut back.

export interface Rect {
  x: number;
  y: number;
  width: number;
  height: number;
}

/** The region grown to even image coordinates at both ends (clamped to the image): whole 2x2 quads of the image. */
export function evenRect(full: { width: number; height: number }, r: Rect): Rect {
  const x = r.x & ~1;
  const y = r.y & ~1;
  const x1 = Math.min(full.width, (r.x + r.width + 1) & ~1);
  const y1 = Math.min(full.height, (r.y + r.height + 1) & ~1);
  return { x, y, width: x1 - x, height: y1 - y };
}

/** The pixels of `inner` out of RGBA pixels of `outer` (which holds it; bytes or levels), rows in the same order. */
export function cutRect<T extends Uint8Array | Float32Array>(px: T, outer: Rect, inner: Rect): T {
  const out = new (px.constructor as new (n: number) => T)(inner.width * inner.height * 4);
  for (let y = 0; y < inner.height; y++) {
    const from = ((inner.y - outer.y + y) * outer.width + (inner.x - outer.x)) * 4;
    out.set(px.subarray(from, from + inner.width * 4), y * inner.width * 4);
  }
  return out;
}
