/**
 * The grid renderer's packed sphere layout (grid-textures.ts), built in pieces: one z-slab of
 * cells at a time, on whichever thread built that slab of the grid, then placed side by side in
 * the textures without a merge copy. Plain data in, plain data out: no WebGL here, so a worker
 * can pack while the page waits.
 *
 * Per atom two words (sphereWords): (qx | qy << 16, qz | qr << 16), the scene's u16 quantized
 * position and the radius quantized to 16 bits of the largest radius. A packed slab (packCells):
 *   cells     2 u32 per cell of the slab: non-empty: first pair in the slab's own `spheres`, count;
 *             empty: 0, 0 (the empty-space codes are written later, over the whole grid)
 *   spheres   4 u32 per pair: two spheres of two words each (a cell's list padded to an even
 *             length; the padding sphere is all zero: radius 0, never hit)
 *   atomList  2 u32 per pair: the atom index of each entry (padding: 0)
 * A prepacked grid (assemblePrepacked) lists its slabs in z order, each at a pair base that is a
 * multiple of PAIR_BASE_ALIGN, so that every slab starts at the beginning of a texture row for any
 * texture width up to 4096; its non-empty cells' first pairs are global (base added) and its empty
 * cells hold the eight octant distance codes (empty-space-wasm.ts octantDistanceCodes).
 */

/** Pair bases of a prepacked grid's slabs are multiples of this (a texture row of any width ≤ 4096). */
export const PAIR_BASE_ALIGN = 4096;

export interface SphereWords {
  /** 2 u32 per atom. */
  words: Uint32Array;
  /** Radius = stored u16 × radiusScale. */
  radiusScale: number;
}

export interface PackedCells {
  /** 2 per cell: non-empty: first pair, count; empty: 0, 0 until codes are written. */
  cells: Uint32Array;
  /** 4 words per pair. */
  spheres: Uint32Array;
  /** 2 atom indices per pair. */
  atomList: Uint32Array;
  pairs: number;
}

/** A packed z-slab of the grid (cells k0 ≤ iz < k1), pairs counted from the slab's start. */
export interface SlabCells extends PackedCells {
  k0: number;
  k1: number;
}

export interface PackedSlab extends SlabCells {
  /** First pair of this slab in the textures (a multiple of PAIR_BASE_ALIGN). */
  pairBase: number;
}

export interface PrepackedGrid {
  radiusScale: number;
  slabs: PackedSlab[];
  /** True when the empty cells hold octant distance codes (false: chessboard, replicated). */
  octant: boolean;
}

/** The packed words of every atom (see the file comment). */
export function sphereWords(positions: Uint16Array, radii: Float32Array): SphereWords {
  const n = radii.length;
  if (positions.length < 3 * n) throw new Error(`sphereWords: ${positions.length / 3} positions for ${n} radii`);
  let maxR = 0;
  for (let i = 0; i < n; i++) if (radii[i]! > maxR) maxR = radii[i]!;
  const words = new Uint32Array(2 * n);
  const toU16 = maxR > 0 ? 65535 / maxR : 0;
  for (let i = 0; i < n; i++) {
    const qr = Math.round(radii[i]! * toU16);
    words[2 * i] = (positions[3 * i]! | (positions[3 * i + 1]! << 16)) >>> 0;
    words[2 * i + 1] = (positions[3 * i + 2]! | (qr << 16)) >>> 0;
  }
  return { words, radiusScale: maxR > 0 ? maxR / 65535 : 0 };
}

/** Σ over the first nCells cells of ⌈count / 2⌉. */
export function pairCount(cells: Uint32Array, nCells: number): number {
  let pairs = 0;
  for (let c = 0; c < nCells; c++) pairs += (cells[2 * c + 1]! + 1) >>> 1;
  return pairs;
}

/**
 * Packs `nCells` cells given as (start into atomIndices, count) pairs: the layout of the file
 * comment with pairs counted from 0. Throws when a cell's list runs past atomIndices or names an
 * atom without words.
 */
export function packCells(cells: Uint32Array, atomIndices: Uint32Array, nCells: number, words: Uint32Array, pairs = pairCount(cells, nCells)): PackedCells {
  if (cells.length < 2 * nCells) throw new Error(`packCells: ${cells.length / 2} cells given, ${nCells} expected`);
  const atoms = words.length >>> 1;
  const out = new Uint32Array(2 * nCells);
  const spheres = new Uint32Array(4 * pairs);
  const atomList = new Uint32Array(2 * pairs);
  let pair = 0;
  for (let c = 0; c < nCells; c++) {
    const count = cells[2 * c + 1]!;
    if (count === 0) continue;
    const start = cells[2 * c]!;
    if (start + count > atomIndices.length) throw new Error(`packCells: cell ${c} lists atoms ${start}..${start + count - 1}, the list has ${atomIndices.length}`);
    out[2 * c] = pair;
    out[2 * c + 1] = count;
    const e0 = 2 * pair;
    for (let k = 0; k < count; k++) {
      const a = atomIndices[start + k]!;
      if (a >= atoms) throw new Error(`packCells: cell ${c} lists atom ${a}, there are ${atoms}`);
      atomList[e0 + k] = a;
      spheres[2 * (e0 + k)] = words[2 * a]!;
      spheres[2 * (e0 + k) + 1] = words[2 * a + 1]!;
    }
    pair += (count + 1) >>> 1;
  }
  if (pair !== pairs) throw new Error(`packCells: ${pair} pairs packed, ${pairs} expected`);
  return { cells: out, spheres, atomList, pairs };
}

/**
 * packCells of one grid slab (z cells k0 ≤ iz < k1, its cells against its own atom list, as
 * @vizstream/grid buildGridSlab gives them); `layer` = nx · ny.
 */
