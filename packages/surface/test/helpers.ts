/** Mesh measurements and small atom sets for the surface tests. */
import type { DensityAtoms } from '../src/index.ts';

export function atoms(list: readonly [number, number, number, number][]): DensityAtoms {
  return {
    x: Float32Array.from(list.map((a) => a[0])),
    y: Float32Array.from(list.map((a) => a[1])),
    z: Float32Array.from(list.map((a) => a[2])),
    radius: Float32Array.from(list.map((a) => a[3])),
  };
}

/** Deterministic PRNG (mulberry32). */
export function rng(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

export function randomAtoms(n: number, seed: number, extent = 8): DensityAtoms {
  const next = rng(seed);
  const list: [number, number, number, number][] = [];
  for (let i = 0; i < n; i++) list.push([next() * extent, next() * extent, next() * extent, 1 + next()]);
  return atoms(list);
}

/** Enclosed volume (divergence theorem; positive for outward winding) and area of a triangle mesh. */
export function volumeAndArea(p: Float32Array, idx: ArrayLike<number>): { volume: number; area: number } {
  let volume = 0;
  let area = 0;
  for (let t = 0; t < idx.length; t += 3) {
    const a = 3 * idx[t]!;
    const b = 3 * idx[t + 1]!;
    const c = 3 * idx[t + 2]!;
    const [ax, ay, az] = [p[a]!, p[a + 1]!, p[a + 2]!];
    const [ux, uy, uz] = [p[b]! - ax, p[b + 1]! - ay, p[b + 2]! - az];
    const [vx, vy, vz] = [p[c]! - ax, p[c + 1]! - ay, p[c + 2]! - az];
    const nx = uy * vz - uz * vy;
    const ny = uz * vx - ux * vz;
    const nz = ux * vy - uy * vx;
    area += Math.hypot(nx, ny, nz) / 2;
    // signed volume of tetrahedron (origin, a, b, c)
    volume += (ax * nx + ay * ny + az * nz) / 6;
  }
  return { volume, area };
}

/** Directed-edge counts: a closed, consistently oriented manifold has every directed edge once and its reverse once. */
export function edgeReport(idx: ArrayLike<number>): { undirectedNotTwice: number; directedRepeated: number; unpaired: number; degenerate: number } {
  const directed = new Map<string, number>();
  let degenerate = 0;
  for (let t = 0; t < idx.length; t += 3) {
    const tri = [idx[t]!, idx[t + 1]!, idx[t + 2]!];
    if (tri[0] === tri[1] || tri[1] === tri[2] || tri[0] === tri[2]) degenerate++;
    for (let e = 0; e < 3; e++) {
      const key = `${tri[e]}>${tri[(e + 1) % 3]}`;
      directed.set(key, (directed.get(key) ?? 0) + 1);
    }
  }
  let directedRepeated = 0;
  let unpaired = 0;
  const undirected = new Map<string, number>();
  for (const [key, n] of directed) {
    if (n !== 1) directedRepeated++;
    const [a, b] = key.split('>').map(Number) as [number, number];
    if (!directed.has(`${b}>${a}`)) unpaired++;
    const u = a < b ? `${a}-${b}` : `${b}-${a}`;
    undirected.set(u, (undirected.get(u) ?? 0) + n);
  }
  let undirectedNotTwice = 0;
  for (const n of undirected.values()) if (n !== 2) undirectedNotTwice++;
  return { undirectedNotTwice, directedRepeated, unpaired, degenerate };
}

/** Number of connected components of the mesh (by shared vertices). */
export function components(vertexCount: number, idx: ArrayLike<number>): number {
  const parent = Int32Array.from({ length: vertexCount }, (_, i) => i);
  const find = (a: number): number => {
    while (parent[a] !== a) a = parent[a] = parent[parent[a]!]!;
    return a;
  };
  const used = new Uint8Array(vertexCount);
  for (let t = 0; t < idx.length; t += 3) {
    for (let e = 0; e < 3; e++) {
      used[idx[t + e]!] = 1;
      parent[find(idx[t + e]!)] = find(idx[t + ((e + 1) % 3)]!);
    }
  }
  const roots = new Set<number>();
  for (let v = 0; v < vertexCount; v++) if (used[v]) roots.add(find(v));
  return roots.size;
}
