/** Readers on hand-built tiny files: every format, type, endianness, axis order, and error case. */
import { gzipSync } from 'fflate';
import { describe, expect, it } from 'vitest';
import { readDx, readMrc, readNrrd, readRaw, readVolume, rawLayoutFromName, volumeFormatOf, VolumeError } from '../src/index.ts';
import { buildDx, buildMrc, buildNrrd, idx, sampleBytes } from './builders.ts';

const seq = (n: number, f: (i: number) => number = (i) => i) => Array.from({ length: n }, (_, i) => f(i));

function expectError(fn: () => unknown, pattern: RegExp): VolumeError {
  try {
    fn();
  } catch (err) {
    expect(err).toBeInstanceOf(VolumeError);
    expect((err as Error).message).toMatch(pattern);
    return err as VolumeError;
  }
  throw new Error(`expected an error matching ${pattern}`);
}

describe('raw', () => {
  it('reads the name convention for every type, both endiannesses', () => {
    const dims = [3, 2, 2] as const;
    const cases: [string, 'uint8' | 'int8' | 'uint16' | 'int16' | 'float32', number[]][] = [
      ['uint8', 'uint8', seq(12, (i) => i * 20)],
      ['int8', 'int8', seq(12, (i) => i * 10 - 60)],
      ['uint16', 'uint16', seq(12, (i) => i * 5000)],
      ['int16', 'int16', seq(12, (i) => i * 3000 - 16000)],
      ['float32', 'float32', seq(12, (i) => i * 0.25 - 1)],
    ];
    for (const [name, type, values] of cases) {
      for (const be of [false, true]) {
        const file = `vol_3x2x2_${name}${be ? '_be' : ''}.raw`;
        const v = readRaw(sampleBytes(values, type, be), file);
        expect(v.dims).toEqual([3, 2, 2]);
        expect(v.dtype).toBe(type);
        expect(Array.from(v.data)).toEqual(values);
        expect(v.valueRange).toEqual([Math.min(...values), Math.max(...values)]);
        expect(v.data[idx(dims, 2, 1, 1)]).toBe(values[11]);
      }
    }
  });

  it('takes explicit dims/type/endianness over the name, and inflates gzip', () => {
    const values = seq(24, (i) => i * 1000);
    const bytes = gzipSync(sampleBytes(values, 'uint16', true));
    const v = readRaw(bytes, 'scan.raw.gz', { dims: [4, 3, 2], dtype: 'uint16', endian: 'big', spacing: [1, 1, 2.5] });
    expect(Array.from(v.data)).toEqual(values);
    expect(v.spacing).toEqual([1, 1, 2.5]);
    expect(readVolume(gzipSync(sampleBytes(values, 'uint16')), 'x_4x3x2_u16.raw.gz').data[23]).toBe(23000);
  });

  it('parses names and refuses names without a layout', () => {
    expect(rawLayoutFromName('a/lidc2_256x256x133_uint8.raw.gz')).toEqual({ dims: [256, 256, 133], dtype: 'uint8', endian: 'little' });
    expect(rawLayoutFromName('ct_10x20x30_int16_big.raw')).toEqual({ dims: [10, 20, 30], dtype: 'int16', endian: 'big' });
    expect(rawLayoutFromName('plain.raw')).toBeNull();
    expectError(() => readRaw(new Uint8Array(8), 'plain.raw'), /needs dimensions and type/);
    expectError(() => readRaw(new Uint8Array(8), 'x_2x2x2_complex.raw'), /needs dimensions and type/);
  });

  it('refuses data shorter or longer than the dims, and corrupt gzip', () => {
    expectError(() => readRaw(new Uint8Array(11), 'v_3x2x2_uint8.raw'), /size mismatch: 3x2x2 uint8 needs 12 bytes, the data has 11/);
    expectError(() => readRaw(new Uint8Array(13), 'v_3x2x2_uint8.raw'), /size mismatch/);
    expectError(() => readRaw(new Uint8Array(23), 'v_3x2x2_int16.raw'), /needs 24 bytes/);
    expectError(() => readRaw(gzipSync(new Uint8Array(10)), 'v_3x2x2_uint8.raw.gz'), /gzip holds 10 bytes but the dimensions and type need 12/);
    const gz = gzipSync(new Uint8Array(12).fill(7));
    const truncated = gz.slice(0, gz.length - 9);
    expect(() => readRaw(truncated, 'v_3x2x2_uint8.raw.gz')).toThrow(VolumeError);
    const flipped = gz.slice();
    flipped[gz.length - 8]! ^= 0xff; // CRC byte
    expectError(() => readRaw(flipped, 'v_3x2x2_uint8.raw.gz'), /CRC-32 mismatch/);
  });

  it('refuses absurd dims before allocating anything', () => {
    const t0 = performance.now();
    expectError(() => readRaw(new Uint8Array(16), 'huge_1000000x1000000x1000000_uint8.raw'), /exceed the limit of \d+ voxels/);
    expectError(() => readRaw(new Uint8Array(16), 'z_0x4x4_uint8.raw'), /positive integer/);
    expectError(() => readRaw(new Uint8Array(64), 'v_4x4x4_uint8.raw', { maxVoxels: 63 }), /exceed the limit of 63 voxels/);
    expect(performance.now() - t0).toBeLessThan(1000);
  });
});