export function packSlab(slab: { k0: number; k1: number; cells: Uint32Array; atomIndices: Uint32Array }, layer: number, words: Uint32Array): SlabCells {
  return { ...packCells(slab.cells, slab.atomIndices, layer * (slab.k1 - slab.k0), words), k0: slab.k0, k1: slab.k1 };
}

/** The sphere pairs of one placed slab: what stagePairs (grid-textures.ts) uploads ahead of the cells. */
export interface PlacedPairs {
  pairBase: number;
  pairs: number;
  spheres: Uint32Array;
  atomList: Uint32Array;
}

/** The pair base of each slab (z order) as assemblePrepacked places them: each a multiple of PAIR_BASE_ALIGN after the previous slab's pairs. */
export function pairBases(slabs: readonly { pairs: number }[]): number[] {
  const bases: number[] = [];
  let base = 0;
  for (const s of slabs) {
    bases.push(base);
    base += Math.ceil(s.pairs / PAIR_BASE_ALIGN) * PAIR_BASE_ALIGN;
  }
  return bases;
}

/** The slabs' sphere pairs at their pair bases (the arrays are shared, not copied). */
export function placedPairs(slabs: readonly SlabCells[]): PlacedPairs[] {
  const bases = pairBases(slabs);
  return slabs.map((s, i) => ({ pairBase: bases[i]!, pairs: s.pairs, spheres: s.spheres, atomList: s.atomList }));
}

/**
 * Places packed slabs (z order, covering 0..nz) at aligned pair bases (pairBases), makes their first pairs
 * global and writes each empty cell's distance codes from `codes` (one u32 per cell of the whole
 * grid, x fastest). The slabs' cell arrays are changed in place.
 */
export function assemblePrepacked(dims: readonly [number, number, number], slabs: SlabCells[], codes: Uint32Array, radiusScale: number, octant: boolean): PrepackedGrid {
  const [nx, ny, nz] = dims;
  const layer = nx * ny;
  if (codes.length < layer * nz) throw new Error(`assemblePrepacked: ${codes.length} codes for ${layer * nz} cells`);
  const bases = pairBases(slabs);
  let k = 0;
  const placed: PackedSlab[] = [];
  for (const [i, s] of slabs.entries()) {
    const base = bases[i]!;
    if (s.k0 !== k || s.k1 <= s.k0 || s.cells.length !== 2 * layer * (s.k1 - s.k0)) {
      throw new Error(`assemblePrepacked: slab ${s.k0}..${s.k1} (${s.cells.length / 2} cells) does not continue at z cell ${k} of ${nx}×${ny}×${nz}`);
    }
    const cells = s.cells, at = layer * s.k0, n = layer * (s.k1 - s.k0);
    for (let c = 0; c < n; c++) {
      if (cells[2 * c + 1] === 0) cells[2 * c] = codes[at + c]!;
      else cells[2 * c] += base;
    }
    placed.push({ ...s, pairBase: base });
    k = s.k1;
  }
  if (k !== nz) throw new Error(`assemblePrepacked: the slabs end at z cell ${k}, the grid has ${nz}`);
  return { radiusScale, slabs: placed, octant };
}

/** Pairs spanned by a prepacked grid's textures (the last slab's base + its pairs). */
export function prepackedPairSpan(p: PrepackedGrid): number {
  const last = p.slabs[p.slabs.length - 1];
  return last ? last.pairBase + last.pairs : 0;
}

/**
 * Checks one slab's placed pairs (array lengths for its pair count, a base that is a multiple of
 * PAIR_BASE_ALIGN at or after `end`, where the previous slab's pairs end); returns where its own
 * pairs end. Throws an error starting with `what` that says what does not fit.
 */
export function checkPlacedPairs(s: PlacedPairs, end: number, what: string): number {
  if (!Number.isInteger(s.pairs) || s.pairs < 0 || s.spheres.length < 4 * s.pairs || s.atomList.length < 2 * s.pairs) {
    throw new Error(`${what}: ${s.pairs} pairs but ${s.spheres.length} sphere words and ${s.atomList.length} list entries`);
  }
  if (!Number.isInteger(s.pairBase) || s.pairBase % PAIR_BASE_ALIGN !== 0 || s.pairBase < end) {
    throw new Error(`${what} starts at pair ${s.pairBase}: not a multiple of ${PAIR_BASE_ALIGN} at or after ${end}`);
  }
  return s.pairBase + s.pairs;
}

/**
 * Checks a prepacked grid against the grid's dims (slabs in order and covering the grid, array
 * lengths, aligned and non-overlapping bases); throws an error that says what does not fit.
 */
export function validatePrepacked(p: PrepackedGrid, dims: readonly [number, number, number], who: string): void {
  const [nx, ny, nz] = dims;
  const layer = nx * ny;
  if (!(Number.isFinite(p.radiusScale) && p.radiusScale >= 0)) throw new Error(`${who}: prepacked grid has radius scale ${p.radiusScale}`);
  let k = 0, end = 0;
  for (const s of p.slabs) {
    const what = `${who}: prepacked slab ${s.k0}..${s.k1}`;
    if (s.k0 !== k || s.k1 <= s.k0) throw new Error(`${what} does not continue at z cell ${k} of ${nz}`);
    if (s.cells.length !== 2 * layer * (s.k1 - s.k0)) throw new Error(`${what} has ${s.cells.length / 2} cells, expected ${layer * (s.k1 - s.k0)}`);
    end = checkPlacedPairs(s, end, what);
    k = s.k1;
  }
  if (k !== nz) throw new Error(`${who}: the prepacked slabs end at z cell ${k}, the grid has ${nz}`);
}
