// A run's draw call: Shadertoy's uniforms from the clock, the mouse and the canvas size, one
// uniform per parameter, and the channel textures with the sampler the parameters choose.
import type { ChannelBinding, DrawCall } from '../gl/draw';
import type { GpuTexture } from '../gl/textures';
import { isUniform, uniformName, uniformValue } from '../params';
import { CHANNELS, type Channels } from './channels';
import type { Clock } from './clock';
import type { ProgramRun } from './program-run';

/** What a draw call is made from besides the run itself. */
export interface DrawInputs {
  width: number;
  height: number;
  clock: Pick<Clock, 'time' | 'delta' | 'fps' | 'frame'>;
  mouse: readonly [number, number, number, number];
  date: Date;
  channels: Pick<Channels, 'resolve' | 'mipStandIn' | 'histograms' | 'linearLight'>;
  /** The sampler object for a filter name and anisotropy (gl/textures.ts SamplerCache). */
  sampler(filter: string, aniso: number): WebGLSampler;
}

export function drawCallFor(run: ProgramRun, inputs: DrawInputs, overrides: Record<string, unknown> = {}): DrawCall {
  const { tech, params } = run;
  const { clock, width, height } = inputs;
  const uniforms: Record<string, unknown> = {
    iResolution: [width, height, 1],
    iTime: clock.time,
    iTimeDelta: clock.delta,
    iFrameRate: clock.fps,
    iFrame: clock.frame,
    iMouse: inputs.mouse,
    iDate: dateUniform(inputs.date),
    iSampleRate: 44100,
    iChannelTime: [clock.time, clock.time, clock.time, clock.time],
    u_probe: 0,
    u_tileOffset: [0, 0], // a program keeps uniform values: a screenshot tile's offset must not stay
    u_footprint: 1,
  };
  // reflight=linear, in a reference or brute-force pass (its uniforms carry u_refN; a technique's own
  // program drawn with the reference's parameters, as under the strips, reads the texture as stored):
  // rays averaged and the material filtered in linear light (src/linear-light.ts, MAIN_REFERENCE)
  const linear = params.reflight === 'linear' && overrides.u_refN !== undefined;
  uniforms.u_refLinear = linear;
  for (const p of tech.params) {
    if (isUniform(p)) uniforms[uniformName(p)] = uniformValue(p, params[p.name] ?? p.default);
  }
  const res: number[] = [];
  const channels: (ChannelBinding | undefined)[] = [];
  const sampler = inputs.sampler(String(params.filter ?? 'mipmap'), Number(params.aniso ?? 1));
  const derived = tech.derivedChannels;
  for (let i = 0; i < CHANNELS; i++) {
    let tex: GpuTexture | undefined = inputs.channels.resolve(i, params[`ch${i}`] as string | undefined);
    let s = sampler;
    if (derived && (i === derived.gauss || i === derived.table)) {
      // computed from iChannel0's image (histogram-preserving blending): its Gaussianised copy and
      // the inverse lookup table, with the table's own sampler
      const src = inputs.channels.resolve(0, params.ch0 as string | undefined);
      const h = src ? inputs.channels.histograms.of(src) : undefined;
      tex = i === derived.gauss ? h?.gauss : h?.lut;
      if (i === derived.table) s = inputs.channels.histograms.tableSampler();
    }
    res.push(tex?.width ?? 0, tex?.height ?? 0, 1);
    // the mip view shows the level chosen for the material (iChannel0, or its Gaussianised copy);
    // data channels such as the virtual pattern's index texture keep their real content
    if (tex && (i === 0 || i === derived?.gauss) && params.view === 'mip') tex = inputs.channels.mipStandIn(tex);
    // a ground truth in linear light filters the material (iChannel0, display-encoded colour) so
    else if (tex && i === 0 && linear) tex = inputs.channels.linearLight.of(tex);
    channels.push(tex ? { texture: tex.texture, sampler: s } : undefined);
  }
  uniforms.iChannelResolution = res;
  return { info: run.info, uniforms: { ...uniforms, ...overrides }, channels, width, height };
}

/** Shadertoy's iDate: (year, month 0-11, day 1-31, seconds since midnight). */
export function dateUniform(d: Date): [number, number, number, number] {
  const secs = d.getHours() * 3600 + d.getMinutes() * 60 + d.getSeconds() + d.getMilliseconds() / 1000;
  return [d.getFullYear(), d.getMonth(), d.getDate(), secs];
}
