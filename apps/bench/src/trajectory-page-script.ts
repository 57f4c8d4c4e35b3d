/**
 * Page-side helpers of the trajectory suite, injected as plain JavaScript before the app starts
 * (`page.addInitScript`): code passed to page.evaluate from tsx must not hold named functions (tsx
 * wraps them in a helper the page lacks), so the longer routines live here as source text.
 *
 * `window.__vzTrajBench`:
 *   longTasks          every main-thread long task (PerformanceObserver 'longtask': start, duration ms)
 *   longestSince(t)    longest task that started at or after t (performance.now() ms), 0 if none
 *   probe(o)           a raw /ws/trajectory client, no player, no decode: open a trajectory in
 *                      format/codec `o`, ask for frames one at a time with `next` (the next request
 *                      leaves once the previous frame's binary message is in), record per frame the
 *                      binary message's size, the chain in its header and request→receipt ms;
 *                      stops after `frames`, or after `minFrames` once `capMs` has passed; with
 *                      `keep` the frame messages stay in `kept` (worker decode benchmark)
 */
export const TRAJECTORY_PAGE_SCRIPT = String.raw`
(function () {
  var api = { longTasks: [] };
  try {
    new PerformanceObserver(function (list) {
      list.getEntries().forEach(function (e) { api.longTasks.push({ start: e.startTime, duration: e.duration }); });
    }).observe({ type: 'longtask', buffered: true });
  } catch (e) { api.longTaskError = String(e); }
  api.longestSince = function (t) {
    var m = 0;
    api.longTasks.forEach(function (x) { if (x.start >= t && x.duration > m) m = x.duration; });
    return m;
  };
  var CODECS = { 1: 'quantize-u16', 2: 'delta', 3: 'zigzag-varint', 4: 'snappy', 5: 'predict', 6: 'bitpack' };
  function chainOf(buf) {
    var b = new Uint8Array(buf);
    if (b.byteLength < 44) return '?';
    // Common header (packages/codec/src/bytes.ts): kind at byte 4, format at 5, flags u16 at 8.
    var format = b[5];
    if (format === 1) return (b[8] & 1) ? 'thesis > snappy' : 'thesis';
    var k = b[36], out = [];
    for (var i = 0; i < k && i < 7; i++) out.push(CODECS[b[37 + i]] || String(b[37 + i]));
    return out.join(' > ');
  }
  api.kept = [];
  api.probe = function (o) {
    if (o.keep) api.kept = [];
    return new Promise(function (resolve, reject) {
      var ws = new WebSocket(o.url);
      ws.binaryType = 'arraybuffer';
      var state = 'opening', res = { opened: null, atomTableBytes: 0, bytes: [], headerBytes: [], ms: [], chains: [], ended: false, error: null };
      var sentAt = 0, t0 = 0, pendingHeader = 0;
      // Bounded by silence, not by total time: one frame over an emulated link can take many seconds.
      var timer = 0;
      function alive() {
        clearTimeout(timer);
        timer = setTimeout(function () { finish('nothing received for ' + Math.round(o.idleMs / 1000) + ' s'); }, o.idleMs);
      }
      alive();
      function finish(err) {
        clearTimeout(timer);
        if (ws.readyState === 1) ws.send(JSON.stringify({ op: 'close' }));
        try { ws.close(); } catch (e) { /* closed already */ }
        if (err) res.error = err;
        resolve(res);
      }
      function ask() {
        if (res.bytes.length >= o.frames || (res.bytes.length >= o.minFrames && performance.now() - t0 > o.capMs)) { finish(null); return; }
        sentAt = performance.now();
        ws.send(JSON.stringify({ op: 'next' }));
      }
      ws.onerror = function () { finish('socket error'); };
      ws.onclose = function (e) { if (state !== 'done') { state = 'done'; finish(res.bytes.length >= o.frames ? null : 'socket closed: ' + e.code + ' ' + e.reason); } };
      ws.onopen = function () {
        var codec = { delta: o.delta, snappy: o.snappy, keyInterval: o.keyInterval };
        if (o.pack) codec.pack = o.pack;
        if (o.errorBound) codec.errorBound = o.errorBound;
        ws.send(JSON.stringify({ op: 'open', trajectory: o.trajectory, format: o.format, codec: codec, loop: !o.keep }));
      };
      ws.onmessage = function (e) {
        alive();
        if (typeof e.data === 'string') {
          var m = JSON.parse(e.data);
          if (m.op === 'opened') { res.opened = m; return; }
          if (m.op === 'frame') { pendingHeader = e.data.length; return; }
          if (m.op === 'end') { res.ended = true; finish(null); return; }
          if (m.op === 'error') { finish('server: ' + m.message); return; }
          return;
        }
        if (state === 'opening') {
          // The atom table (once per session), then the first request.
          res.atomTableBytes = e.data.byteLength;
          state = 'frames';
          t0 = performance.now();
          ask();
          return;
        }
        res.ms.push(performance.now() - sentAt);
        res.bytes.push(e.data.byteLength);
        res.headerBytes.push(pendingHeader);
        pendingHeader = 0;
        res.chains.push(chainOf(e.data));
        if (o.keep) api.kept.push(e.data);
        ask();
      };
    });
  };
  window.__vzTrajBench = api;
})();
`;

export interface ProbeOptions {
  url: string;
  trajectory: string;
  format: 1 | 2;
  delta: boolean;
  snappy: boolean;
  keyInterval: number;
  /** Frames to ask for at most... */
  frames: number;
  /** ...and at least, even past capMs. */
  minFrames: number;
  capMs: number;
  /** Gives up when nothing arrives for this long. */
  idleMs: number;
  /** Format 2 integer stage (server default varint). */
  pack?: 'varint' | 'bitpack';
  /** Format 2 error bound, Å. */
  errorBound?: number;
  /** Keep the binary frame messages in `__vzTrajBench.kept` (in order; no looping). */
  keep?: boolean;
}

export interface ProbeResult {
  opened: { atoms: number; frames: number; codec: { delta: boolean; snappy: boolean; keyInterval: number } } | null;
  atomTableBytes: number;
  bytes: number[];
  /** Format 1: the JSON `frame` message before each binary frame (characters). */
  headerBytes: number[];
  ms: number[];
  chains: string[];
  ended: boolean;
  error: string | null;
}

declare global {
  interface Window {
    __vzTrajBench: {
      longTasks: { start: number; duration: number }[];
      longTaskError?: string;
      longestSince(t: number): number;
      probe(o: ProbeOptions): Promise<ProbeResult>;
      /** The frame messages of the last probe with `keep`. */
      kept: ArrayBuffer[];
    };
  }
}
