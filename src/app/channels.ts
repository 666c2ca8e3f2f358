// The textures bound to iChannel0..3: shipped textures by name (public/textures/<name>.png),
// images the user loaded, and the mip-level debug stand-in for view=mip.
import type { GL } from '../gl/context';
import { type GpuTexture, createMipDebugTexture, decodeImage, deleteTexture, maxTextureSize, uploadImage } from '../gl/textures';
import { HistogramChannels } from './histogram-channels';
import { LinearLightChannels } from './linear-light-channels';

export const CHANNELS = 4;

export function textureUrl(name: string): string {
  return `${import.meta.env.BASE_URL}textures/${name}.png`;
}

export class Channels {
  private readonly named = new Map<string, GpuTexture>();
  private readonly loading = new Map<string, Promise<GpuTexture>>();
  private readonly mipDebug = new Map<string, GpuTexture>();
  /** An image the user loaded into a channel overrides the named texture there. */
  readonly userFiles: (GpuTexture | undefined)[] = [];
  /** The files themselves, to upload again after a context loss. */
  private readonly userBlobs: ({ blob: Blob; name: string } | undefined)[] = [];
  private readonly failed = new Set<string>();
  /** Increments whenever a channel's content can have changed (a load finished, a user file). */
  generation = 0;
  /** Data computed from a channel's image (histogram-preserving tiling's tables). */
  readonly histograms: HistogramChannels;
  /** The reference's linear-light copies of colour textures. */
  readonly linearLight: LinearLightChannels;

  /** `onFailure` gets a message for the page when a shipped texture fails to load or decode. */
  constructor(
    private readonly gl: GL,
    private readonly onFailure: (message: string) => void,
  ) {
    this.histograms = new HistogramChannels(gl, onFailure);
    this.linearLight = new LinearLightChannels(gl, onFailure);
  }

  /** The named texture if it is loaded; starts loading it otherwise. */
  namedTexture(name: string): GpuTexture | undefined {
    const hit = this.named.get(name);
    if (hit) return hit;
    if (!this.loading.has(name)) {
      const p = this.load(name);
      p.catch(() => undefined); // reported through onFailure; keep it from being "unhandled"
      this.loading.set(name, p);
    }
    return undefined;
  }

  /** Resolves once every texture asked for so far has loaded (or failed). */
  async settled(): Promise<void> {
    await Promise.allSettled([...this.loading.values()]);
  }

  pending(): boolean {
    return [...this.loading.keys()].some((n) => !this.named.has(n) && !this.failed.has(n));
  }

  private async load(name: string): Promise<GpuTexture> {
    const url = textureUrl(name);
    try {
      const res = await fetch(url);
      if (!res.ok) throw new Error(`HTTP ${res.status}`);
      const img = await decodeImage(await res.blob(), name);
      const tex = uploadImage(this.gl, img, url);
      img.close();
      this.named.set(name, tex);
      this.generation++;
      return tex;
    } catch (e) {
      this.failed.add(name);
      this.onFailure(`texture "${name}" failed to load from ${url}: ${(e as Error).message}`);
      throw e;
    }
  }

  /** Load a user's image into a channel; rejects with a clear message, leaving the channel as it was. */
  async loadFile(channel: number, file: Blob, name: string): Promise<GpuTexture> {
    const img = await decodeImage(file, name);
    // larger than the GPU takes: texImage2D would fail silently and the channel would turn black
    const max = maxTextureSize(this.gl);
    if (img.width > max || img.height > max) {
      img.close();
      throw new Error(`${name}: the image is ${img.width}×${img.height}; this GPU takes textures up to ${max}×${max}`);
    }
    const tex = uploadImage(this.gl, img, `file:${name}`);
    img.close();
    const old = this.userFiles[channel];
    if (old) this.deleteUserTexture(old);
    this.userFiles[channel] = tex;
    this.userBlobs[channel] = { blob: file, name };
    this.generation++;
    return tex;
  }

  /** A user image's texture and what was derived from it (histogram tables, the linear-light copy). */
  private deleteUserTexture(t: GpuTexture): void {
    this.histograms.forget(t);
    this.linearLight.forget(t);
    deleteTexture(this.gl, t);
  }

  /** The name of the image the user loaded into a channel (undefined: the named texture is bound). */
  userImage(channel: number): string | undefined {
    return this.userBlobs[channel]?.name;
  }

  clearFile(channel: number): void {
    const old = this.userFiles[channel];
    if (old) this.deleteUserTexture(old);
    this.userFiles[channel] = undefined;
    this.userBlobs[channel] = undefined;
    this.generation++;
  }

  /** The same channels on a new context (after a restore): shipped textures reload, user files re-upload. */
  recreate(gl: GL): Channels {
    const next = new Channels(gl, this.onFailure);
    next.generation = this.generation + 1;
    this.userBlobs.forEach((u, i) => {
      if (u) void next.loadFile(i, u.blob, u.name).catch((e: Error) => this.onFailure(e.message));
    });
    return next;
  }

  /** What channel `i` shows for the texture name its parameter holds. */
  resolve(channel: number, name: string | undefined): GpuTexture | undefined {
    return this.userFiles[channel] ?? (name ? this.namedTexture(name) : undefined);
  }

  /** A mip-debug texture with the same size (so the same mip choices) as `like`. */
  mipStandIn(like: GpuTexture): GpuTexture {
    const key = `${like.width}x${like.height}`;
    let t = this.mipDebug.get(key);
    if (!t) {
      t = createMipDebugTexture(this.gl, like.width, like.height);
      this.mipDebug.set(key, t);
    }
    return t;
  }
}
