import { beforeAll, describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  CodecError,
  MESH_VERTEX_LAYOUT,
  decodeBrick,
  decodeBrickAsync,
  decodeMesh,
  encodeBrick1,
  encodeBrick2,
  encodeMesh,
  ensureSnappy,
  meshAttributes,
  type Brick1,
  type Brick2,
} from '../src/index.ts';

function codeOf(f: () => unknown): string {
  try {
    f();
  } catch (e) {
    if (e instanceof CodecError) return e.code;
    throw e;
  }
  return 'no error';
}

beforeAll(async () => {
  await ensureSnappy();
});

describe('mesh message', () => {
  const positions = new Float32Array([0, 0, 0, 2, 0, 0, 0, 3, 0, 0, 0, 4]);
  const normals = new Float32Array([0, 0, 1, 1, 0, 0, 0, -1, 0, 0.48, -0.6, -0.64]);
  const colors = new Uint8Array([10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120]);

  it('drawElements (u16 and u32) and drawArrays variants round-trip; vertex block is a view', () => {
    for (const indices of [new Uint16Array([0, 1, 2, 0, 2, 3]), new Uint32Array([0, 1, 2, 0, 2, 3]), undefined]) {
      const bytes = encodeMesh({ positions, normals, colors, indices });
      expect(bytes.length % 4).toBe(0);
      const m = decodeMesh(bytes);
      expect(m.vertexCount).toBe(4);
      expect(m.vertices.buffer).toBe(bytes.buffer);
      expect(m.vertices.byteOffset % 4).toBe(0);
      expect(m.vertices.length).toBe(4 * MESH_VERTEX_LAYOUT.stride);
      if (indices) {
        expect(Array.from(m.indices!)).toEqual(Array.from(indices));
        expect(m.indices).toBeInstanceOf(indices.constructor as typeof Uint16Array);
      } else expect(m.indices).toBeUndefined();
      const a = meshAttributes(m);
      for (let i = 0; i < 12; i++) {
        expect(Math.abs(a.positions[i]! - positions[i]!)).toBeLessThanOrEqual(4 / 65535);
        expect(Math.abs(a.normals[i]! - normals[i]!)).toBeLessThan(1e-4);
      }
      expect(Array.from(a.colors.filter((_, i) => i % 4 !== 3))).toEqual(Array.from(colors));
      expect(Array.from(a.colors.filter((_, i) => i % 4 === 3))).toEqual([255, 255, 255, 255]);
    }
  });

  it('property: random meshes round-trip within quantization error; octahedral normals stay within 1e-4', () => {
    const unit = fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true })).filter(([x, y, z]) => Math.hypot(x, y, z) > 0.1);
    fc.assert(
      fc.property(fc.array(fc.tuple(fc.float({ min: -100, max: 100, noNaN: true }), fc.float({ min: -100, max: 100, noNaN: true }), fc.float({ min: -100, max: 100, noNaN: true }), unit), { minLength: 1, maxLength: 50 }), (vs) => {
        const p = new Float32Array(vs.flatMap((v) => [v[0], v[1], v[2]]));
        const n = new Float32Array(vs.flatMap(([, , , u]) => { const l = Math.hypot(...u); return [u[0] / l, u[1] / l, u[2] / l]; }));
        const idx = new Uint32Array(vs.length * 3).map((_, i) => i % vs.length);
        const m = decodeMesh(encodeMesh({ positions: p, normals: n, indices: idx }));
        const a = meshAttributes(m);
        for (let i = 0; i < p.length; i++) {
          const ext = m.bboxMax[i % 3]! - m.bboxMin[i % 3]!;
          if (Math.abs(a.positions[i]! - p[i]!) > ext / 65535 / 2 + 1e-4) return false;
          if (Math.abs(a.normals[i]! - n[i]!) > 1e-4) return false;
        }
        return true;
      }),
      { numRuns: 200 },
    );
  });

  it('typed errors: index outside the vertices, unknown stride, truncated', () => {
    const bytes = encodeMesh({ positions, indices: new Uint16Array([0, 1, 3]) });
    const b = bytes.slice();
    new DataView(b.buffer).setUint16(80 + 64 + 2, 9, true);
    expect(codeOf(() => decodeMesh(b))).toBe('out-of-bounds');
    const s = bytes.slice();
    s[28] = 20;
    expect(codeOf(() => decodeMesh(s))).toBe('unknown-codec');
    const v = bytes.slice();
    new DataView(v.buffer).setUint32(16, 0x20000000, true);
    expect(codeOf(() => decodeMesh(v))).toBe('out-of-bounds');
    expect(codeOf(() => decodeMesh(bytes.subarray(0, 40)))).toBe('truncated');
    expect(codeOf(() => encodeMesh({ positions, indices: new Uint16Array([4]) }))).toBe('invalid');
  });
});

