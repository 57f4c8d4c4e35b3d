/** Test-only writers for DCD and TRR files (small hand-built trajectories with known content). */

class Bytes {
  private parts: Uint8Array[] = [];
  length = 0;
  constructor(readonly littleEndian: boolean) {}
  push(b: Uint8Array): void {
    this.parts.push(b);
    this.length += b.byteLength;
  }
  private scalar(n: number, f: (dv: DataView) => void): void {
    const b = new Uint8Array(n);
    f(new DataView(b.buffer));
    this.push(b);
  }
  i32(v: number): void {
    this.scalar(4, (dv) => dv.setInt32(0, v, this.littleEndian));
  }
  i64(v: number): void {
    this.scalar(8, (dv) => dv.setBigInt64(0, BigInt(v), this.littleEndian));
  }
  f32(v: number): void {
    this.scalar(4, (dv) => dv.setFloat32(0, v, this.littleEndian));
  }
  f64(v: number): void {
    this.scalar(8, (dv) => dv.setFloat64(0, v, this.littleEndian));
  }
  ascii(s: string): void {
    this.push(Uint8Array.from(s, (c) => c.charCodeAt(0)));
  }
  concat(): Uint8Array {
    const out = new Uint8Array(this.length);
    let o = 0;
    for (const p of this.parts) {
      out.set(p, o);
      o += p.byteLength;
    }
    return out;
  }
}

export interface DcdWriteOptions {
  /** Full coordinates per frame (Å, xyz interleaved). */
  frames: Float32Array[];
  littleEndian?: boolean;
  markerBytes?: 4 | 8;
  /** 'xplor' writes version 0 (no unit cell, float64 delta). */
  variant?: 'charmm' | 'namd' | 'xplor';
  /** Raw unit-cell block per frame: [A, γ, B, β, α, C] as the file stores them. */
  cells?: number[][];
  /** 0-based indices of fixed atoms (their coordinates are only in the first frame). */
  fixed?: number[];
  fourth?: boolean;
  firstStep?: number;
  stepsPerFrame?: number;
  /** AKMA units */
  delta?: number;
  declaredFrames?: number;
}

export function writeDcd(o: DcdWriteOptions): Uint8Array {
  const le = o.littleEndian ?? true;
  const m = o.markerBytes ?? 4;
  const variant = o.variant ?? 'charmm';
  const natoms = o.frames[0]!.length / 3;
  const fixed = new Set(o.fixed ?? []);
  const free = [...Array(natoms).keys()].filter((i) => !fixed.has(i));
  const w = new Bytes(le);
  const marker = (n: number): void => (m === 4 ? w.i32(n) : w.i64(n));
  const record = (len: number, body: () => void): void => {
    marker(len);
    const before = w.length;
    body();
    if (w.length - before !== len) throw new Error(`record body ${w.length - before} bytes, declared ${len}`);
    marker(len);
  };
  record(84, () => {
    w.ascii('CORD');
    const ic = new Array<number>(20).fill(0);
    ic[0] = o.declaredFrames ?? o.frames.length;
    ic[1] = o.firstStep ?? 0;
    ic[2] = o.stepsPerFrame ?? 1;
    ic[3] = (o.stepsPerFrame ?? 1) * o.frames.length;
    ic[7] = 3 * natoms - 6;
    ic[8] = fixed.size;
    ic[10] = o.cells ? 1 : 0;
    ic[11] = o.fourth ? 1 : 0;
    ic[19] = variant === 'xplor' ? 0 : variant === 'namd' ? 24 : 39;
    for (let k = 0; k < 20; k++) {
      if (k === 9) {
        if (variant === 'xplor') {
          w.f64(o.delta ?? 0.02);
          k++;
        } else w.f32(o.delta ?? 0.02);
      } else w.i32(ic[k]!);
    }
  });
  const titles = variant === 'namd' ? ['REMARKS FILENAME=test.dcd CREATED BY NAMD', 'REMARKS DATE: today'] : ['* TEST TRAJECTORY', '* WRITTEN BY THE TESTS'];
  record(4 + 80 * titles.length, () => {
    w.i32(titles.length);
    for (const t of titles) w.ascii(t.padEnd(80, ' '));
  });
  record(4, () => w.i32(natoms));
  if (fixed.size) record(4 * free.length, () => free.forEach((i) => w.i32(i + 1)));
  o.frames.forEach((xyz, f) => {
    if (o.cells) record(48, () => o.cells![f]!.forEach((v) => w.f64(v)));
    const atoms = f > 0 && fixed.size ? free : [...Array(natoms).keys()];
    for (let k = 0; k < (o.fourth ? 4 : 3); k++) {
      record(4 * atoms.length, () => atoms.forEach((i) => w.f32(k < 3 ? xyz[3 * i + k]! : 0.5)));
    }
  });
  return w.concat();
}

export interface TrrFrameIn {
  step: number;
  time: number;
  lambda?: number;
  /** 9 values, nm */
  box?: ArrayLike<number>;
  /** nm */
  x?: ArrayLike<number>;
  v?: ArrayLike<number>;
  f?: ArrayLike<number>;
}

/** TRR frames, single (real 4) or double (real 8) precision. */
export function writeTrr(natoms: number, frames: TrrFrameIn[], real: 4 | 8): Uint8Array {
  const w = new Bytes(false);
  const r = (v: number): void => (real === 4 ? w.f32(v) : w.f64(v));
  for (const fr of frames) {
    w.i32(1993);
    w.i32(13);
    w.i32(12);
    w.ascii('GMX_trn_file');
    const sz = (a: ArrayLike<number> | undefined, n: number): number => (a ? n * real : 0);
    const sizes = [0, 0, sz(fr.box, 9), 0, 0, 0, 0, sz(fr.x, 3 * natoms), sz(fr.v, 3 * natoms), sz(fr.f, 3 * natoms), natoms, fr.step, 0];
    sizes.forEach((v) => w.i32(v));
    r(fr.time);
    r(fr.lambda ?? 0);
    for (const a of [fr.box, fr.x, fr.v, fr.f]) if (a) for (let j = 0; j < a.length; j++) r(a[j]!);
  }
  return w.concat();
}
