// GPU time of each frame the page submits: one EXT_disjoint_timer_query_webgl2 TIME_ELAPSED query
// around a frame's draws, read back a few frames later when the result is available. Without the
// extension (or while the context is lost) it measures nothing and the caller falls back to wall
// time. Frames whose results arrive in a disjoint period (clock change, context switch) are dropped.
import type { GL } from './context';

type TimerExt = { TIME_ELAPSED_EXT: number; GPU_DISJOINT_EXT: number };

/** The most queries waiting for their results (a GPU that never answers cannot pile them up). */
const MAX_PENDING = 8;

export class FrameGpuClock {
  private readonly ext: TimerExt | null;
  private readonly pending: { query: WebGLQuery; tag: number }[] = [];
  private open: WebGLQuery | undefined;

  constructor(private readonly gl: GL) {
    this.ext = gl.getExtension('EXT_disjoint_timer_query_webgl2') as TimerExt | null;
  }

  /** Whether frames are timed on the GPU here. */
  get available(): boolean {
    return this.ext !== null;
  }

  /** Start timing a frame's draws (nothing if the extension is missing or too many wait). */
  begin(): void {
    const { gl, ext } = this;
    if (!ext || this.open || this.pending.length >= MAX_PENDING || gl.isContextLost()) return;
    const q = gl.createQuery();
    if (!q) return;
    gl.beginQuery(ext.TIME_ELAPSED_EXT, q);
    this.open = q;
  }

  /** End the frame begun last; `tag` comes back with its time (e.g. the pixels it shaded). */
  end(tag: number): void {
    const { gl, ext, open } = this;
    if (!ext || !open) return;
    gl.endQuery(ext.TIME_ELAPSED_EXT);
    this.open = undefined;
    this.pending.push({ query: open, tag });
  }

  /** Times (ms) of the frames whose results have arrived since the last call, oldest first. */
  poll(): { tag: number; ms: number }[] {
    const { gl, ext } = this;
    if (!ext || this.pending.length === 0) return [];
    if (gl.isContextLost()) {
      this.pending.length = 0;
      return [];
    }
    const disjoint = Boolean(gl.getParameter(ext.GPU_DISJOINT_EXT));
    const out: { tag: number; ms: number }[] = [];
    while (this.pending.length > 0) {
      const p = this.pending[0];
      if (!p || !gl.getQueryParameter(p.query, gl.QUERY_RESULT_AVAILABLE)) break;
      this.pending.shift();
      if (!disjoint) out.push({ tag: p.tag, ms: Number(gl.getQueryParameter(p.query, gl.QUERY_RESULT)) / 1e6 });
      gl.deleteQuery(p.query);
    }
    return out;
  }

  /** Forget every query (context lost or restored: they mean nothing). */
  clear(): void {
    this.open = undefined;
    this.pending.length = 0;
  }
}