describe('brick message', () => {
  const voxels = new Uint8Array(8 * 8 * 8).map((_, i) => (i * 37) & 255);

  it('format 1 is Figure 6.2: voxels then 3 × u8 brick id and u8 level', () => {
    const bytes = encodeBrick1({ data: voxels, brick: [3, 4, 5], level: 2 });
    expect(bytes.length).toBe(24 + 512 + 4);
    expect(Array.from(bytes.subarray(24 + 512, 24 + 516))).toEqual([3, 4, 5, 2]);
    expect(Array.from(bytes.subarray(24, 32))).toEqual(Array.from(voxels.subarray(0, 8)));
    for (const snappy of [false, true]) {
      const d = decodeBrick(encodeBrick1({ data: voxels, brick: [3, 4, 5], level: 2 }, { snappy })) as Brick1;
      expect(d).toMatchObject({ format: 1, brick: [3, 4, 5], level: 2 });
      expect(d.data).toEqual(voxels);
    }
    expect(codeOf(() => encodeBrick1({ data: voxels, brick: [256, 0, 0], level: 0 }))).toBe('invalid');
  });

  it('format 2 round-trips every data type, raw as a view, Snappy optional', () => {
    const dims = [4, 3, 2];
    const arrays = [
      new Uint8Array(24).map((_, i) => i),
      new Int8Array(24).map((_, i) => i - 12),
      new Uint16Array(24).map((_, i) => i * 1000),
      new Int16Array(24).map((_, i) => (i - 12) * 1000),
      new Float32Array(24).map((_, i) => Math.sin(i)),
    ];
    for (const data of arrays) {
      for (const snappy of [false, true]) {
        const bytes = encodeBrick2({ brick: [1000, 2, 65535], level: 3, dims, data }, { snappy });
        const d = decodeBrick(bytes) as Brick2;
        expect(d).toMatchObject({ format: 2, brick: [1000, 2, 65535], level: 3, dims: [4, 3, 2], codec: snappy ? 'snappy' : 'raw' });
        expect(d.data).toEqual(data);
        if (!snappy) expect(d.data.buffer).toBe(bytes.buffer);
      }
    }
  });

  it('property: random bricks round-trip; corruptions give CodecError only', () => {
    fc.assert(
      fc.property(fc.uint8Array({ minLength: 0, maxLength: 300 }), fc.boolean(), fc.nat(), fc.nat(255), (data, snappy, at, val) => {
        const bytes = encodeBrick2({ brick: [1, 2, 3], level: 0, dims: [data.length, 1, 1], data }, { snappy });
        expect((decodeBrick(bytes) as Brick2).data).toEqual(data);
        const b = bytes.slice();
        b[at % b.length] = val;
        try {
          decodeBrick(b);
        } catch (e) {
          if (!(e instanceof CodecError)) throw e;
        }
      }),
      { numRuns: 300 },
    );
  });

  it('typed errors', () => {
    const bytes = encodeBrick2({ brick: [0, 0, 0], level: 0, dims: [2, 2, 2], data: new Float32Array(8) });
    const t = bytes.slice();
    t[23] = 42;
    expect(codeOf(() => decodeBrick(t))).toBe('unknown-codec');
    const c = bytes.slice();
    c[30] = 7;
    expect(codeOf(() => decodeBrick(c))).toBe('unknown-codec');
    const d = bytes.slice();
    new DataView(d.buffer).setUint16(24, 65535, true);
    expect(codeOf(() => decodeBrick(d))).toBe('out-of-bounds');
    expect(codeOf(() => decodeBrick(bytes.subarray(0, bytes.length - 1)))).toBe('truncated');
  });

  it('decodeBrickAsync', async () => {
    const d = await decodeBrickAsync(encodeBrick1({ data: voxels, brick: [0, 1, 2], level: 0 }, { snappy: true }));
    expect(d.format).toBe(1);
  });
});
