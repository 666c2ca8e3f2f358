// Code that hangs the GPU must not hang the page again. Before a program built from untrusted code
// (browser edits, imported shaders) first runs, its files are written down as a "trial"; once a
// fence after its first frame signals, the GPU got through it and the trial is cleared. If the
// context is lost while a trial is open (the browser reset a hung GPU), or the page is reloaded
// with a trial still open (the tab died), those files are held back: the page opens in safe mode,
// runs the shipped version and shows the code in the editor with a note.
import { resolveIncludes } from '../shaders/includes';
import type { App } from './app';

const TRIAL = 'texture-lab:trial';
const HELD = 'texture-lab:held-back';

interface Trial {
  paths: string[];
  sync: WebGLSync | null;
}

export class SafeMode {
  private trial: Trial | undefined;
  private lastVersion = -1;

  constructor(
    private readonly app: App,
    private readonly storage: Storage | undefined,
  ) {}

  /** On load: hold back what an earlier page left in trial or held back. Returns those paths. */
  recover(): string[] {
    const paths = [...new Set([...this.read(TRIAL), ...this.read(HELD)])].filter((p) => this.app.workspace.edits.get(p) !== undefined);
    this.remove(TRIAL);
    if (paths.length > 0) this.holdBack(paths);
    return paths;
  }

  /** Every animation frame, drawn or not: close the trial once the GPU is past its first frame. */
  poll(): void {
    const gl = this.app.drawer.gl;
    if (this.trial?.sync && !gl.isContextLost()) {
      const status = gl.getSyncParameter(this.trial.sync, gl.SYNC_STATUS);
      if (status === gl.SIGNALED) {
        // the GPU got through a frame of it: trusted from now on, also after a reload
        const done = this.trial.paths;
        gl.deleteSync(this.trial.sync);
        this.trial = undefined;
        this.remove(TRIAL);
        this.write(HELD, this.read(HELD).filter((p) => !done.includes(p)));
      }
    }
  }

  /**
   * Before a frame is drawn: a new program made of untrusted code opens a trial, written down
   * BEFORE its first draw, so a hang that takes the whole tab down still leaves the record.
   */
  beforeDraw(): void {
    const app = this.app;
    const v = app.programs.version;
    if (v === this.lastVersion) return;
    this.lastVersion = v;
    const t = app.tech;
    const files = resolveIncludes(t.file, (p) => app.workspace.sources().get(p), 1, t.common ? [t.common] : []).files;
    const paths = app.workspace.untrusted(files);
    if (this.trial?.sync) app.drawer.gl.deleteSync(this.trial.sync);
    this.trial = paths.length > 0 ? { paths, sync: null } : undefined;
    if (this.trial) this.write(TRIAL, paths);
  }

  /** After the draw: a fence behind the trial's first frame (poll() watches it). */
  afterDraw(): void {
    const gl = this.app.drawer.gl;
    if (!this.trial || this.trial.sync) return;
    this.trial.sync = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
    gl.flush();
  }

  /** The context was lost: if untrusted code was in flight, it is the suspect. */
  onContextLost(): string[] {
    const suspects = this.trial?.paths ?? [];
    this.trial = undefined;
    this.remove(TRIAL);
    if (suspects.length > 0) this.holdBack(suspects);
    return suspects;
  }

  private holdBack(paths: string[]): void {
    const app = this.app;
    app.workspace.suspend(paths);
    this.write(HELD, app.workspace.suspendedPaths());
    if (app.tech.user && paths.some((p) => p.startsWith(`user/${app.tech.slug}/`))) app.setTechnique('triplanar');
    app.warn(`safe mode: ${paths.join(', ')} hung the GPU or was running when the WebGL context was lost; it is not run again until you retry it in the editor`);
    app.rebuild();
  }

  private read(key: string): string[] {
    try {
      const v = JSON.parse(this.storage?.getItem(key) ?? '[]') as unknown;
      return Array.isArray(v) ? v.filter((x): x is string => typeof x === 'string') : [];
    } catch {
      return [];
    }
  }

  private write(key: string, paths: string[]): void {
    try {
      this.storage?.setItem(key, JSON.stringify(paths));
    } catch {
      // without storage, safe mode still protects this page, not the next load
    }
  }

  private remove(key: string): void {
    try {
      this.storage?.removeItem(key);
    } catch {
      // nothing stored
    }
  }
}
