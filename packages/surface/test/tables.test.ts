import { describe, expect, it } from 'vitest';
import { EDGE_AXIS, EDGE_CORNERS, TRI_EDGES, TRI_OFFSETS } from '../src/index.ts';

describe('marching-cubes tables', () => {
  it('have 12 axis-aligned edges', () => {
    expect(EDGE_CORNERS.length).toBe(12);
    for (let e = 0; e < 12; e++) {
      const [a, b] = EDGE_CORNERS[e]!;
      expect(b - a).toBe(1 << EDGE_AXIS[e]!);
      expect(a & (1 << EDGE_AXIS[e]!)).toBe(0);
    }
  });

  it('use exactly the crossed edges of every configuration', () => {
    for (let config = 0; config < 256; config++) {
      const crossed = new Set<number>();
      for (let e = 0; e < 12; e++) {
        const [a, b] = EDGE_CORNERS[e]!;
        if (((config >> a) & 1) !== ((config >> b) & 1)) crossed.add(e);
      }
      const used = new Set(TRI_EDGES.subarray(TRI_OFFSETS[config]!, TRI_OFFSETS[config + 1]!));
      expect([...used].sort((x, y) => x - y)).toEqual([...crossed].sort((x, y) => x - y));
      expect((TRI_OFFSETS[config + 1]! - TRI_OFFSETS[config]!) % 3).toBe(0);
    }
    expect(TRI_OFFSETS[0]).toBe(0);
    expect(TRI_OFFSETS[1]).toBe(0);
    expect(TRI_OFFSETS[256]! - TRI_OFFSETS[255]!).toBe(0);
  });

  it('triangulate each configuration as a surface with boundary only on the cube faces', () => {
    // inside one cube every triangle edge between two edge points is either on a cube face (used
    // once: the neighbour cube continues it) or interior to the cube (used twice, opposite ways)
    const faceOf = (e: number) =>
      [0, 1, 2].flatMap((axis) => [0, 1].filter((side) => EDGE_CORNERS[e]!.every((c) => ((c >> axis) & 1) === side)).map((side) => axis * 2 + side));
    for (let config = 1; config < 255; config++) {
      const count = new Map<string, number>();
      const tri = TRI_EDGES.subarray(TRI_OFFSETS[config]!, TRI_OFFSETS[config + 1]!);
      for (let t = 0; t < tri.length; t += 3) {
        for (let k = 0; k < 3; k++) {
          const key = `${tri[t + k]}>${tri[t + ((k + 1) % 3)]}`;
          count.set(key, (count.get(key) ?? 0) + 1);
        }
      }
      for (const [key, n] of count) {
        expect(n).toBe(1);
        const [a, b] = key.split('>').map(Number) as [number, number];
        const onFace = faceOf(a).some((f) => faceOf(b).includes(f));
        expect(count.has(`${b}>${a}`)).toBe(!onFace);
      }
    }
  });
});
