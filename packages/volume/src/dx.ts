/**
 * OpenDX scalar fields on a regular grid (the APBS/PDB2PQR layout), ASCII data only:
 *
 *   # comments
 *   object 1 class gridpositions counts NX NY NZ
 *   origin OX OY OZ
 *   delta DX 0 0
 *   delta 0 DY 0
 *   delta 0 0 DZ
 *   object 2 class gridconnections counts NX NY NZ
 *   object 3 class array type double rank 0 items N data follows   ('data' optional)
 *   v v v ...                    N numbers, the LAST index (z) fastest
 *   attribute "dep" string "positions"
 *   ...
 *
 * The data is transposed to x fastest and stored as float32. Axis-aligned deltas only (one
 * non-zero component each, in x, y, z order); binary/detached data ('data file', 'binary') refused.
 */
import { checkDims, DEFAULT_MAX_VOXELS, makeVolume, VolumeError, type Vec3, type Volume } from './model.ts';
import { baseName } from './raw.ts';
import { TextCursor } from './text-scan.ts';

export interface DxOptions {
  maxVoxels?: number;
}

export function readDx(bytes: Uint8Array, fileName: string, opts: DxOptions = {}): Volume {
  const cur = new TextCursor(bytes);
  let counts: Vec3 | undefined;
  let origin: Vec3 = [0, 0, 0];
  const deltas: number[][] = [];
  let items: number | undefined;
  let lineNo = 0;
  const fail = (what: string): never => {
    throw new VolumeError(fileName, `line ${lineNo}: ${what}`);
  };
  const nums = (words: string[], from: number, count: number): number[] => {
    const out = words.slice(from, from + count).map(Number);
    if (out.length !== count || out.some((v) => !Number.isFinite(v))) fail(`expected ${count} numbers`);
    return out;
  };
  for (;;) {
    const line = cur.line();
    if (line === null) fail('no "data follows" array found');
    lineNo++;
    const t = line!.trim();
    if (t === '' || t.startsWith('#')) continue;
    const w = t.split(/\s+/);
    if (w[0] === 'object' && t.includes('class gridpositions')) {
      const k = w.indexOf('counts');
      if (k < 0) fail('gridpositions without counts');
      const c = nums(w, k + 1, 3);
      if (w.length > k + 4) fail(`only 3-dimensional grids are supported (counts ${w.slice(k + 1).join(' ')})`);
      counts = [c[0]!, c[1]!, c[2]!];
      checkDims(fileName, counts, opts.maxVoxels ?? DEFAULT_MAX_VOXELS);
    } else if (w[0] === 'origin') {
      const o = nums(w, 1, 3);
      origin = [o[0]!, o[1]!, o[2]!];
    } else if (w[0] === 'delta') {
      deltas.push(nums(w, 1, 3));
    } else if (w[0] === 'object' && t.includes('class array')) {
      if (/\bbinary\b|\bieee\b|data file/.test(t)) fail('binary or detached DX data is not supported (ASCII "data follows" only)');
      if (!/\bfollows\b/.test(t)) fail('array without "data follows"');
      const k = w.indexOf('items');
      if (k < 0) fail('array without items');
      items = nums(w, k + 1, 1)[0];
      const r = w.indexOf('rank');
      if (r >= 0 && w[r + 1] !== '0') fail(`only scalar arrays (rank 0) are supported, got rank ${w[r + 1]}`);
      break;
    }
  }
  if (counts === undefined) fail('no gridpositions counts before the data');
  const dims = counts!;
  const n = dims[0] * dims[1] * dims[2];
  if (items !== n) fail(`items ${items} != counts ${dims.join('x')} = ${n}`);
  if (deltas.length !== 3) fail(`expected 3 delta lines, got ${deltas.length}`);
  const spacing: Vec3 = [0, 0, 0];
  for (let a = 0; a < 3; a++) {
    const d = deltas[a]!;
    for (let b = 0; b < 3; b++) if (b !== a && d[b] !== 0) fail('non-axis-aligned grid deltas are not supported');
    if (!(d[a]! > 0)) fail(`delta ${a + 1} must be positive along its axis`);
    spacing[a] = d[a]!;
  }
  // Data: N numbers, z fastest in the file → x fastest in the model.
  const [nx, ny, nz] = dims;
  const data = new Float32Array(n);
  const sxy = nx * ny;
  let i = 0;
  for (let x = 0; x < nx; x++) {
    for (let y = 0; y < ny; y++) {
      let d = x + nx * y;
      for (let z = 0; z < nz; z++, d += sxy, i++) {
        const v = cur.number();
        if (v === undefined) throw new VolumeError(fileName, `data truncated or malformed: value ${i + 1} of ${n} is missing or not a number`);
        data[d] = v;
      }
    }
  }
  const extra = cur.number();
  if (extra !== undefined) throw new VolumeError(fileName, `more than items = ${n} values in the data array`);
  return makeVolume({ name: baseName(fileName), format: 'dx', dims, dtype: 'float32', spacing, origin, data });
}