describe('MRC / CCP4', () => {
  const crs: [number, number, number] = [3, 4, 2];
  const stored = seq(24, (i) => i - 5);

  it('reads modes 0, 1, 2 and 6', () => {
    for (const [mode, dtype, values] of [
      [0, 'int8', stored],
      [1, 'int16', stored.map((v) => v * 1000)],
      [2, 'float32', stored.map((v) => v / 4)],
      [6, 'uint16', stored.map((v) => (v + 5) * 2000)],
    ] as const) {
      const v = readMrc(buildMrc({ crs, mode, values }), 'm.mrc');
      expect(v.dtype).toBe(dtype);
      expect(v.dims).toEqual([3, 4, 2]);
      expect(Array.from(v.data)).toEqual(values);
      expect(v.spacing).toEqual([1.5, 1.5, 1.5]);
    }
  });

  it('reorders every axis order to x fastest', () => {
    const orders: [number, number, number][] = [
      [1, 2, 3],
      [2, 1, 3],
      [3, 1, 2],
      [2, 3, 1],
      [3, 2, 1],
      [1, 3, 2],
    ];
    for (const axes of orders) {
      const v = readMrc(buildMrc({ crs, mode: 2, values: stored, axes }), 'm.map');
      const dims = [0, 0, 0];
      for (let k = 0; k < 3; k++) dims[axes[k]! - 1] = crs[k]!;
      expect(v.dims).toEqual(dims);
      for (let s = 0; s < crs[2]; s++) {
        for (let r = 0; r < crs[1]; r++) {
          for (let c = 0; c < crs[0]; c++) {
            const p = [0, 0, 0];
            p[axes[0] - 1] = c;
            p[axes[1] - 1] = r;
            p[axes[2] - 1] = s;
            expect(v.data[idx(dims, p[0]!, p[1]!, p[2]!)]).toBe(stored[c + crs[0] * (r + crs[1] * s)]);
          }
        }
      }
    }
  });

  it('origin from ORIGIN, else start × spacing (start reordered with the axes)', () => {
    const a = readMrc(buildMrc({ crs, mode: 2, values: stored, origin: [10, 20, 30], start: [1, 2, 3] }), 'a.mrc');
    expect(a.origin).toEqual([10, 20, 30]);
    const b = readMrc(buildMrc({ crs, mode: 2, values: stored, axes: [2, 1, 3], start: [-4, 2, 3], sampling: [10, 10, 10], cell: [20, 30, 40] }), 'b.ccp4');
    // start along y = NCSTART = -4 (columns run along y), along x = NRSTART = 2
    expect(b.spacing).toEqual([2, 3, 4]);
    expect(b.origin).toEqual([2 * 2, -4 * 3, 3 * 4]);
  });

  it('big-endian (MACHST or guessed), extended header, gzip', () => {
    const be = readMrc(buildMrc({ crs, mode: 1, values: stored, bigEndian: true }), 'be.mrc');
    expect(Array.from(be.data)).toEqual(stored);
    const guessed = readMrc(buildMrc({ crs, mode: 1, values: stored, bigEndian: true, noMachst: true }), 'old.map');
    expect(Array.from(guessed.data)).toEqual(stored);
    const ext = readMrc(buildMrc({ crs, mode: 2, values: stored, nsymbt: 80 }), 'ext.mrc');
    expect(Array.from(ext.data)).toEqual(stored);
    const gz = readVolume(gzipSync(buildMrc({ crs, mode: 2, values: stored, axes: [3, 2, 1] })), 'm.ccp4.gz');
    expect(gz.dims).toEqual([2, 4, 3]);
  });

  it('errors: bad mode, bad axes, truncated, trailing bytes, short header, absurd dims', () => {
    expectError(() => readMrc(buildMrc({ crs, mode: 3, values: stored }), 'c.mrc'), /unsupported MRC mode 3/);
    expectError(() => readMrc(buildMrc({ crs, mode: 2, values: stored, axes: [1, 1, 3] }), 'c.mrc'), /bad axis order MAPC,MAPR,MAPS = 1,1,3/);
    expectError(() => readMrc(buildMrc({ crs, mode: 2, values: stored, dataBytes: 95 }), 't.mrc'), /size mismatch: 3x4x2 mode 2 needs 1120 bytes .* the file has 1119/);
    expectError(() => readMrc(buildMrc({ crs, mode: 2, values: stored, dataBytes: 100 }), 't.mrc'), /size mismatch/);
    expectError(() => readMrc(new Uint8Array(500), 'h.mrc'), /header truncated: 500 of 1024/);
    const t0 = performance.now();
    expectError(() => readMrc(buildMrc({ crs: [1e6, 1e6, 1e6], mode: 2, values: [], dataBytes: 16 }), 'huge.mrc'), /exceed the limit/);
    expectError(() => readMrc(buildMrc({ crs: [-3, 4, 2], mode: 2, values: stored }), 'neg.mrc'), /positive integer/);
    expect(performance.now() - t0).toBeLessThan(1000);
  });
});

