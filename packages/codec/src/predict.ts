/**
 * Position predictors (codec id 5, `predict`), the prediction stage of frame chain [1,5,6]:
 *
 *   Uint16[] xyz (frame) [+ Uint16[] xyz (reference frame)] -> two Int32[] residual streams
 *
 * Every atom i gets a class, and each of its three coordinates is coded as q - prediction:
 *
 *   class 0 ("far")   prediction: temporal/hybrid: the same atom in the reference frame;
 *                     spatial: atom i - 1 of this frame (0 for atom 0)             -> stream A
 *   class 1           prediction: atom i - 1 of this frame                          -> stream B
 *   class 2           prediction: atom i - 2 of this frame                          -> stream B
 *
 * Predictor (per frame, chosen by the encoder, whichever is smaller):
 *
 *   0 temporal  every atom class 0 (needs the reference)
 *   1 spatial   classes sent explicitly in the frame (no reference: key frames), chosen by the
 *               encoder as "near" below, on the frame itself
 *   2 hybrid    classes derived from the reference frame, so they cost nothing: atom i is near
 *               atom i - k (k = 1, 2) when every |q_ref[i] - q_ref[i-k]| <= `near` (quantization
 *               steps); the nearer of the two (1 on a tie) gives the class, else class 0
 *
 * Hybrid fits solvated systems: a water hydrogen stays bonded to its oxygen (spatial, ~6 bits
 * per coordinate) while the oxygen diffuses Ångströms between frames (temporal). Streams are
 * separate so small and large residuals are packed in separate blocks.
 */

export const Predictor = { temporal: 0, spatial: 1, hybrid: 2 } as const;
export type PredictorName = keyof typeof Predictor;
export const PREDICTOR_NAMES: readonly PredictorName[] = ['temporal', 'spatial', 'hybrid'];

const zig = (d: number): number => ((d << 1) ^ (d >> 31)) >>> 0;

/** Class of every atom of `q` by the "near" rule; returns the number of class-0 atoms. */
export function nearClasses(q: Uint16Array, n: number, near: number, out: Uint8Array): number {
  // Integer abs/max and selects rather than branches (which neighbour is near is data-dependent:
  // O, H, H, O, ... in water), the previous two atoms kept in locals. Atom "-1" sits 0x40000
  // steps away, farther than any u16 threshold.
  let nearCount = 0;
  if (n === 0) return 0;
  out[0] = 0;
  let x1 = q[0]!, y1 = q[1]!, z1 = q[2]!;
  let x2 = 0x40000, y2 = 0x40000, z2 = 0x40000;
  for (let i = 1, k = 3; i < n; i++, k += 3) {
    const x = q[k]!;
    const y = q[k + 1]!;
    const z = q[k + 2]!;
    let t = x - x1;
    let m = t >> 31;
    let d1 = (t ^ m) - m;
    t = y - y1;
    m = t >> 31;
    t = (t ^ m) - m;
    d1 = d1 > t ? d1 : t;
    t = z - z1;
    m = t >> 31;
    t = (t ^ m) - m;
    d1 = d1 > t ? d1 : t;
    t = x - x2;
    m = t >> 31;
    let d2 = (t ^ m) - m;
    t = y - y2;
    m = t >> 31;
    t = (t ^ m) - m;
    d2 = d2 > t ? d2 : t;
    t = z - z2;
    m = t >> 31;
    t = (t ^ m) - m;
    d2 = d2 > t ? d2 : t;
    const c = d2 < d1 ? (d2 <= near ? 2 : 0) : d1 <= near ? 1 : 0;
    out[i] = c;
    nearCount += (c + 1) >> 1;
    x2 = x1;
    y2 = y1;
    z2 = z1;
    x1 = x;
    y1 = y;
    z1 = z;
  }
  return n - nearCount;
}

export interface Residuals {
  /** zigzag residuals of class-0 atoms, 3 per atom, in atom order */
  a: Uint32Array;
  countA: number;
  /** zigzag residuals of class-1/2 atoms */
  b: Uint32Array;
  countB: number;
}

/**
 * Uint16[] (frame) -> zigzag residual streams A and B for the given classes (see above). `ref`
 * is required for class 0 unless `spatial` (class 0 then predicts from the previous atom).
 */
export function predictResiduals(q: Uint16Array, classes: Uint8Array, spatial: boolean, ref: Uint16Array | undefined, into?: Residuals): Residuals {
  const n = q.length / 3;
  const r: Residuals = into ?? { a: new Uint32Array(q.length), countA: 0, b: new Uint32Array(q.length), countB: 0 };
  let ia = 0;
  let ib = 0;
  for (let i = 0, k = 0; i < n; i++, k += 3) {
    const c = classes[i]!;
    if (c === 0) {
      if (spatial) {
        if (i === 0) {
          r.a[ia++] = zig(q[0]!);
          r.a[ia++] = zig(q[1]!);
          r.a[ia++] = zig(q[2]!);
        } else {
          r.a[ia++] = zig(q[k]! - q[k - 3]!);
          r.a[ia++] = zig(q[k + 1]! - q[k - 2]!);
          r.a[ia++] = zig(q[k + 2]! - q[k - 1]!);
        }
      } else {
        r.a[ia++] = zig(q[k]! - ref![k]!);
        r.a[ia++] = zig(q[k + 1]! - ref![k + 1]!);
        r.a[ia++] = zig(q[k + 2]! - ref![k + 2]!);
      }
    } else {
      const p = k - 3 * c;
      r.b[ib++] = zig(q[k]! - q[p]!);
      r.b[ib++] = zig(q[k + 1]! - q[p + 1]!);
      r.b[ib++] = zig(q[k + 2]! - q[p + 2]!);
    }
  }
  r.countA = ia;
  r.countB = ib;
  return r;
}
