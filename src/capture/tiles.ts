// Walking an image (or a crop of it) in tiles no larger than one draw can fill, top band first,
// and handing each band on as top-down RGBA rows: what a PNG writer or a video frame wants.
import type { Size } from '../app/url-state';
import type { FrameTime, Region, RegionRenderer } from './render-region';

/** Largest image side lab.screenshot takes: 16384 is the widest any browser can show. */
export const MAX_SHOT = 16384;
/**
 * Default tile: well inside every GPU's limit, a band of 8K x 2048 stays ~64 MB, and one draw stays
 * short enough that a slow GPU (or a CPU rasteriser) does not trip the browser's GPU watchdog.
 */
export const DEFAULT_TILE = 2048;

/** A crop in image pixels from the top-left corner, as people (and PNG files) count rows. */
export interface Crop {
  x: number;
  y: number;
  width: number;
  height: number;
}

export interface TileWalk {
  full: Size;
  crop: Crop;
  tile: number;
  time?: FrameTime;
  /** After each tile: tiles done so far and in all. May reject (cancel). */
  step?: (done: number, total: number) => Promise<void> | void;
}

/** Checks sizes and the crop; throws with a message that names the bad value. */
export function checkWalk(full: Size, crop: Crop | undefined, tile: number, limit: number): { crop: Crop; tile: number } {
  const int = (v: number, lo: number, hi: number, name: string): number => {
    if (!Number.isInteger(v) || v < lo || v > hi) throw new Error(`${name} must be a whole number from ${lo} to ${hi} (got ${String(v)})`);
    return v;
  };
  int(full.width, 1, MAX_SHOT, 'width');
  int(full.height, 1, MAX_SHOT, 'height');
  // 2 px below the GPU's limit: a tile from an odd row or column is drawn 1 px wider on each side
  // (RegionRenderer.render: whole 2x2 quads of the image)
  const t = int(tile, 16, limit - 2, `tile (this GPU draws at most ${limit} px, a tile with its 2x2-quad margin ${limit - 2})`);
  const c = crop ?? { x: 0, y: 0, width: full.width, height: full.height };
  int(c.x, 0, full.width - 1, 'crop.x');
  int(c.y, 0, full.height - 1, 'crop.y');
  int(c.width, 1, full.width - c.x, 'crop.width');
  int(c.height, 1, full.height - c.y, 'crop.height');
  return { crop: c, tile: t };
}

/** The tiles of a walk, top band first, left to right; regions in GL pixels (y from the bottom). */
export function tileRegions(full: Size, crop: Crop, tile: number): Region[][] {
  const bands: Region[][] = [];
  for (let ty = 0; ty < crop.height; ty += tile) {
    const h = Math.min(tile, crop.height - ty);
    const y = full.height - (crop.y + ty + h); // GL rows count from the bottom
    const band: Region[] = [];
    for (let tx = 0; tx < crop.width; tx += tile) band.push({ x: crop.x + tx, y, width: Math.min(tile, crop.width - tx), height: h });
    bands.push(band);
  }
  return bands;
}

/** Render the walk; `band` gets each band's rows top-down (crop.width x band height x RGBA). */
export async function walkTiles(renderer: RegionRenderer, w: TileWalk, band: (rgba: Uint8Array, rows: number) => void): Promise<void> {
  const bands = tileRegions(w.full, w.crop, w.tile);
  const total = bands.reduce((s, b) => s + b.length, 0);
  const stride = w.crop.width * 4;
  let done = 0;
  for (const tiles of bands) {
    const rows = tiles[0]?.height ?? 0;
    const out = new Uint8Array(stride * rows);
    for (const r of tiles) {
      const px = renderer.render(w.full, r, w.time);
      const left = (r.x - w.crop.x) * 4;
      const tw = r.width * 4;
      for (let k = 0; k < rows; k++) out.set(px.subarray((rows - 1 - k) * tw, (rows - k) * tw), k * stride + left);
      done++;
      await w.step?.(done, total);
    }
    band(out, rows);
  }
}
