// GPU time of each frame the page submits: one EXT_disjoint_timer_query_webgl2 TIME_ELAPSED query
// around a frame's draws, read back a few frames later when the result is available. Without the
// extension (or while the context is lost) it measures nothing and the caller falls back to wall
// time. Frames whose results arrive in a disjoint period (clock change, context switch) are dropped.
// The query also tells when the GPU is through the frame: frameFence() makes it the frame pacer's
// fence, so a timed frame needs no sync object of its own (one GL object and its calls less a frame).
import type { GL } from './context';
import type { Fence } from './fence';

type TimerExt = { TIME_ELAPSED_EXT: number; GPU_DISJOINT_EXT: number };

/** A frame's query waiting for its result; tainted once a disjoint period was seen while it was in flight. */
interface Pending {
  query: WebGLQuery;
  tag: number;
  tainted?: boolean;
}

/** The most queries waiting for their results (a GPU that never answers cannot pile them up). */
const MAX_PENDING = 8;

export class FrameGpuClock {
  private readonly ext: TimerExt | null;
  private readonly pending: Pending[] = [];
  /** Results read from the GPU that poll() has not handed out yet. */
  private readonly arrived: { tag: number; ms: number }[] = [];
  private open: WebGLQuery | undefined;
  /** Queries read and free for another frame (a frame costs no GL object of its own). */
  private readonly pool: WebGLQuery[] = [];
  /** The query of the frame ended last, until frameFence() takes it. */
  private ended: Pending | undefined;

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
    const q = this.pool.pop() ?? gl.createQuery();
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
    this.ended = { query: open, tag };
    this.pending.push(this.ended);
  }

  /**
   * A fence on the frame ended last, from its query (undefined if that frame was not timed): it
   * signals once the query's result has come back. Flushes, like createFence, so the GPU gets the
   * frame now rather than at the end of the task.
   */
  frameFence(): Fence | undefined {
    const entry = this.ended;
    this.ended = undefined;
    if (!entry) return undefined;
    this.gl.flush();
    return {
      signaled: () => {
        if (this.pending.includes(entry)) this.collect();
        return !this.pending.includes(entry);
      },
      dispose: () => {},
    };
  }

  /** Times (ms) of the frames whose results have arrived since the last call, oldest first. */
  poll(): { tag: number; ms: number }[] {
    this.collect();
    return this.arrived.splice(0);
  }

  /**
   * Read the results that have come back (in order: a later query is never done before an earlier
   * one). The disjoint flag is read only once a result is there to judge: a frame in flight costs one
   * availability check. A query read goes back to the pool for the next frame.
   */
  private collect(): void {
    const { gl, ext } = this;
    if (!ext || this.pending.length === 0) return;
    if (gl.isContextLost()) {
      this.pending.length = 0;
      return;
    }
    let read = false;
    while (this.pending.length > 0) {
      const p = this.pending[0];
      if (!p || !gl.getQueryParameter(p.query, gl.QUERY_RESULT_AVAILABLE)) break;
      this.pending.shift();
      // reading the flag clears it: a disjoint period taints every query in flight, also the ones
      // whose results come later
      if (!read && gl.getParameter(ext.GPU_DISJOINT_EXT)) for (const q of [p, ...this.pending]) q.tainted = true;
      read = true;
      if (!p.tainted) this.arrived.push({ tag: p.tag, ms: Number(gl.getQueryParameter(p.query, gl.QUERY_RESULT)) / 1e6 });
      this.pool.push(p.query);
    }
  }

  /** Forget every query (context lost or restored: they mean nothing). */
  clear(): void {
    this.open = undefined;
    this.ended = undefined;
    this.pending.length = 0;
    this.arrived.length = 0;
    this.pool.length = 0; // queries of a lost context are gone with it
  }
}