describe('OpenDX', () => {
  const dims: [number, number, number] = [2, 3, 4];
  const f = (x: number, y: number, z: number) => x * 100 + y * 10 + z + 0.5;

  it('transposes z-fastest data to x fastest, reads origin and deltas', () => {
    const v = readDx(new TextEncoder().encode(buildDx(dims, f)), 'p.dx');
    expect(v.dims).toEqual(dims);
    expect(v.dtype).toBe('float32');
    expect(v.origin).toEqual([1, 2, 3]);
    expect(v.spacing).toEqual([0.5, 0.25, 2]);
    for (let z = 0; z < 4; z++) for (let y = 0; y < 3; y++) for (let x = 0; x < 2; x++) expect(v.data[idx(dims, x, y, z)]).toBe(f(x, y, z));
    // 'items N follows' without 'data', exponents and signs
    const alt = buildDx([1, 1, 2], (_x, _y, z) => (z === 0 ? -1.5e-3 : 2.5e2), { header: 'object 3 class array type double rank 0 items 2 follows' });
    expect(Array.from(readVolume(new TextEncoder().encode(alt), 'alt.dx').data)).toEqual([Math.fround(-1.5e-3), 250]);
  });

  it('errors: items mismatch, truncated data, extra data, skewed deltas, binary, absurd counts', () => {
    const enc = (s: string) => new TextEncoder().encode(s);
    expectError(() => readDx(enc(buildDx(dims, f, { items: 23 })), 'a.dx'), /items 23 != counts 2x3x4 = 24/);
    expectError(() => readDx(enc(buildDx(dims, f, { drop: 2 })), 'b.dx'), /value 23 of 24 is missing/);
    expectError(() => readDx(enc(buildDx(dims, f).replace('attribute "dep"', '7 8\nattribute "dep"')), 'c.dx'), /more than items = 24/);
    expectError(() => readDx(enc(buildDx(dims, f, { delta: [[0.5, 0.1, 0], [0, 1, 0], [0, 0, 1]] })), 'd.dx'), /non-axis-aligned/);
    expectError(() => readDx(enc(buildDx(dims, f, { header: 'object 3 class array type double rank 0 items 24 binary data follows' })), 'e.dx'), /binary or detached/);
    const huge = 'object 1 class gridpositions counts 1000000 1000000 1000000\norigin 0 0 0\ndelta 1 0 0\ndelta 0 1 0\ndelta 0 0 1\nobject 3 class array type double rank 0 items 1000000000000000000 data follows\n0 0 0\n';
    expectError(() => readDx(enc(huge), 'f.dx'), /exceed the limit/);
    expectError(() => readDx(enc('# nothing\n'), 'g.dx'), /no "data follows"/);
  });
});

