// GPU time of draw calls: EXT_disjoint_timer_query_webgl2 where the context has it (one
// TIME_ELAPSED query per draw), else N draws closed by a 1-pixel readPixels (which waits for the
// GPU) divided by N. The method used is part of the result.
import type { GL } from './context';

export type TimingMethod = 'timer-query' | 'readpixels';

/** Resolves on the next animation frame (lets the page draw and the GPU catch up). */
export const nextFrame = (): Promise<void> => new Promise((r) => requestAnimationFrame(() => r()));

export class GpuTimer {
  private readonly ext: { TIME_ELAPSED_EXT: number; GPU_DISJOINT_EXT: number } | null;

  constructor(private readonly gl: GL) {
    this.ext = gl.getExtension('EXT_disjoint_timer_query_webgl2') as typeof this.ext;
  }

  get method(): TimingMethod {
    return this.ext ? 'timer-query' : 'readpixels';
  }

  /**
   * Time every draw of `draws`, interleaved (round r runs draws[0], draws[1], … once each), after
   * `warmup` untimed rounds. Returns milliseconds per draw: result[i] holds draws[i]'s samples.
   */
  async interleaved(draws: readonly (() => void)[], rounds: number, warmup = 3): Promise<number[][]> {
    for (let w = 0; w < warmup; w++) for (const d of draws) d();
    this.sync();
    return this.ext ? this.byQueries(draws, rounds) : this.byReadPixels(draws, rounds);
  }

  private sync(): void {
    const gl = this.gl;
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
  }

  private async byQueries(draws: readonly (() => void)[], rounds: number): Promise<number[][]> {
    const gl = this.gl;
    const ext = this.ext;
    if (!ext) return [];
    const out: number[][] = draws.map(() => []);
    for (let attempt = 0; attempt < 5 && out[0] && out[0].length < rounds; attempt++) {
      const pending: { i: number; q: WebGLQuery }[] = [];
      gl.getParameter(ext.GPU_DISJOINT_EXT); // clears the disjoint flag
      for (let r = out[0]?.length ?? 0; r < rounds; r++) {
        draws.forEach((d, i) => {
          const q = gl.createQuery();
          gl.beginQuery(ext.TIME_ELAPSED_EXT, q);
          d();
          gl.endQuery(ext.TIME_ELAPSED_EXT);
          pending.push({ i, q });
        });
      }
      for (let f = 0; f < 600 && !pending.every((p) => gl.getQueryParameter(p.q, gl.QUERY_RESULT_AVAILABLE)); f++) await nextFrame();
      const disjoint = Boolean(gl.getParameter(ext.GPU_DISJOINT_EXT));
      for (const p of pending) {
        if (!disjoint && gl.getQueryParameter(p.q, gl.QUERY_RESULT_AVAILABLE)) out[p.i]?.push(Number(gl.getQueryParameter(p.q, gl.QUERY_RESULT)) / 1e6);
        gl.deleteQuery(p.q);
      }
      // a disjoint batch (clock change, context switch) is thrown away and measured again
      const shortest = Math.min(...out.map((s) => s.length));
      for (const s of out) s.length = shortest;
    }
    return out;
  }

  private async byReadPixels(draws: readonly (() => void)[], rounds: number): Promise<number[][]> {
    const per = 4;
    const out: number[][] = draws.map(() => []);
    for (let r = 0; r < rounds; r++) {
      draws.forEach((d, i) => {
        const t0 = performance.now();
        for (let k = 0; k < per; k++) d();
        this.sync();
        out[i]?.push((performance.now() - t0) / per);
      });
      await nextFrame();
    }
    return out;
  }
}

export interface TimingSummary {
  medianMs: number;
  minMs: number;
  maxMs: number;
  draws: number;
}

export function summarize(samples: readonly number[]): TimingSummary {
  const s = [...samples].sort((a, b) => a - b);
  const mid = s.length % 2 ? (s[(s.length - 1) / 2] ?? 0) : ((s[s.length / 2 - 1] ?? 0) + (s[s.length / 2] ?? 0)) / 2;
  return { medianMs: mid, minMs: s[0] ?? 0, maxMs: s[s.length - 1] ?? 0, draws: s.length };
}
