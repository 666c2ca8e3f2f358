// The reference's copies of colour textures in linear light (src/linear-light.ts, for
// reflight=linear), made once per source texture on first use and cached by it.
import type { GL } from '../gl/context';
import { type GpuTexture, deleteTexture, readTexture, uploadFloatMips } from '../gl/textures';
import { linearLightMips } from '../linear-light';
import { DerivedCache } from './derived-cache';

/** Copies kept at once; the oldest go first. */
const KEEP = 6;

export class LinearLightChannels {
  private readonly cache: DerivedCache<GpuTexture>;

  constructor(
    private readonly gl: GL,
    private readonly onFailure: (message: string) => void,
  ) {
    this.cache = new DerivedCache(KEEP, (t) => deleteTexture(gl, t));
  }

  /** Delete the copy of a texture that is going away. */
  forget(source: GpuTexture): void {
    this.cache.drop(source.texture);
  }

  /** The linear-light copy of `source`; the source itself (with a message, once) if it cannot be made. */
  of(source: GpuTexture): GpuTexture {
    return (
      this.cache.of(
        source.texture,
        () => uploadFloatMips(this.gl, linearLightMips(readTexture(this.gl, source), source.width, source.height), `linear-light:${source.origin}`),
        (e) => this.onFailure(`the reference's linear-light copy of ${source.origin}: ${e.message}`),
      ) ?? source
    );
  }
}
