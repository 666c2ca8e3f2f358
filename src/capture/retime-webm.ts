// MediaRecorder stamps each frame with the wall clock at which it arrived, so a clip rendered
// slower than real time comes out slow and uneven. The frames themselves are right, one per
// rendered step, in order (VP8/VP9 from MediaRecorder has no reordered frames): this rewrites only
// their timestamps, frame i at exactly i/fps for 1/fps, by demuxing the WebM and muxing its packets
// again with mediabunny. No decoding or encoding happens, so it needs no WebCodecs.

/** The same frames at exactly i/fps each; throws unless there are `frames` of them. */
export async function retimeWebm(blob: Blob, fps: number, frames: number): Promise<Blob> {
  const mb = await import('mediabunny');
  const input = new mb.Input({ source: new mb.BlobSource(blob), formats: [mb.WEBM] });
  try {
    const track = await input.getPrimaryVideoTrack();
    const codec = await track?.getCodec();
    const decoderConfig = await track?.getDecoderConfig();
    if (!track || !codec || !decoderConfig) throw new Error('MediaRecorder made no readable VP8/VP9 video');
    const target = new mb.BufferTarget();
    const output = new mb.Output({ format: new mb.WebMOutputFormat(), target });
    const source = new mb.EncodedVideoPacketSource(codec);
    output.addVideoTrack(source, { frameRate: fps });
    await output.start();
    let i = 0;
    for await (const packet of new mb.EncodedPacketSink(track).packets()) {
      await source.add(packet.clone({ timestamp: i / fps, duration: 1 / fps }), i === 0 ? { decoderConfig } : undefined);
      i++;
    }
    // a dropped or doubled frame would shift every later one in time: refuse rather than save it
    if (i !== frames) {
      await output.cancel();
      throw new Error(`MediaRecorder encoded ${i} of the ${frames} frames rendered; the video was not saved`);
    }
    source.close();
    await output.finalize();
    if (!target.buffer) throw new Error('the WebM muxer produced nothing');
    return new Blob([target.buffer], { type: 'video/webm' });
  } finally {
    input.dispose();
  }
}
