import { describe, expect, it } from 'vitest';
import type { PlacedPairs, SceneData, StagedPairs } from '@vizstream/render';
import { StagedGridPairs } from '../src/staged-grid-pairs.ts';
import type { LoadedReply } from '../src/worker-protocol.ts';

/** A context stand-in that records deleted textures (the bookkeeping under test needs no drawing). */
function fakeStaged(): { staged: StagedPairs; deleted: unknown[] } {
  const deleted: unknown[] = [];
  const gl = { isContextLost: () => false, deleteTexture: (t: unknown) => deleted.push(t) } as unknown as WebGL2RenderingContext;
  const staged: StagedPairs = { gl, shift: 12, spheres: { name: 's' } as WebGLTexture, atomList: { name: 'a' } as WebGLTexture, layout: [[0, 2], [4096, 1]], adopted: false, released: false };
  return { staged, deleted };
}

function parts(): PlacedPairs[] {
  return [
    { pairBase: 0, pairs: 2, spheres: new Uint32Array(8).fill(1), atomList: new Uint32Array(4).fill(2) },
    { pairBase: 4096, pairs: 1, spheres: new Uint32Array(4).fill(3), atomList: new Uint32Array(2).fill(4) },
  ];
}

function reply(seq: number, slabs: number): LoadedReply {
  const scene = {
    atomCount: 0, bboxMin: [0, 0, 0], bboxMax: [1, 1, 1], positions: new Uint16Array(0), radii: new Float32Array(0), colors: new Uint8Array(0), groups: [],
    grid: {
      dims: [1, 1, slabs], origin: [0, 0, 0], cellSize: [1, 1, 1], cells: new Uint32Array(2 * slabs), atomIndices: new Uint32Array(0),
      prepacked: {
        radiusScale: 1, octant: true,
        slabs: Array.from({ length: slabs }, (_, k) => ({ k0: k, k1: k + 1, cells: new Uint32Array(2), spheres: new Uint32Array(0), atomList: new Uint32Array(0), pairs: k === 0 ? 2 : 1, pairBase: 4096 * k })),
      },
    },
  } as unknown as SceneData;
  return { type: 'loaded', seq, name: 'x', chainIds: [], color: 'element', scene, expanded: false, grid: null, timings: {} as LoadedReply['timings'] };
}

describe('StagedGridPairs', () => {
  it('puts the pairs sent ahead back into the reply\'s slabs and hands the staged textures to its grid', () => {
    const held = new StagedGridPairs();
    const { staged, deleted } = fakeStaged();
    const p = parts();
    held.receive({ type: 'grid-pairs', seq: 3, parts: p }, () => staged);
    const r = reply(3, 2);
    held.attach(r);
    const slabs = r.scene.grid!.prepacked!.slabs;
    expect(slabs[0]!.spheres).toBe(p[0]!.spheres);
    expect(slabs[1]!.atomList).toBe(p[1]!.atomList);
    expect(r.scene.grid!.stagedPairs).toBe(staged);
    // The grid took them over: dropping the load leaves the textures alone.
    staged.adopted = true;
    held.drop(3);
    expect(deleted).toEqual([]);
  });

  it('frees staged textures nobody took, once, and leaves other loads\' replies untouched', () => {
    const held = new StagedGridPairs();
    const a = fakeStaged();
    held.receive({ type: 'grid-pairs', seq: 1, parts: parts() }, () => a.staged);
    const other = reply(2, 2);
    held.attach(other);
    expect(other.scene.grid!.prepacked!.slabs[0]!.spheres.length).toBe(0);
    expect(other.scene.grid!.stagedPairs).toBeUndefined();
    held.dropAllBut(2);
    expect(a.deleted.length).toBe(2);
    held.drop(1);
    expect(a.deleted.length).toBe(2);
  });

  it('keeps the arrays when the renderer cannot stage them or staging throws, and refuses a slab count that does not match', () => {
    const held = new StagedGridPairs();
    held.receive({ type: 'grid-pairs', seq: 5, parts: parts() }, () => null);
    const r = reply(5, 2);
    held.attach(r);
    expect(r.scene.grid!.prepacked!.slabs[1]!.spheres.length).toBe(4);
    expect(r.scene.grid!.stagedPairs).toBeUndefined();
    const warn = console.warn;
    console.warn = () => {};
    try {
      held.receive({ type: 'grid-pairs', seq: 6, parts: parts() }, () => { throw new Error('bad base'); });
    } finally {
      console.warn = warn;
    }
    expect(() => held.attach(reply(6, 3))).toThrow(/2 parts sent ahead for 3 slabs/);
  });
});
