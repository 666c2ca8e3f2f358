// The video sink where WebCodecs is missing: each rendered frame is painted on a 2D canvas whose
// captured stream a MediaRecorder encodes, one requested frame at a time; the result is then
// re-timed to exactly 1/fps per frame (retime-webm.ts), as WebCodecs' frames are.
import type { Sink } from './sink';
import { retimeWebm } from './retime-webm';

export const mediaRecorderMime = (): string => (MediaRecorder.isTypeSupported('video/webm;codecs=vp9') ? 'video/webm;codecs=vp9' : 'video/webm');

/** How long a frame stays on the captured canvas: the recorder takes it on a later frame of the page, never at once. */
const holdMs = (fps: number): number => Math.max(1000 / fps, 34);

export function mediaRecorderSink(width: number, height: number, fps: number, frames: number): Sink {
  const canvas = document.createElement('canvas');
  canvas.width = width;
  canvas.height = height;
  const ctx = canvas.getContext('2d');
  const stream = canvas.captureStream(0);
  const track = stream.getVideoTracks()[0] as CanvasCaptureMediaStreamTrack | undefined;
  if (!ctx || !track || typeof MediaRecorder !== 'function') throw new Error('this browser can neither encode video (WebCodecs) nor record a canvas (MediaRecorder)');
  const mimeType = mediaRecorderMime();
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
    async add(rgba) {
      ctx.putImageData(new ImageData(new Uint8ClampedArray(rgba), width, height), 0, 0);
      track.requestFrame();
      await new Promise((r) => setTimeout(r, holdMs(fps)));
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
