// The video sink where WebCodecs is missing: each rendered frame is painted on a 2D canvas whose
// captured stream a MediaRecorder encodes, one requested frame at a time, each muxed before the
// next is painted; the result is then re-timed to exactly 1/fps per frame (retime-webm.ts), as
// WebCodecs' frames are.
import type { Sink } from './sink';
import { retimeWebm } from './retime-webm';

const mimeFor = (): string => (MediaRecorder.isTypeSupported('video/webm;codecs=vp9') ? 'video/webm;codecs=vp9' : 'video/webm');

/** Longest wait for the recorder to take one frame before the recording is given up. */
const TAKE_MS = 10_000;
const sleep = (ms: number): Promise<void> => new Promise((r) => setTimeout(r, ms));

/** Asks the recorder for what it has muxed since the last ask: its size in bytes. */
const muxedSince = (rec: MediaRecorder): Promise<number> =>
  new Promise((resolve) => {
    rec.addEventListener('dataavailable', (e) => resolve(e.data.size), { once: true });
    rec.requestData();
  });

export function mediaRecorderSink(width: number, height: number, fps: number, frames: number): Sink {
  const canvas = document.createElement('canvas');
  canvas.width = width;
  canvas.height = height;
  const ctx = canvas.getContext('2d');
  const stream = canvas.captureStream(0);
  const track = stream.getVideoTracks()[0] as CanvasCaptureMediaStreamTrack | undefined;
  if (!ctx || !track || typeof MediaRecorder !== 'function') throw new Error('this browser can neither encode video (WebCodecs) nor record a canvas (MediaRecorder)');
  const mimeType = mimeFor();
  const rec = new MediaRecorder(stream, { mimeType });
  const chunks: Blob[] = [];
  rec.ondataavailable = (e) => chunks.push(e.data);
  rec.start();
  const stopped = (): Promise<void> =>
    new Promise((resolve) => {
      if (rec.state === 'inactive') return resolve();
      rec.onstop = () => resolve();
      rec.stop();
    });
  return {
    encoder: `${mimeType.includes('vp9') ? 'VP9' : 'WebM'} through MediaRecorder (this browser has no WebCodecs), frames re-timed to 1/${fps} s`,
    async add(rgba, i) {
      ctx.putImageData(new ImageData(new Uint8ClampedArray(rgba), width, height), 0, 0);
      track.requestFrame();
      // The next frame is painted only once this one is encoded and muxed: a recorder with frames
      // still in flight drops new ones when the machine is busy, and the canvas must not change
      // before it was captured.
      const until = performance.now() + TAKE_MS;
      while ((await muxedSince(rec)) === 0) {
        if (performance.now() > until) throw new Error(`MediaRecorder took no frame ${i} in ${TAKE_MS / 1000} s`);
        await sleep(10);
      }
    },
    async finish() {
      await stopped();
      track.stop();
      return retimeWebm(new Blob(chunks, { type: 'video/webm' }), fps, frames);
    },
    async cancel() {
      await stopped();
      track.stop();
      chunks.length = 0;
    },
  };
}
