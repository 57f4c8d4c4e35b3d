/**
 * `vizstream dump TRAJ --top TOPOLOGY --frame K --out FILE [--via-format 1|2 [--max-error E] [--pack varint|bitpack] [--snappy]] [--json]`:
 * frame K's positions as raw little-endian float32 x, y, z per atom (Å, topology atom order);
 * with --via-format, the positions a client decodes after the frame went through that format.
 */
import { promises as fs } from 'node:fs';
import { UsageError, exactlyOnePositional, numberFlag, parseArgs } from './args.ts';
import { FrameCodec, maxAbsDiff, packFlag } from './frame-codec.ts';
import { QuantBox, openPair, topologyFlag } from './trajectory.ts';

export async function dumpCommand(argv: readonly string[], write: (s: string) => void): Promise<void> {
  const args = parseArgs(
    argv,
    { top: 'string', frame: 'string', out: 'string', 'via-format': 'string', 'max-error': 'string', snappy: 'boolean', pack: 'string', json: 'boolean' },
    'dump',
  );
  const file = exactlyOnePositional(args, 'a trajectory TRAJ', 'dump');
  const top = topologyFlag(args, 'dump');
  const outFile = args.strings.get('out');
  if (outFile === undefined) throw new UsageError('dump needs --out FILE');
  const frame = numberFlag(args, 'frame', 0, { min: 0, max: 2 ** 32 - 2, integer: true });
  const via = args.strings.get('via-format');
  if (via !== undefined && via !== '1' && via !== '2') throw new UsageError(`option --via-format must be 1 or 2, got "${via}"`);
  const maxError = args.strings.has('max-error') ? numberFlag(args, 'max-error', 0, { min: 1e-9, max: 1e6 }) : null;
  if (maxError !== null && via !== '2') throw new UsageError('--max-error needs --via-format 2');
  if (args.booleans.has('snappy') && via === undefined) throw new UsageError('--snappy needs --via-format');
  if (args.strings.has('pack') && via !== '2') throw new UsageError('--pack needs --via-format 2');
  const pack = packFlag(args, via === '2' ? 2 : null);

  const pair = await openPair(file, top);
  try {
    const r = pair.reader;
    // The reader rejects an index out of range, and names a truncated last frame (frame ===
    // frameCount) with its byte offset.
    const f = await r.readFrame(frame);
    let positions = f.positions;
    let error: number | null = null;
    let messageBytes: number | null = null;
    if (via !== undefined) {
      const box = await QuantBox.sample(r);
      const codec = await FrameCodec.create(pair.topology, box, {
        format: via === '1' ? 1 : 2,
        errorBound: maxError,
        delta: false,
        keyInterval: 1,
        snappy: args.booleans.has('snappy'),
        pack,
      });
      const bytes = codec.encode(f.positions, frame, f.time);
      messageBytes = bytes.byteLength;
      positions = codec.decode(bytes);
      error = maxAbsDiff(positions, f.positions);
    }
    const out = new Uint8Array(positions.length * 4);
    const dv = new DataView(out.buffer);
    for (let i = 0; i < positions.length; i++) dv.setFloat32(4 * i, positions[i]!, true);
    try {
      await fs.writeFile(outFile, out);
    } catch (err) {
      throw new Error(`${outFile}: ${err instanceof Error ? err.message : String(err)}`);
    }
    const summary = { out: outFile, frame, atoms: r.atomCount, bytes: out.byteLength, viaFormat: via === undefined ? null : Number(via), messageBytes, maxErrorAngstrom: error };
    if (args.booleans.has('json')) write(JSON.stringify(summary) + '\n');
    else {
      const extra = via === undefined ? '' : ` (via format ${via}: ${messageBytes} byte message, max |error| ${error!.toPrecision(3)} Å)`;
      write(`${outFile}: frame ${frame} of ${file}, ${r.atomCount} atoms, ${out.byteLength} bytes float32 LE${extra}\n`);
    }
  } finally {
    await pair.close();
  }
}
