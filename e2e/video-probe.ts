// What a recorded WebM holds, read by Debian's ffmpeg tools (.ci/run installs them): the stream's
// codec and size, every frame's presentation time (ffprobe), and its frames decoded to grey.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

export interface WebmProbe {
  codec: string;
  width: number;
  height: number;
  /** Frames ffprobe decoded (-count_frames). */
  frames: number;
  /** Presentation time of each frame in seconds. */
  pts: number[];
  /** Every frame as 8-bit grey, width x height, top row first. */
  grey: Uint8Array[];
}

export function probeWebm(base64: string): WebmProbe {
  const dir = mkdtempSync(join(tmpdir(), 'lab-webm-'));
  try {
    const file = join(dir, 'clip.webm');
    writeFileSync(file, Buffer.from(base64, 'base64'));
    const info = JSON.parse(execFileSync('ffprobe', ['-v', 'error', '-count_frames', '-select_streams', 'v:0', '-show_entries', 'stream=codec_name,width,height,nb_read_frames', '-of', 'json', file], { encoding: 'utf8' })) as {
      streams: { codec_name: string; width: number; height: number; nb_read_frames: string }[];
    };
    const s = info.streams[0];
    if (!s) throw new Error('no video stream');
    const times = JSON.parse(execFileSync('ffprobe', ['-v', 'error', '-select_streams', 'v:0', '-show_entries', 'frame=pts_time', '-of', 'json', file], { encoding: 'utf8' })) as { frames: { pts_time: string }[] };
    const raw = execFileSync('ffmpeg', ['-v', 'error', '-i', file, '-f', 'rawvideo', '-pix_fmt', 'gray', '-'], { maxBuffer: 1 << 28 });
    const n = s.width * s.height;
    const grey = Array.from({ length: Math.floor(raw.length / n) }, (_, i) => new Uint8Array(raw.subarray(i * n, (i + 1) * n)));
    return { codec: s.codec_name, width: s.width, height: s.height, frames: Number(s.nb_read_frames), pts: times.frames.map((f) => Number(f.pts_time)), grey };
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}
