/**
 * `vizstream encode TRAJ --top TOPOLOGY --format 1|2 [--max-error E] [--delta [--key-interval 10]] [--pack varint|bitpack] [--snappy] [--json]`:
 * encodes every frame as a session would send it, decodes it back as a client would, and reports
 * sizes, the measured error and the codec throughput.
 */
import { performance } from 'node:perf_hooks';
import { UsageError, exactlyOnePositional, numberFlag, parseArgs } from './args.ts';
import { FrameCodec, maxAbsDiff, packFlag } from './frame-codec.ts';
import { QuantBox, openPair, topologyFlag } from './trajectory.ts';

export const ENCODE_KEYS = ['frames', 'atoms', 'bytesPerFrame', 'bytesPerAtomPerFrame', 'maxErrorAngstrom', 'encodeMBs', 'decodeMBs', 'staticBytes'] as const;

export async function encodeCommand(argv: readonly string[], write: (s: string) => void): Promise<void> {
  const args = parseArgs(
    argv,
    { top: 'string', format: 'string', 'max-error': 'string', delta: 'boolean', 'key-interval': 'string', snappy: 'boolean', pack: 'string', json: 'boolean' },
    'encode',
  );
  const file = exactlyOnePositional(args, 'a trajectory TRAJ', 'encode');
  const top = topologyFlag(args, 'encode');
  const fmt = args.strings.get('format');
  if (fmt === undefined) throw new UsageError('encode needs --format 1|2');
  if (fmt !== '1' && fmt !== '2') throw new UsageError(`option --format must be 1 or 2, got "${fmt}"`);
  const format = fmt === '1' ? 1 : 2;
  const maxError = args.strings.has('max-error') ? numberFlag(args, 'max-error', 0, { min: 1e-9, max: 1e6 }) : null;
  const delta = args.booleans.has('delta');
  if (format === 1 && maxError !== null) throw new UsageError('--max-error is for --format 2 (format 1 quantizes in each frame\'s bounding cube)');
  if (format === 1 && delta) throw new UsageError('--delta is for --format 2');
  if (args.strings.has('key-interval') && !delta) throw new UsageError('--key-interval needs --delta');
  const keyInterval = numberFlag(args, 'key-interval', 10, { min: 1, max: 1_000_000, integer: true });
  const pack = packFlag(args, format);

  const pair = await openPair(file, top);
  try {
    const r = pair.reader;
    const n = r.frameCount;
    if (n < 1) throw new Error(`${file}: no complete frame`);
    const box = await QuantBox.sample(r);
    const codec = await FrameCodec.create(pair.topology, box, { format, errorBound: maxError, delta, keyInterval, snappy: args.booleans.has('snappy'), pack });
    const staticBytes = codec.atomTable(file, n).byteLength;
    const original = new Float32Array(3 * r.atomCount);
    const decoded = new Float32Array(3 * r.atomCount);
    let total = 0;
    let maxErr = 0;
    let encodeMs = 0;
    let decodeMs = 0;
    for (let i = 0; i < n; i++) {
      const f = await r.readFrame(i, original);
      const t0 = performance.now();
      const bytes = codec.encode(f.positions, i, f.time);
      const t1 = performance.now();
      codec.decode(bytes, decoded);
      const t2 = performance.now();
      encodeMs += t1 - t0;
      decodeMs += t2 - t1;
      total += bytes.byteLength;
      maxErr = Math.max(maxErr, maxAbsDiff(decoded, f.positions));
    }
    // Throughput in MB/s (10^6 bytes) of float32 positions (12 bytes per atom per frame).
    const rawBytes = 12 * r.atomCount * n;
    const rate = (ms: number) => (ms > 0 ? Math.round((rawBytes / 1e6 / (ms / 1000)) * 10) / 10 : null);
    const bytesPerFrame = Math.round((total / n) * 10) / 10;
    const out = {
      frames: n,
      atoms: r.atomCount,
      bytesPerFrame,
      bytesPerAtomPerFrame: Math.round((total / n / r.atomCount) * 1e4) / 1e4,
      maxErrorAngstrom: maxErr,
      encodeMBs: rate(encodeMs),
      decodeMBs: rate(decodeMs),
      staticBytes,
    };
    if (args.booleans.has('json')) {
      write(JSON.stringify(out) + '\n');
      return;
    }
    const opts = format === 2 ? `format 2${maxError !== null ? `, error bound ${maxError} Å` : ''}${delta ? `, delta (key every ${keyInterval})` : ''}, ${pack}` : 'format 1';
    write(
      [
        `${file} (${opts}${args.booleans.has('snappy') ? ', snappy' : ''})`,
        `  frames        ${out.frames} × ${out.atoms} atoms`,
        `  per frame     ${out.bytesPerFrame} bytes (${out.bytesPerAtomPerFrame} bytes/atom)`,
        `  static        ${out.staticBytes} bytes (atom table)`,
        `  max |error|   ${out.maxErrorAngstrom.toPrecision(4)} Å (measured)`,
        `  encode        ${out.encodeMBs} MB/s`,
        `  decode        ${out.decodeMBs} MB/s`,
      ].join('\n') + '\n',
    );
  } finally {
    await pair.close();
  }
}
