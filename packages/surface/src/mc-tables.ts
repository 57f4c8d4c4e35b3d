/**
 * Marching-cubes tables, generated once at load time from the algorithm rather than typed in.
 *
 * Cube corners: corner c sits at (c & 1, (c >> 1) & 1, (c >> 2) & 1). Edge e joins two corners that
 * differ in one axis: `EDGE_CORNERS[e] = [lower, upper]`, `EDGE_AXIS[e]`. A configuration has bit c
 * set when corner c is inside (density above the iso level).
 *
 * Generation, per configuration:
 * 1. On each of the 6 faces (corners walked counter-clockwise seen from outside the cube) the
 *    crossed edges alternate between "entering" (outside -> inside) and "leaving" crossings. Each
 *    entering crossing is joined to the next leaving one, which cuts the inside corners off
 *    separately on an ambiguous face. The rule depends only on the face's corners, and the cube on
 *    the other side of the face walks it the other way round and produces the same segments in the
 *    opposite direction, so neighbouring cubes always agree: the surface is closed and
 *    consistently oriented.
 * 2. Every crossed edge is "entering" on one of its faces and "leaving" on the other, so the
 *    directed segments chain into closed loops.
 * 3. Each loop is triangulated without a diagonal between two vertices on a common cube face (such
 *    a diagonal could be produced by the neighbour across that face too, and the edge would then be
 *    shared by four triangles); among those triangulations the one with the largest smallest angle
 *    (edge midpoints as vertices) is taken.
 * 4. The winding is fixed once so that triangles face outward (away from the inside corners).
 */

export const EDGE_CORNERS: ReadonlyArray<readonly [number, number]> = (() => {
  const out: [number, number][] = [];
  for (let axis = 0; axis < 3; axis++) {
    for (let c = 0; c < 8; c++) if ((c & (1 << axis)) === 0) out.push([c, c | (1 << axis)]);
  }
  return out;
})();
export const EDGE_AXIS: readonly number[] = EDGE_CORNERS.map(([a, b]) => Math.log2(b - a));

