// Browser-side edits of shader files, persisted per file in localStorage so no edit is lost across
// reloads or crashes. Each edit remembers the version it started from (`base`): for a shipped file
// the disk text at the time, for an imported technique's file the imported code. The effective
// sources the app compiles are the shipped files overlaid with the edits.
export interface Edit {
  text: string;
  base: string;
}

const PREFIX = 'texture-lab:edit:';

export class Edits {
  private readonly map = new Map<string, Edit>();

  /** `onStorageError` hears when the browser refused to store an edit (quota, privacy mode). */
  constructor(
    private readonly storage: Storage | undefined,
    private readonly onStorageError: (message: string) => void = () => undefined,
  ) {
    if (!storage) return;
    for (let i = 0; i < storage.length; i++) {
      const key = storage.key(i);
      if (!key?.startsWith(PREFIX)) continue;
      try {
        const e = JSON.parse(storage.getItem(key) ?? '') as Edit;
        if (typeof e.text === 'string' && typeof e.base === 'string') this.map.set(key.slice(PREFIX.length), e);
      } catch {
        // a damaged entry: ignore it rather than fail the page
      }
    }
  }

  get(path: string): Edit | undefined {
    return this.map.get(path);
  }

  paths(): string[] {
    return [...this.map.keys()];
  }

  /** Record an edit. `base` is kept from the first edit of the file unless given anew. */
  set(path: string, text: string, base?: string): void {
    const e = { text, base: base ?? this.map.get(path)?.base ?? '' };
    this.map.set(path, e);
    this.persist(path, e);
  }

  /** Drop the edit: the file shows its shipped (or imported) version again. */
  revert(path: string): void {
    this.map.delete(path);
    try {
      this.storage?.removeItem(PREFIX + path);
    } catch {
      // nothing stored then
    }
  }

  /** Shipped files overlaid with the edits. */
  overlay(shipped: ReadonlyMap<string, string>): Map<string, string> {
    const out = new Map(shipped);
    for (const [p, e] of this.map) out.set(p, e.text);
    return out;
  }

  /** Edited shipped files whose disk version changed since the edit began. */
  staleAgainst(shipped: ReadonlyMap<string, string>): string[] {
    return [...this.map].filter(([p, e]) => shipped.has(p) && shipped.get(p) !== e.base).map(([p]) => p);
  }

  private persist(path: string, e: Edit): void {
    try {
      this.storage?.setItem(PREFIX + path, JSON.stringify(e));
    } catch (err) {
      this.onStorageError(`could not keep your edit of ${path} in browser storage (${(err as Error).name}); it stays in this tab only`);
    }
  }
}
