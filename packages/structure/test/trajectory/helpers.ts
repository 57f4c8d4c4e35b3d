import { expect } from 'vitest';
import { TrajectoryError } from '../../src/trajectory/index.ts';

/** Awaits a rejection and checks that it is a TrajectoryError for this file, frame and offset. */
export async function expectFrameError(
  p: Promise<unknown>,
  want: { file: string; frame: number; byteOffset?: number; match?: RegExp },
): Promise<TrajectoryError> {
  let err: unknown = null;
  try {
    await p;
  } catch (e) {
    err = e;
  }
  expect(err).toBeInstanceOf(TrajectoryError);
  const te = err as TrajectoryError;
  expect(te.file).toBe(want.file);
  expect(te.frame).toBe(want.frame);
  const where = want.frame < 0 ? 'header' : `frame ${want.frame}`;
  expect(te.message.startsWith(`${want.file}: ${where} at byte ${te.byteOffset}: `)).toBe(true);
  if (want.byteOffset !== undefined) expect(te.byteOffset).toBe(want.byteOffset);
  if (want.match) expect(te.message).toMatch(want.match);
  return te;
}

/** Deterministic pseudo-random numbers (xorshift32). */
export function rng(seed: number): () => number {
  let s = seed >>> 0 || 1;
  return () => {
    s ^= s << 13;
    s >>>= 0;
    s ^= s >>> 17;
    s ^= s << 5;
    s >>>= 0;
    return s / 2 ** 32;
  };
}

/** Lengths of the box vectors and the angles between them (degrees): a, b, c, α, β, γ. */
export function boxParameters(box: ArrayLike<number>): number[] {
  const v = (i: number): number[] => [box[3 * i]!, box[3 * i + 1]!, box[3 * i + 2]!];
  const len = (a: number[]): number => Math.hypot(a[0]!, a[1]!, a[2]!);
  const ang = (a: number[], b: number[]): number => (Math.acos((a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]!) / (len(a) * len(b))) * 180) / Math.PI;
  const [a, b, c] = [v(0), v(1), v(2)];
  return [len(a), len(b), len(c), ang(b, c), ang(a, c), ang(a, b)];
}
