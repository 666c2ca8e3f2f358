// The panel's "Save PNG & record" folder: screenshot size, record settings, the buttons, and the
// progress box while one runs. Captures run one at a time; cancel leaves nothing downloaded.
import type { App } from '../app/app';
import { MAX_RECORD_SIDE, type RecordFormat, hasWebCodecs, record } from '../capture/record';
import { screenshot } from '../capture/screenshot';
import { showProgress } from './capture-progress';
import type { Panel } from './panel';

/** Screenshot sizes offered by name; 'custom' uses the W and H fields. */
export const SHOT_SIZES: Readonly<Record<string, readonly [number, number] | undefined>> = {
  canvas: undefined,
  '1080p': [1920, 1080],
  '4K': [3840, 2160],
  '8K': [7680, 4320],
  custom: undefined,
};

export const ANIMATION_NOTE = 'Only the shader animates (iTime, as on Shadertoy): camera orbit and sliders stay as they are for the whole recording.';

/** Which encoder a WebM gets in this browser, said before recording (the progress box says it again). */
export const webmEncoderNote = (): string =>
  hasWebCodecs()
    ? 'WebM: encoded by WebCodecs (VP9, else VP8).'
    : 'WebM: this browser has no WebCodecs, so MediaRecorder encodes it, one frame at a time; the frames are then re-timed to exactly 1/fps.';

/** Download a Blob under a name; the object URL is freed once the browser has taken it. */
export function downloadBlob(name: string, blob: Blob): void {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  a.click();
  setTimeout(() => URL.revokeObjectURL(url), 60_000);
}

const stamp = (app: App): string => `${app.tech.slug}-t${app.clock.time.toFixed(2)}`;

export function addCaptureControls(panel: Panel, app: App, progressEl: HTMLElement, openPng: () => void): void {
  const f = panel.gui.addFolder('Save PNG & record');
  panel.keepLast(f); // after the technique's folders, also once a technique switch has rebuilt them
  const s = { size: 'canvas', width: 1920, height: 1080, fps: 30, seconds: 2, format: 'WebM video' };
  const FORMATS: Record<string, RecordFormat> = { 'WebM video': 'webm', 'PNG sequence (zip)': 'png-zip' };
  let running: AbortController | undefined;
  const size = (): readonly [number, number] => SHOT_SIZES[s.size] ?? (s.size === 'canvas' ? [app.canvas.width, app.canvas.height] : [Math.round(s.width), Math.round(s.height)]);

  const run = async (what: string, note: string, job: (signal: AbortSignal, p: ReturnType<typeof showProgress>) => Promise<[string, Blob]>): Promise<void> => {
    if (running) {
      app.warn('a capture is already running: cancel it first');
      return;
    }
    const ac = new AbortController();
    running = ac;
    const p = showProgress(progressEl, what, () => ac.abort(), note);
    try {
      const [name, blob] = await job(ac.signal, p);
      if (!ac.signal.aborted) downloadBlob(name, blob);
    } catch (e) {
      if ((e as Error).name !== 'AbortError') app.warn(`${what} failed: ${(e as Error).message}`);
    } finally {
      running = undefined;
      p.close();
    }
  };

  f.add(s, 'size', Object.keys(SHOT_SIZES)).name('size (PNG and video)');
  f.add(s, 'width', 16, 16384, 1).name('custom W');
  f.add(s, 'height', 16, 16384, 1).name('custom H');
  f.add(
    {
      save: () => {
        const [width, height] = size();
        void run(`save PNG ${width}×${height}`, '', async (signal, p) => [`${stamp(app)}-${width}x${height}.png`, await screenshot(app, { width, height, signal, onProgress: (d, n) => p.update(d, n) })]);
      },
    },
    'save',
  ).name('save PNG');
  f.add({ open: openPng }, 'open').name('open a saved PNG…');
  f.add(s, 'fps', [24, 25, 30, 50, 60]).name('fps');
  f.add(s, 'seconds', 0.5, 60, 0.5).name('seconds');
  f.add(s, 'format', Object.keys(FORMATS)).name('format');
  const rec = f.add(
    {
      record: () => {
        const [width, height] = size();
        if (width > MAX_RECORD_SIDE || height > MAX_RECORD_SIDE) {
          app.warn(`record: ${width}×${height} is larger than ${MAX_RECORD_SIDE} px on a side; pick a smaller size`);
          return;
        }
        const format = FORMATS[s.format] ?? 'webm';
        const ext = format === 'webm' ? 'webm' : 'zip';
        void run(`record ${width}×${height}, ${s.fps} fps, ${s.seconds} s`, ANIMATION_NOTE, async (signal, p) => [
          `${stamp(app)}-${width}x${height}-${s.fps}fps.${ext}`,
          await record(app, { fps: s.fps, seconds: s.seconds, width, height, format, signal, onProgress: (d, n, eta) => p.update(d, n, eta), onEncoder: (e) => p.say(`encoder: ${e}`) }),
        ]);
      },
    },
    'record',
  ).name('record');
  rec.domElement.title = ANIMATION_NOTE;
  const note = document.createElement('div');
  note.className = 'capture-note';
  note.textContent = `${ANIMATION_NOTE} ${webmEncoderNote()}`;
  f.$children.append(note);
  f.close();
}