type V3 = [number, number, number];
const corner = (c: number): V3 => [c & 1, (c >> 1) & 1, (c >> 2) & 1];
const sub = (a: V3, b: V3): V3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const cross = (a: V3, b: V3): V3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const dot = (a: V3, b: V3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const midpoint = (e: number): V3 => {
  const [a, b] = EDGE_CORNERS[e]!;
  const p = corner(a);
  const q = corner(b);
  return [(p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2];
};

function edgeBetween(a: number, b: number): number {
  const e = EDGE_CORNERS.findIndex(([p, q]) => (p === a && q === b) || (p === b && q === a));
  if (e < 0) throw new Error(`corners ${a} and ${b} share no edge`);
  return e;
}

/** The 6 faces, corners counter-clockwise seen from outside. */
const FACES: number[][] = (() => {
  const out: number[][] = [];
  for (let axis = 0; axis < 3; axis++) {
    for (const side of [0, 1]) {
      const cs = [0, 1, 2, 3, 4, 5, 6, 7].filter((c) => ((c >> axis) & 1) === side);
      const normal: V3 = [0, 0, 0];
      normal[axis] = side === 1 ? 1 : -1;
      const u = (axis + 1) % 3;
      const v = (axis + 2) % 3;
      // angle around the face centre in the (u, v) plane; (u, v, axis) is right-handed
      const angle = (c: number) => Math.atan2(corner(c)[v] - 0.5, corner(c)[u] - 0.5);
      cs.sort((a, b) => angle(a) - angle(b)); // counter-clockwise seen from +axis
      if (side === 0) cs.reverse();
      out.push(cs);
    }
  }
  return out;
})();

const EDGE_FACES: number[][] = EDGE_CORNERS.map(([a, b]) =>
  FACES.map((f, i) => (f.includes(a) && f.includes(b) ? i : -1)).filter((i) => i >= 0),
);

function shareFace(e1: number, e2: number): boolean {
  return EDGE_FACES[e1]!.some((f) => EDGE_FACES[e2]!.includes(f));
}

/** Directed loops of crossed edges for a configuration. */
function loops(config: number): number[][] {
  const inside = (c: number) => ((config >> c) & 1) === 1;
  const next = new Map<number, number>();
  for (const face of FACES) {
    const crossings: { edge: number; entering: boolean }[] = [];
    for (let t = 0; t < 4; t++) {
      const a = face[t]!;
      const b = face[(t + 1) % 4]!;
      if (inside(a) !== inside(b)) crossings.push({ edge: edgeBetween(a, b), entering: inside(b) });
    }
    for (let t = 0; t < crossings.length; t++) {
      if (!crossings[t]!.entering) continue;
      for (let u = 1; u < crossings.length; u++) {
        const c = crossings[(t + u) % crossings.length]!;
        if (!c.entering) {
          next.set(crossings[t]!.edge, c.edge);
          break;
        }
      }
    }
  }
  const out: number[][] = [];
  const seen = new Set<number>();
  for (const start of next.keys()) {
    if (seen.has(start)) continue;
    const loop: number[] = [];
    for (let e = start; !seen.has(e); e = next.get(e)!) {
      seen.add(e);
      loop.push(e);
    }
    out.push(loop);
  }
  return out;
}

function minAngle(tri: readonly number[]): number {
  const p = tri.map(midpoint);
  let m = Math.PI;
  for (let i = 0; i < 3; i++) {
    const a = sub(p[(i + 1) % 3]!, p[i]!);
    const b = sub(p[(i + 2) % 3]!, p[i]!);
    const c = Math.sqrt(dot(cross(a, b), cross(a, b)));
    m = Math.min(m, Math.atan2(c, dot(a, b)));
  }
  return m;
}

type Triangulation = { tris: number[][]; score: number } | null;
const memo = new Map<string, Triangulation>();

/** Best triangulation of a polygon (vertex list in loop order) avoiding same-face diagonals; null if none. */
function triangulate(poly: readonly number[]): Triangulation {
  const key = poly.join(',');
  let hit = memo.get(key);
  if (hit === undefined) {
    hit = search(poly);
    memo.set(key, hit);
  }
  return hit;
}

function search(poly: readonly number[]): Triangulation {
  if (poly.length === 3) return { tris: [[poly[0]!, poly[1]!, poly[2]!]], score: minAngle(poly) };
  let best: Triangulation = null;
  const n = poly.length;
  const a = poly[0]!;
  const z = poly[n - 1]!;
  for (let k = 1; k < n - 1; k++) {
    const m = poly[k]!;
    if (k > 1 && shareFace(a, m)) continue;
    if (k < n - 2 && shareFace(m, z)) continue;
    const left = k > 1 ? triangulate(poly.slice(0, k + 1)) : { tris: [], score: Math.PI };
    const right = k < n - 2 ? triangulate(poly.slice(k)) : { tris: [], score: Math.PI };
    if (!left || !right) continue;
    const score = Math.min(left.score, right.score, minAngle([a, m, z]));
    if (!best || score > best.score) best = { tris: [...left.tris, [a, m, z], ...right.tris], score };
  }
  return best;
}

function generate(): { offsets: Uint16Array; edges: Uint8Array } {
  const perConfig: number[][][] = [];
  for (let config = 0; config < 256; config++) {
    const tris: number[][] = [];
    for (const loop of loops(config)) {
      const t = triangulate(loop);
      if (!t) throw new Error(`marching cubes: no valid triangulation for configuration ${config}`);
      tris.push(...t.tris);
    }
    perConfig.push(tris);
  }
  // Orientation: with only corner 0 inside the triangle must face away from corner 0.
  const [t0] = perConfig[1]!;
  const [p, q, r] = t0!.map(midpoint);
  const flip = dot(cross(sub(q!, p!), sub(r!, p!)), [1, 1, 1]) < 0;
  const offsets = new Uint16Array(257);
  const flat: number[] = [];
  for (let config = 0; config < 256; config++) {
    offsets[config] = flat.length;
    for (const [a, b, c] of perConfig[config]!) flat.push(...(flip ? [a!, c!, b!] : [a!, b!, c!]));
  }
  offsets[256] = flat.length;
  return { offsets, edges: Uint8Array.from(flat) };
}

const TABLES = generate();
/** Triangles of configuration c: edge triples `TRI_EDGES[TRI_OFFSETS[c] .. TRI_OFFSETS[c + 1])`. */
export const TRI_OFFSETS: Uint16Array = TABLES.offsets;
export const TRI_EDGES: Uint8Array = TABLES.edges;
