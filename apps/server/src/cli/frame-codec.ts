/**
 * Encodes trajectory frames as a session sends them (format 1: encodeFrame1 spheres with radii
 * and element colours; format 2: FrameEncoder in the trajectory's quantization box, optional
 * error bound, delta chain, Snappy) and decodes them back to Float32 positions as a client would
 * (FrameDecoder / decodeFrame + dequantizePositions). Used by `dump --via-format` and `encode`.
 */
import {
  FrameDecoder,
  FrameEncoder,
  decodeFrame,
  dequantizePositions,
  encodeAtomTable,
  encodeFrame1,
  ensureSnappy,
  float32ErrorBound,
  quantizationStep,
  type FramePack,
} from '@vizstream/codec';
import { colorAtoms, type Structure } from '@vizstream/structure';
import { gatherAttributes } from '../atom-attributes.ts';
import { UsageError, type ParsedArgs } from './args.ts';
import { dataBox, type QuantBox } from './trajectory.ts';

export interface FrameCodecOptions {
  format: 1 | 2;
  /** Å, format 2 only; null: the u16 step of the box / 2 */
  errorBound: number | null;
  /** format 2 only: delta-code frames against the previous one, a key frame every keyInterval */
  delta: boolean;
  keyInterval: number;
  snappy: boolean;
  /** format 2 only: integer stage, 'varint' (chains [1], [1,2,3]) or 'bitpack' (chain [1,5,6]) */
  pack: FramePack;
}

export class FrameCodec {
  private encoder: FrameEncoder | null = null;
  private readonly decoder = new FrameDecoder();
  private readonly rgb: Uint8Array;
  private readonly rgba: Uint8Array;
  private readonly radii: Float32Array;
  private readonly attrs: ReturnType<typeof gatherAttributes>;
  /** Key frames started because a frame left the quantization box. */
  boxGrowths = 0;

  private constructor(
    private readonly topology: Structure,
    private readonly box: QuantBox,
    readonly options: FrameCodecOptions,
  ) {
    const attrs = gatherAttributes(topology);
    this.attrs = attrs;
    this.radii = attrs.radii;
    this.rgba = colorAtoms('element', { element: attrs.element, chainIndex: attrs.chainIndex, residueKind: attrs.residueKind, bFactor: attrs.bFactor });
    const n = topology.atomCount;
    this.rgb = new Uint8Array(3 * n);
    for (let i = 0; i < n; i++) {
      this.rgb[3 * i] = this.rgba[4 * i]!;
      this.rgb[3 * i + 1] = this.rgba[4 * i + 1]!;
      this.rgb[3 * i + 2] = this.rgba[4 * i + 2]!;
    }
  }

  static async create(topology: Structure, box: QuantBox, options: FrameCodecOptions): Promise<FrameCodec> {
    if (options.snappy) await ensureSnappy();
    const c = new FrameCodec(topology, box, options);
    c.checkErrorBound();
    return c;
  }

  /** The atom table a session sends once (static data: radii, colours, elements, chains). */
  atomTable(name: string, frameCount: number): Uint8Array {
    const o = this.options;
    return encodeAtomTable({
      name,
      atomCount: this.topology.atomCount,
      frameCount,
      keyInterval: o.format === 2 && o.delta ? o.keyInterval : 0,
      bboxMin: this.box.min,
      bboxMax: this.box.max,
      radii: this.radii,
      colors: this.rgba,
      element: this.attrs.element,
      chainIndex: this.attrs.chainIndex,
      chainIds: this.topology.authChainIds,
    });
  }

  /**
   * The bound handed to FrameEncoder: the requested one less the float32 rounding of decoded
   * positions (half an ulp, at most |v|·2⁻²⁴ inside the box), so that the Float32 positions a
   * client ends up with, not only the exact min + q·step, are within --max-error of the original.
   */
  private encoderBound(): number | null {
    const e = this.options.errorBound;
    return e === null ? null : float32ErrorBound(e, this.box.min, this.box.max);
  }

  private checkErrorBound(): void {
    const e = this.encoderBound();
    if (this.options.format !== 2 || e === null) return;
    const step = quantizationStep(this.box.min, this.box.max);
    const finest = Math.max(step[0], step[1], step[2]) / 2;
    if (!(e > 0) || finest > e) {
      throw new UsageError(`--max-error ${this.options.errorBound} Å is finer than u16 quantization of this trajectory's box allows (at least ${finest.toPrecision(3)} Å)`);
    }
  }

  /** One frame message, as the session would send it. */
  encode(positions: Float32Array, index: number, time?: number): Uint8Array {
    const o = this.options;
    if (o.format === 1) return encodeFrame1({ positions, radii: this.radii, colors: this.rgb }, { snappy: o.snappy });
    if (this.box.fit(dataBox(positions))) {
      this.boxGrowths++;
      this.encoder = null;
      this.checkErrorBound();
    }
    if (this.encoder === null) {
      const bound = this.encoderBound();
      this.encoder = new FrameEncoder({
        box: 'trajectory',
        bboxMin: this.box.min,
        bboxMax: this.box.max,
        ...(bound !== null ? { errorBound: bound } : {}),
        keyInterval: o.delta ? o.keyInterval : 1,
        delta: o.delta,
        snappy: o.snappy,
        pack: o.pack,
      });
    }
    return this.encoder.encode(positions, index, time);
  }

  /** Decodes a message from `encode` (in order, as a client receives them) to Å positions. */
  decode(bytes: Uint8Array, out?: Float32Array): Float32Array {
    const f = this.options.format === 2 ? this.decoder.decode(bytes) : decodeFrame(bytes);
    return dequantizePositions(f.positions, f.bboxMin, f.bboxMax, out);
  }
}

/** Largest |a[i] − b[i]| over coordinates finite in both. */
export function maxAbsDiff(a: Float32Array, b: Float32Array): number {
  let m = 0;
  for (let i = 0; i < a.length; i++) {
    const d = Math.abs(a[i]! - b[i]!);
    if (d > m) m = d;
  }
  return m;
}

/** --pack varint|bitpack (format 2 only; default varint). */
export function packFlag(args: ParsedArgs, format: 1 | 2 | null): FramePack {
  const v = args.strings.get('pack');
  if (v === undefined) return 'varint';
  if (v !== 'varint' && v !== 'bitpack') throw new UsageError(`option --pack must be varint or bitpack, got "${v}"`);
  if (format !== 2) throw new UsageError('--pack is for format 2');
  return v;
}
