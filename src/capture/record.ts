// lab.record / "record": offline rendering of fps x seconds frames, time advancing exactly 1/fps
// per frame however long a frame takes to draw (not a screen capture), into a zip of PNGs or a WebM
// video. WebM goes through WebCodecs (VP9 or VP8) and mediabunny's muxer; without WebCodecs a
// MediaRecorder on a 2D canvas is the fallback (media-recorder-sink.ts), re-timed afterwards.
import { Zip, ZipPassThrough } from 'fflate';
import type { App } from '../app/app';
import { drawableLimit } from '../gl/context';
import { encodePng } from './png';
import { RegionRenderer } from './render-region';
import { aborted, breathe, viewTexts } from './screenshot';
import { DEFAULT_TILE, checkWalk, walkTiles } from './tiles';
import { mediaRecorderSink } from './media-recorder-sink';
import type { Sink } from './sink';

export type RecordFormat = 'png-zip' | 'webm';

export interface RecordOptions {
  fps: number;
  seconds: number;
  /** Frame size (default: the canvas's drawing-buffer size, like a screenshot). */
  width?: number;
  height?: number;
  format: RecordFormat;
  /** WebM codec (default vp9; vp8 where the browser cannot encode VP9). */
  codec?: 'vp9' | 'vp8';
  /** Frames done, frames in all, estimated milliseconds left. */
  onProgress?: (done: number, total: number, etaMs: number) => void;
  signal?: AbortSignal;
  /** Told once which encoder makes the file (WebCodecs, or MediaRecorder where it is missing). */
  onEncoder?: (encoder: string) => void;
}

/** Most frames one recording makes: 10 minutes at 60 fps. */
export const MAX_FRAMES = 36_000;
/** Largest recorded frame side: WebCodecs' VP9 encoders commonly stop at 4K. */
export const MAX_RECORD_SIDE = 4096;

export function checkRecord(o: RecordOptions & { width: number; height: number }): number {
  const fps = Number(o.fps);
  const seconds = Number(o.seconds);
  if (!Number.isFinite(fps) || fps < 1 || fps > 240) throw new Error(`fps must be from 1 to 240 (got ${String(o.fps)})`);
  if (!Number.isFinite(seconds) || seconds <= 0) throw new Error(`seconds must be above 0 (got ${String(o.seconds)})`);
  const frames = Math.round(fps * seconds);
  if (frames < 1 || frames > MAX_FRAMES) throw new Error(`${frames} frames: a recording has 1 to ${MAX_FRAMES}`);
  for (const [k, v] of [['width', o.width], ['height', o.height]] as const) {
    if (!Number.isInteger(v) || v < 2 || v > MAX_RECORD_SIDE) throw new Error(`${k} must be a whole number from 2 to ${MAX_RECORD_SIDE} (got ${String(v)})`);
  }
  if (o.format !== 'png-zip' && o.format !== 'webm') throw new Error(`format must be "png-zip" or "webm" (got ${String(o.format)})`);
  return frames;
}

/** WebCodecs' video encoder is there (else WebM goes through MediaRecorder). */
export const hasWebCodecs = (): boolean => typeof VideoEncoder === 'function';

/** Frame i's file name in the zip. */
export const frameName = (i: number): string => `frame-${String(i).padStart(5, '0')}.png`;

function zipSink(width: number, height: number, texts: Record<string, string>): Sink {
  const parts: Uint8Array[] = [];
  let done: () => void = () => undefined;
  const ended = new Promise<void>((resolve) => (done = resolve));
  const zip = new Zip((err, data, final) => {
    if (!err) parts.push(data);
    if (final) done();
  });
  return {
    encoder: 'PNG frames in a zip',
    async add(rgba, i) {
      const f = new ZipPassThrough(frameName(i)); // PNG is compressed already: store it
      zip.add(f);
      f.push(encodePng(width, height, rgba, texts, 1), true);
    },
    async finish() {
      zip.end();
      await ended;
      return new Blob(parts as BlobPart[], { type: 'application/zip' });
    },
    async cancel() {
      zip.terminate();
    },
  };
}

async function webCodecsSink(width: number, height: number, fps: number, codec: 'vp9' | 'vp8' | undefined): Promise<Sink> {
  const mb = await import('mediabunny');
  const pick = codec ?? ((await mb.canEncodeVideo('vp9', { width, height })) ? 'vp9' : 'vp8');
  if (!(await mb.canEncodeVideo(pick, { width, height }))) throw new Error(`this browser cannot encode ${pick.toUpperCase()} at ${width}x${height}`);
  const target = new mb.BufferTarget();
  const output = new mb.Output({ format: new mb.WebMOutputFormat(), target });
  const source = new mb.VideoSampleSource({ codec: pick, bitrate: mb.QUALITY_HIGH, keyFrameInterval: 2 });
  output.addVideoTrack(source, { frameRate: fps });
  await output.start();
  return {
    encoder: `${pick.toUpperCase()} through WebCodecs, muxed by mediabunny`,
    async add(rgba, i) {
      const sample = new mb.VideoSample(rgba, { format: 'RGBA', codedWidth: width, codedHeight: height, timestamp: i / fps, duration: 1 / fps });
      try {
        await source.add(sample);
      } finally {
        sample.close();
      }
    },
    async finish() {
      source.close();
      await output.finalize();
      if (!target.buffer) throw new Error('the WebM muxer produced nothing');
      return new Blob([target.buffer], { type: 'video/webm' });
    },
    cancel: () => output.cancel(),
  };
}

export async function record(app: App, opts: RecordOptions): Promise<Blob> {
  const o = { ...opts, width: opts.width ?? app.canvas.width, height: opts.height ?? app.canvas.height };
  const frames = checkRecord(o);
  const { width, height, fps } = o;
  const limit = drawableLimit(app.drawer.gl);
  const full = { width, height };
  const { crop, tile } = checkWalk(full, undefined, Math.min(DEFAULT_TILE, limit - 2), limit);
  await app.ready;
  if (o.signal?.aborted) throw aborted();
  const sink =
    o.format === 'png-zip'
      ? zipSink(width, height, viewTexts(app))
      : hasWebCodecs()
        ? await webCodecsSink(width, height, fps, o.codec)
        : mediaRecorderSink(width, height, fps, frames);
  o.onEncoder?.(sink.encoder);
  const renderer = new RegionRenderer(app);
  const t0 = app.clock.time;
  const started = performance.now();
  try {
    for (let i = 0; i < frames; i++) {
      const rgba = new Uint8Array(width * height * 4);
      let row = 0;
      const time = { time: t0 + i / fps, delta: 1 / fps, frame: i, fps };
      await walkTiles(renderer, { full, crop, tile, time }, (band, rows) => {
        rgba.set(band, row * width * 4);
        row += rows;
      });
      await sink.add(rgba, i);
      const spent = performance.now() - started;
      o.onProgress?.(i + 1, frames, (spent / (i + 1)) * (frames - i - 1));
      await breathe(o.signal);
    }
    return await sink.finish();
  } catch (e) {
    await sink.cancel().catch(() => undefined);
    throw e;
  } finally {
    renderer.dispose();
  }
}
