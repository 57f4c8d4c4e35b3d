/**
 * Per-pass frame timing. With EXT_disjoint_timer_query_webgl2 each pass gets a TIME_ELAPSED
 * query; results arrive a frame or more later, so `passMs` holds the last frame whose queries
 * have all completed (discarded on a disjoint event). Without the extension (SwiftShader) it is
 * CPU time around each pass; with `sync` a gl.finish() closes each pass, so the figure includes
 * the GPU work of that pass (only when asked: it stalls the pipeline).
 */
const TIME_ELAPSED_EXT = 0x88bf;
const GPU_DISJOINT_EXT = 0x8fbb;

interface PendingFrame {
  names: string[];
  queries: WebGLQuery[];
}

export class PassTimer {
  private readonly ext: object | null;
  private names: string[] = [];
  private queries: WebGLQuery[] = [];
  private pending: PendingFrame[] = [];
  private sync = false;
  private current: string | null = null;
  private t0 = 0;
  private cpu: Record<string, number> = {};
  private last: Record<string, number> = {};

  constructor(private readonly gl: WebGL2RenderingContext) {
    this.ext = gl.getExtension('EXT_disjoint_timer_query_webgl2');
  }

  /** 'gpu' (timer queries) or 'cpu' (CPU time around each pass, finish per pass when synced). */
  get source(): 'gpu' | 'cpu' {
    return this.ext ? 'gpu' : 'cpu';
  }

  beginFrame(sync: boolean): void {
    this.sync = sync;
    this.names = [];
    this.queries = [];
    this.cpu = {};
  }

  begin(name: string): void {
    if (this.current !== null) this.end();
    this.current = name;
    if (this.ext) {
      const q = this.gl.createQuery()!;
      this.gl.beginQuery(TIME_ELAPSED_EXT, q);
      this.names.push(name);
      this.queries.push(q);
    } else {
      this.t0 = performance.now();
    }
  }

  end(): void {
    const name = this.current;
    if (name === null) return;
    this.current = null;
    if (this.ext) {
      this.gl.endQuery(TIME_ELAPSED_EXT);
    } else {
      if (this.sync) this.gl.finish();
      this.cpu[name] = (this.cpu[name] ?? 0) + performance.now() - this.t0;
    }
  }

  endFrame(): void {
    this.end();
    if (!this.ext) {
      this.last = this.cpu;
      return;
    }
    this.pending.push({ names: this.names, queries: this.queries });
    this.poll();
  }

  /** Milliseconds per pass of the last measured frame. */
  get passMs(): Record<string, number> {
    return { ...this.last };
  }

  private poll(): void {
    const gl = this.gl;
    const disjoint = gl.getParameter(GPU_DISJOINT_EXT) as boolean;
    while (this.pending.length > 0) {
      const f = this.pending[0]!;
      const lastQ = f.queries[f.queries.length - 1];
      if (lastQ && !gl.getQueryParameter(lastQ, gl.QUERY_RESULT_AVAILABLE)) break;
      this.pending.shift();
      if (!disjoint) {
        const out: Record<string, number> = {};
        f.queries.forEach((q, i) => {
          const name = f.names[i]!;
          out[name] = (out[name] ?? 0) + (gl.getQueryParameter(q, gl.QUERY_RESULT) as number) / 1e6;
        });
        this.last = out;
      }
      for (const q of f.queries) gl.deleteQuery(q);
    }
    // Never let a stalled driver grow the queue without bound.
    while (this.pending.length > 8) for (const q of this.pending.shift()!.queries) gl.deleteQuery(q);
  }

  dispose(): void {
    for (const f of this.pending) for (const q of f.queries) this.gl.deleteQuery(q);
    this.pending = [];
  }
}