describe('NRRD', () => {
  const values = seq(24, (i) => i * 300 - 3000);
  const base = { type: 'short', dimension: '3', sizes: '4 3 2', spacings: '1 2 3' };

  it('raw little and big endian, gzip, ascii, space directions and origin', () => {
    const le = readNrrd(buildNrrd({ ...base, endian: 'little', encoding: 'raw' }, sampleBytes(values, 'int16')), 'a.nrrd');
    expect(le.dims).toEqual([4, 3, 2]);
    expect(le.dtype).toBe('int16');
    expect(Array.from(le.data)).toEqual(values);
    expect(le.spacing).toEqual([1, 2, 3]);
    const be = readNrrd(buildNrrd({ ...base, endian: 'big', encoding: 'raw' }, sampleBytes(values, 'int16', true)), 'b.nrrd');
    expect(Array.from(be.data)).toEqual(values);
    const gz = readVolume(buildNrrd({ ...base, endian: 'little', encoding: 'gzip' }, sampleBytes(values, 'int16'), { gzip: true }), 'c.nrrd');
    expect(Array.from(gz.data)).toEqual(values);
    const asc = readNrrd(buildNrrd({ type: 'float', dimension: '3', sizes: '4 3 2', encoding: 'ascii', 'space directions': '(0.5,0,0) (0,0.5,0) (0,0,4)', 'space origin': '(1,-2,3)' }, values.join(' ') + '\n'), 'd.nrrd');
    expect(Array.from(asc.data)).toEqual(values);
    expect(asc.spacing).toEqual([0.5, 0.5, 4]);
    expect(asc.origin).toEqual([1, -2, 3]);
    const u8 = readNrrd(buildNrrd({ type: 'uchar', dimension: '3', sizes: '4 3 2', encoding: 'raw' }, Uint8Array.from(seq(24))), 'e.nrrd');
    expect(u8.dtype).toBe('uint8');
    const dbl = new Uint8Array(24 * 8);
    values.forEach((v, i) => new DataView(dbl.buffer).setFloat64(8 * i, v / 7, true));
    const f = readNrrd(buildNrrd({ type: 'double', dimension: '3', sizes: '4 3 2', endian: 'little', encoding: 'raw' }, dbl), 'f.nrrd');
    expect(f.dtype).toBe('float32');
    expect(f.data[5]).toBe(Math.fround(values[5]! / 7));
  });

  it('detached data file (.nhdr)', () => {
    const head = new TextEncoder().encode('NRRD0004\ntype: uint16\ndimension: 3\nsizes: 4 3 2\nendian: big\nencoding: raw\ndata file: d.raw\n');
    expectError(() => readNrrd(head, 'h.nhdr'), /detached NRRD data file "d.raw" was not provided/);
    const v = readNrrd(head, 'h.nhdr', { detached: sampleBytes(seq(24, (i) => i * 7), 'uint16', true) });
    expect(Array.from(v.data)).toEqual(seq(24, (i) => i * 7));
  });

  it('errors: magic, type, dimension, encoding, endian, size mismatch, absurd sizes', () => {
    const data = sampleBytes(values, 'int16');
    expectError(() => readNrrd(new TextEncoder().encode('NRRX0004\n\n'), 'a.nrrd'), /not a NRRD file/);
    expectError(() => readNrrd(buildNrrd({ ...base, type: 'complex', endian: 'little', encoding: 'raw' }, data), 'b.nrrd'), /unsupported or missing NRRD type "complex"/);
    expectError(() => readNrrd(buildNrrd({ ...base, dimension: '2', sizes: '4 6', endian: 'little', encoding: 'raw' }, data), 'c.nrrd'), /only 3-dimensional/);
    expectError(() => readNrrd(buildNrrd({ ...base, endian: 'little', encoding: 'bzip2' }, data), 'd.nrrd'), /unsupported NRRD encoding "bzip2"/);
    expectError(() => readNrrd(buildNrrd({ ...base, encoding: 'raw' }, data), 'e.nrrd'), /endian field missing/);
    expectError(() => readNrrd(buildNrrd({ ...base, endian: 'little', encoding: 'raw' }, data.subarray(0, 47)), 'f.nrrd'), /size mismatch: 4x3x2 int16 needs 48 bytes, the data has 47/);
    expectError(() => readNrrd(buildNrrd({ ...base, endian: 'little', encoding: 'gzip' }, data.subarray(0, 40), { gzip: true }), 'g.nrrd'), /gzip holds 40 bytes but the dimensions and type need 48/);
    expectError(() => readNrrd(buildNrrd({ ...base, sizes: '1000000 1000000 1000000', endian: 'little', encoding: 'raw' }, data), 'h.nrrd'), /exceed the limit/);
    expectError(() => readNrrd(buildNrrd({ ...base, endian: 'little', encoding: 'raw', 'space directions': '(1,1,0) (0,1,0) (0,0,1)' }, data), 'i.nrrd'), /non-axis-aligned/);
  });
});

describe('readVolume dispatch', () => {
  it('maps extensions to formats and sniffs unknown names', () => {
    expect(['a.raw', 'a.raw.gz', 'a.mrc', 'a.MAP', 'a.ccp4.gz', 'a.dx', 'a.dx.gz', 'a.nrrd', 'a.nhdr', 'a.pdb', 'a.nhdr.gz', 'raw'].map(volumeFormatOf)).toEqual([
      'raw', 'raw', 'mrc', 'mrc', 'mrc', 'dx', 'dx', 'nrrd', 'nrrd', null, null, null,
    ]);
    const mrc = buildMrc({ crs: [2, 2, 2], mode: 2, values: seq(8) });
    expect(readVolume(mrc, 'no-extension').format).toBe('mrc');
    expect(readVolume(new TextEncoder().encode(buildDx([2, 2, 2], () => 1)), 'grid.txt').format).toBe('dx');
    expect(readVolume(gzipSync(new TextEncoder().encode(buildDx([2, 2, 2], () => 1))), 'grid.dx.gz').dims).toEqual([2, 2, 2]);
    expectError(() => readVolume(new Uint8Array(100), 'mystery.bin'), /unknown volume format/);
  });
});
