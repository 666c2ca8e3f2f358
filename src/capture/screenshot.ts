// lab.screenshot / "save PNG": the current view rendered offscreen at any size, in tiles where it
// is larger than one draw (or than the tile asked for), as a PNG that carries the view's share link
// in a tEXt chunk, so dropping the file on the lab reopens the view.
import type { App } from '../app/app';
import { shareLink } from '../app/share-link';
import { drawableLimit } from '../gl/context';
import { PngWriter } from './png';
import { RegionRenderer } from './render-region';
import { type Crop, DEFAULT_TILE, checkWalk, walkTiles } from './tiles';
import { VIEW_KEY } from './view-link';

export interface ShotOptions {
  /** The image's size (default: the canvas's drawing buffer). */
  width?: number;
  height?: number;
  /** Tile side in pixels (default: 2048, or the GPU's limit if lower). */
  tile?: number;
  /** Only this part of the width x height image, from its top-left corner. */
  crop?: Crop;
  /** Tiles done and in all, after each tile. */
  onProgress?: (done: number, total: number) => void;
  signal?: AbortSignal;
}

/** The texts a saved PNG carries: the view link (when the edits fit a link) and the program. */
export function viewTexts(app: App): Record<string, string> {
  const texts: Record<string, string> = { Software: 'Texture Mapping Lab' };
  const link = shareLink(app);
  if (link.ok) texts[VIEW_KEY] = link.url;
  else app.warn(`the PNG carries no view link: ${link.message}`);
  return texts;
}

export const aborted = (): DOMException => new DOMException('cancelled', 'AbortError');

/** Yield to the page between tiles: the canvas keeps drawing and a cancel can arrive. */
export const breathe = (signal?: AbortSignal): Promise<void> =>
  new Promise((resolve, reject) => {
    setTimeout(() => (signal?.aborted ? reject(aborted()) : resolve()), 0);
  });

export async function screenshot(app: App, o: ShotOptions = {}): Promise<Blob> {
  const full = { width: Number(o.width ?? app.canvas.width), height: Number(o.height ?? app.canvas.height) };
  const limit = drawableLimit(app.drawer.gl);
  const { crop, tile } = checkWalk(full, o.crop, o.tile ?? Math.min(DEFAULT_TILE, limit - 2), limit);
  await app.ready;
  const png = new PngWriter(crop.width, crop.height, viewTexts(app));
  const renderer = new RegionRenderer(app);
  // every tile sees the moment the shot was asked for, even while time runs
  const c = app.clock;
  const time = { time: c.time, delta: c.delta, frame: c.frame, fps: c.fps };
  try {
    await walkTiles(renderer, { full, crop, tile, time, step: async (d, n) => (o.onProgress?.(d, n), breathe(o.signal)) }, (rgba) => png.push(rgba));
  } finally {
    renderer.dispose();
  }
  return new Blob(png.finish() as BlobPart[], { type: 'image/png' });
}
