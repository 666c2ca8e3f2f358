// The sources the app compiles: shipped files (hot-reloaded from disk) overlaid with the user's
// browser edits, plus the imported techniques. No edit is ever dropped silently: when a file
// changes on disk while it has an edit, the edit stays and the file is listed as `stale` so the
// page can offer the disk version.
import type { ImportedShader } from '../shadertoy/import';
import { shippedSources } from '../shaders/sources';
import { type Technique, addUserTechnique, allTechniques, removeUserTechnique } from '../techniques';
import { Edits } from './edits';
import { type UserTechniqueRecord, loadRecords, recordFor, saveRecords, slugFor, userFile, userTechnique } from './user-techniques';

export class Workspace {
  shipped: ReadonlyMap<string, string> = shippedSources;
  readonly edits: Edits;
  private records: UserTechniqueRecord[];
  private cached: Map<string, string> | undefined;
  /**
   * Edited files held back after they hung the GPU (safe mode): the editor still shows them, the
   * programs are built from the shipped version until the user edits or retries them.
   */
  private readonly suspended = new Set<string>();

  constructor(
    private readonly storage: Storage | undefined,
    warn: (message: string) => void,
  ) {
    this.edits = new Edits(storage, warn);
    this.records = loadRecords(storage);
    for (const r of this.records) addUserTechnique(userTechnique(r));
  }

  sources(): ReadonlyMap<string, string> {
    if (!this.cached) {
      const out = this.edits.overlay(this.shipped);
      for (const p of this.suspended) {
        const disk = this.shipped.get(p);
        if (disk === undefined) out.delete(p);
        else out.set(p, disk);
      }
      this.cached = out;
    }
    return this.cached;
  }

  /** What the editor shows for a file: the browser edit (even a suspended one), else the shipped file. */
  textFor(path: string): string | undefined {
    return this.edits.get(path)?.text ?? this.shipped.get(path);
  }

  suspend(paths: readonly string[]): void {
    for (const p of paths) this.suspended.add(p);
    this.cached = undefined;
  }

  unsuspend(paths: readonly string[] = [...this.suspended]): void {
    for (const p of paths) this.suspended.delete(p);
    this.cached = undefined;
  }

  suspendedPaths(): string[] {
    return [...this.suspended];
  }

  /** Files of this program that are not the shipped version (browser edits, imported code). */
  untrusted(files: readonly string[]): string[] {
    // a held-back file is built from its shipped version: not untrusted
    return files.filter((f) => !this.suspended.has(f) && (f.startsWith('user/') || this.modified(f)));
  }

  /** Edited shipped files whose disk version changed since the edit began. */
  stale(): string[] {
    return this.edits.staleAgainst(this.shipped);
  }

  /** New shipped sources from the dev server. An edit the disk now equals (saved) is dropped. */
  setShipped(next: ReadonlyMap<string, string>): void {
    this.shipped = next;
    for (const p of this.edits.paths()) if (next.get(p) === this.edits.get(p)?.text) this.edits.revert(p);
    this.cached = undefined;
  }

  edit(path: string, text: string): void {
    this.suspended.delete(path); // editing a held-back file is the user retrying it
    const existing = this.edits.get(path);
    this.edits.set(path, text, existing ? existing.base : (this.shipped.get(path) ?? ''));
    this.cached = undefined;
  }

  /** Back to the shipped file (or, for an imported technique, to the imported code). */
  revert(path: string): void {
    const e = this.edits.get(path);
    if (path.startsWith('user/') && e) this.edits.set(path, e.base, e.base);
    else this.edits.revert(path);
    this.cached = undefined;
  }

  /** Keep the browser edit but treat the current disk version as its base (no longer stale). */
  keepMine(path: string): void {
    const e = this.edits.get(path);
    if (e) this.edits.set(path, e.text, this.shipped.get(path) ?? e.base);
    this.cached = undefined;
  }

  modified(path: string): boolean {
    const e = this.edits.get(path);
    if (!e) return false;
    return path.startsWith('user/') ? e.text !== e.base : e.text !== this.shipped.get(path);
  }

  /** Register an imported shader as a technique (files, record, registry entry). */
  addImported(shader: ImportedShader): Technique {
    const slug = slugFor(shader.name, allTechniques().map((t) => t.slug));
    const rec = recordFor(shader, slug);
    this.edits.set(userFile(slug, 'image'), shader.image, shader.image);
    if (shader.common !== undefined) this.edits.set(userFile(slug, 'common'), shader.common, shader.common);
    this.records = [...this.records, rec];
    saveRecords(this.storage, this.records);
    const t = userTechnique(rec);
    addUserTechnique(t);
    this.cached = undefined;
    return t;
  }

  /** Keep an imported technique that arrived with a share link. */
  adopt(rec: UserTechniqueRecord): void {
    this.records = [...this.records.filter((r) => r.slug !== rec.slug), rec];
    saveRecords(this.storage, this.records);
    addUserTechnique(userTechnique(rec));
  }

  removeImported(slug: string): void {
    this.records = this.records.filter((r) => r.slug !== slug);
    saveRecords(this.storage, this.records);
    removeUserTechnique(slug);
    this.edits.revert(userFile(slug, 'image'));
    this.edits.revert(userFile(slug, 'common'));
    this.cached = undefined;
  }

  /** Records of imported techniques, for share links. */
  record(slug: string): UserTechniqueRecord | undefined {
    return this.records.find((r) => r.slug === slug);
  }
}
