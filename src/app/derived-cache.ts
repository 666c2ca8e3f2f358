// Textures computed from a channel's texture (histogram tables, the reference's linear-light copy),
// cached by the source texture and made once each: a newly loaded image (a new texture) gets its
// own, the least recently used go first past `keep`, and a source that failed is not tried again.
export class DerivedCache<T> {
  private readonly cache = new Map<WebGLTexture, T>();
  private readonly failed = new WeakSet<WebGLTexture>();

  constructor(
    private readonly keep: number,
    private readonly dispose: (t: T) => void,
  ) {}

  /** Dispose of what was derived from `source` (deleted: a user image replaced or cleared). */
  drop(source: WebGLTexture): void {
    const t = this.cache.get(source);
    if (t !== undefined) this.dispose(t);
    this.cache.delete(source);
  }

  /** What `make` derives from `source` (cached); undefined once it has thrown (`onError` got the error). */
  of(source: WebGLTexture, make: () => T, onError: (e: Error) => void): T | undefined {
    const hit = this.cache.get(source);
    if (hit) {
      // most recently used last, so the oldest is evicted first
      this.cache.delete(source);
      this.cache.set(source, hit);
      return hit;
    }
    if (this.failed.has(source)) return undefined;
    try {
      const t = make();
      this.cache.set(source, t);
      while (this.cache.size > this.keep) {
        const [oldest, old] = this.cache.entries().next().value as [WebGLTexture, T];
        this.dispose(old);
        this.cache.delete(oldest);
      }
      return t;
    } catch (e) {
      this.failed.add(source);
      onError(e as Error);
      return undefined;
    }
  }
}
