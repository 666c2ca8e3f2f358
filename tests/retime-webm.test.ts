// retimeWebm on a real MediaRecorder file (tests/fixtures/media-recorder-30-frames.webm: headless
// Chromium, WebCodecs removed, 30 frames of the lab's 320x180 recording at 30 fps, stamped by the
// wall clock while SwiftShader rendered): the same packets come out, byte for byte, at exactly
// i/30 s; a frame count that does not match what was rendered is refused.
import { readFileSync } from 'node:fs';
import { BlobSource, EncodedPacketSink, Input, WEBM } from 'mediabunny';
import { describe, expect, it } from 'vitest';
import { retimeWebm } from '../src/capture/retime-webm';

const RAW = new Blob([readFileSync('tests/fixtures/media-recorder-30-frames.webm')], { type: 'video/webm' });

async function packets(blob: Blob): Promise<{ codec: string | null; width: number; height: number; list: { t: number; d: number; bytes: Uint8Array }[] }> {
  const input = new Input({ source: new BlobSource(blob), formats: [WEBM] });
  const track = await input.getPrimaryVideoTrack();
  if (!track) throw new Error('no video track');
  const list: { t: number; d: number; bytes: Uint8Array }[] = [];
  for await (const p of new EncodedPacketSink(track).packets()) list.push({ t: p.timestamp, d: p.duration, bytes: p.data });
  const out = { codec: await track.getCodec(), width: await track.getCodedWidth(), height: await track.getCodedHeight(), list };
  input.dispose();
  return out;
}

describe('retimeWebm', () => {
  it('gives the recorder’s 30 packets, unchanged, the times i/30', async () => {
    const raw = await packets(RAW);
    expect(raw.list.length).toBe(30);
    // the fixture really is wall-clock timed: its last frame is far from 29/30 s
    expect(Math.abs((raw.list[29]?.t ?? 0) - 29 / 30)).toBeGreaterThan(0.1);
    const fixed = await packets(await retimeWebm(RAW, 30, 30));
    expect([fixed.codec, fixed.width, fixed.height]).toEqual([raw.codec, 320, 180]);
    expect(fixed.list.length).toBe(30);
    for (const [i, p] of fixed.list.entries()) {
      expect(Math.abs(p.t - i / 30), `frame ${i} time`).toBeLessThanOrEqual(0.0005 + 1e-9);
      expect(Buffer.compare(Buffer.from(p.bytes), Buffer.from(raw.list[i]?.bytes ?? [])), `frame ${i} bytes`).toBe(0);
    }
  });

  it('refuses a recording whose frame count is not the one rendered, and a file that is no WebM', async () => {
    await expect(retimeWebm(RAW, 30, 31)).rejects.toThrow(/encoded 30 of the 31 frames rendered/);
    await expect(retimeWebm(RAW, 30, 29)).rejects.toThrow(/encoded 30 of the 29 frames/);
    await expect(retimeWebm(new Blob([new Uint8Array(64).fill(7)]), 30, 30)).rejects.toThrow();
  });
});
