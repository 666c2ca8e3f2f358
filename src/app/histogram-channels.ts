// The derived channels of histogram-preserving tiling: for the image in iChannel0, its Gaussianised
// texture and inverse table, computed once per image (src/tiling/histogram.ts) and cached by the
// source texture, so a newly loaded image (a new texture) gets new tables and an old one keeps its own.
import type { GL } from '../gl/context';
import { type HistogramTextures, deleteHistogram, tableSampler, uploadHistogram } from '../gl/histogram-textures';
import { type GpuTexture, readTexture } from '../gl/textures';
import { buildHistogramTables } from '../tiling/histogram';
import { DerivedCache } from './derived-cache';

/** Tables kept at once (shipped textures and recent user images); the oldest go first. */
const KEEP = 6;

export class HistogramChannels {
  private readonly cache: DerivedCache<HistogramTextures>;
  /** Tables built so far (each build is one image's precomputation). */
  builds = 0;
  /** Milliseconds of the last build (read-back, tables, upload). */
  lastBuildMs = 0;
  private sampler: WebGLSampler | undefined;

  constructor(
    private readonly gl: GL,
    private readonly onFailure: (message: string) => void,
  ) {
    this.cache = new DerivedCache(KEEP, (h) => deleteHistogram(gl, h));
  }

  /** The tables of `source`, built on first use; undefined (with a message) if they cannot be built. */
  of(source: GpuTexture): HistogramTextures | undefined {
    return this.cache.of(
      source.texture,
      () => {
        const t0 = performance.now();
        const tables = buildHistogramTables(readTexture(this.gl, source), source.width, source.height);
        const tex = uploadHistogram(this.gl, tables, source.origin);
        this.lastBuildMs = performance.now() - t0;
        this.builds++;
        return tex;
      },
      (e) => this.onFailure(`histogram tables of ${source.origin}: ${e.message}`),
    );
  }

  /** Delete the tables of a texture that is going away. */
  forget(source: GpuTexture): void {
    this.cache.drop(source.texture);
  }

  tableSampler(): WebGLSampler {
    this.sampler ??= tableSampler(this.gl);
    return this.sampler;
  }
}
