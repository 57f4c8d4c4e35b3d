/**
 * Builds the molecule message for one request (see docs/architecture.md and codec's
 * molecule-message.ts):
 *
 * * asymmetric unit: all atoms, one group with the identity operator;
 * * assembly without grid: the instance groups, atoms of each group contiguous; the quantization
 *   box is the union of every group's box under each of its operators (computed from the boxes,
 *   nothing materialized) and of the untransformed atoms themselves, so the sent positions always
 *   lie inside it;
 * * grid=1: the drawn atoms materialized (assembly expanded, bounded by maxExpandedAtoms), the
 *   uniform grid built here, one identity group.
 */
import { encodeMolecule, quantizePositions, quantizationStep, type MoleculeMessage } from '@vizstream/codec';
import { buildGrid, type GridStats } from '@vizstream/grid';
import type { Structure } from '@vizstream/structure';
import { gatherAttributes, gatherPositions } from './atom-attributes.ts';
import { boxOfPoints, boxOfRange, boxUnderOperators, emptyBox, isEmptyBox, unionInto, IDENTITY_OPERATOR, type Box } from './bbox.ts';
import { ASYM, instanceLayout, materialize, resolveAssembly } from './materialize.ts';
import type { PayloadQuery } from './query.ts';

export interface BuildOptions extends PayloadQuery {
  maxExpandedAtoms: number;
}

export interface BuiltMolecule {
  message: MoleculeMessage;
  /** Assembly actually sent ('0' = asymmetric unit). */
  assembly: string;
  /** Atoms drawn (after operators). */
  drawnAtoms: number;
  gridStats?: GridStats;
}

const clock = () => performance.now();

function finiteBox(b: Box): Box {
  return isEmptyBox(b) ? { min: [0, 0, 0], max: [0, 0, 0] } : b;
}

export function identityGroup(count: number): { start: number; count: number; operators: Float32Array } {
  return { start: 0, count, operators: new Float32Array(IDENTITY_OPERATOR) };
}

export function buildMolecule(s: Structure, opts: BuildOptions): BuiltMolecule {
  const assembly = resolveAssembly(s, opts.assembly);
  if (opts.grid) return buildGridded(s, assembly, opts);
  if (assembly === ASYM) {
    const box = finiteBox(boxOfPoints(s.x, s.y, s.z));
    return {
      assembly,
      drawnAtoms: s.atomCount,
      message: {
        name: s.name,
        atomCount: s.atomCount,
        bboxMin: box.min,
        bboxMax: box.max,
        positions: quantizePositions(s.x, s.y, s.z, box.min, box.max),
        ...gatherAttributes(s),
        chainIds: s.authChainIds,
        groups: [identityGroup(s.atomCount)],
      },
    };
  }
  const layout = instanceLayout(s, assembly);
  const pos = gatherPositions(s, layout.order);
  const box = emptyBox();
  for (const g of layout.groups) {
    const local = boxOfRange(pos.x, pos.y, pos.z, g.start, g.count);
    unionInto(box, local);
    unionInto(box, boxUnderOperators(local, g.operators));
  }
  const b = finiteBox(box);
  return {
    assembly,
    drawnAtoms: layout.drawnAtoms,
    message: {
      name: s.name,
      atomCount: layout.order.length,
      bboxMin: b.min,
      bboxMax: b.max,
      positions: quantizePositions(pos.x, pos.y, pos.z, b.min, b.max),
      ...gatherAttributes(s, layout.order),
      chainIds: s.authChainIds,
      groups: layout.groups,
    },
  };
}

function buildGridded(s: Structure, assembly: string, opts: BuildOptions): BuiltMolecule {
  const m = materialize(s, assembly, opts.maxExpandedAtoms);
  const n = m.x.length;
  const attrs = gatherAttributes(s, m.source);
  const box = finiteBox(boxOfPoints(m.x, m.y, m.z));
  const positions = quantizePositions(m.x, m.y, m.z, box.min, box.max);
  const message: MoleculeMessage = {
    name: s.name,
    atomCount: n,
    bboxMin: box.min,
    bboxMax: box.max,
    positions,
    ...attrs,
    chainIds: s.authChainIds,
    groups: [identityGroup(n)],
  };
  if (n === 0) return { assembly, drawnAtoms: 0, message };
  // The renderer draws the dequantized positions: pad every radius by the worst-case rounding.
  const step = quantizationStep(box.min, box.max);
  const margin = (Math.max(step[0], step[1], step[2]) / 2) * Math.sqrt(3);
  const grid = buildGrid(m.x, m.y, m.z, attrs.radii, { density: opts.density, assign: opts.assign, margin });
  message.grid = { dims: grid.dims, origin: grid.origin, cellSize: grid.cellSize, cells: grid.cells, atomIndices: grid.atomIndices };
  return { assembly, drawnAtoms: n, message, gridStats: grid.stats };
}

export interface EncodedPayload {
  bytes: Uint8Array;
  assembly: string;
  atoms: number;
  payloadAtoms: number;
  /** Grid build time (0 without grid). */
  preprocessMs: number;
  /** Time to lay out, quantize, (expand, grid) and encode. */
  buildMs: number;
}

export function buildPayload(s: Structure, opts: BuildOptions): EncodedPayload {
  const t0 = clock();
  const built = buildMolecule(s, opts);
  const bytes = encodeMolecule(built.message);
  return {
    bytes,
    assembly: built.assembly,
    atoms: built.drawnAtoms,
    payloadAtoms: built.message.atomCount,
    preprocessMs: built.gridStats?.buildMs ?? 0,
    buildMs: clock() - t0,
  };
}
