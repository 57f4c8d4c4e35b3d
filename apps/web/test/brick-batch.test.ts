/** The worker's batching (brick-batch.ts): batch sizes, priority order and holds, the URL, and cutting a streamed batch into messages. */
import { describe, expect, it } from 'vitest';
import { MAX_BATCH, MessageSplitter, batchSize, batchUrl, releaseAfter, takeBatch } from '../src/brick-batch.ts';
import type { BrickRef } from '../src/volume-meta.ts';

const ref = (level: number, x: number, y = 0, z = 0): BrickRef => ({ level, brick: [x, y, z], importance: 0 });

/** A fake message: the common header (byteLength at 12) and `n` payload bytes of value `fill`. */
function message(len: number, fill: number): Uint8Array {
  const m = new Uint8Array(len).fill(fill);
  m.set([0x56, 0x5a, 0x53, 0x4d, 5, 1, 1, 0, 0, 0, 0, 0]);
  new DataView(m.buffer).setUint32(12, len, true);
  return m;
}

describe('batch size and order', () => {
  it('about 4 M voxels per batch: 16 × 64³, 128 × 32³, 2 × 128³, one brick of 256³ and up', () => {
    expect(batchSize(64)).toBe(16);
    expect(batchSize(32)).toBe(128);
    expect(batchSize(128)).toBe(2);
    expect(batchSize(256)).toBe(1);
    expect(batchSize(512)).toBe(1);
    expect(batchSize(8)).toBe(MAX_BATCH);
  });

  it('a batch leaves the window once three quarters of its bricks are in; a single brick once read', () => {
    expect(releaseAfter(8)).toBe(6);
    expect(releaseAfter(64)).toBe(48);
    expect(releaseAfter(2)).toBe(2);
    expect(releaseAfter(1)).toBe(1);
  });

  it('takes the front of the queue in priority order, at most the size, at most what the hold allows', () => {
    const q = [ref(2, 0), ref(1, 0), ref(1, 1), ref(0, 3), ref(0, 1)];
    expect(takeBatch(q, 2, null)).toEqual([ref(2, 0), ref(1, 0)]);
    expect(takeBatch(q, 8, 1)).toEqual([ref(1, 1)]);
    expect(takeBatch(q, 8, 0)).toEqual([]);
    expect(takeBatch(q, 8, null)).toEqual([ref(0, 3), ref(0, 1)]);
    expect(q).toEqual([]);
  });

  it('shares the end of the queue out over `spread` requests', () => {
    const q = Array.from({ length: 20 }, (_, i) => ref(0, i));
    // 20 queued, 6 requests: at most ⌈20/6⌉ = 4 in this one although 16 would fit.
    expect(takeBatch(q, 16, null, 6).map((r) => r.brick[0])).toEqual([0, 1, 2, 3]);
    expect(takeBatch(q, 16, null, 6)).toHaveLength(3);
    expect(takeBatch(q, 2, null, 6)).toHaveLength(2);
    const big = Array.from({ length: 200 }, (_, i) => ref(0, i));
    expect(takeBatch(big, 16, null, 6)).toHaveLength(16);
    const one = [ref(0, 0)];
    expect(takeBatch(one, 16, null, 6)).toHaveLength(1);
  });
});

describe('batchUrl', () => {
  it('the bricks folder of the template, the list, then the template query (version)', () => {
    const u = batchUrl('bricks/{level}/{x}_{y}_{z}.bin?v=0123456789abcdef', 'http://h/api/volumes/a%2Fb/64-thesis/', [ref(1, 0), ref(0, 1, 2, 3)]);
    expect(u).toBe('http://h/api/volumes/a%2Fb/64-thesis/bricks?list=1/0_0_0,0/1_2_3&v=0123456789abcdef');
    expect(batchUrl('b/{level}/{x}_{y}_{z}.bin', 'http://h/p/', [ref(0, 0)])).toBe('http://h/p/b?list=0/0_0_0');
    expect(() => batchUrl('bricks/x.bin', 'http://h/', [ref(0, 0)])).toThrow(/no \{level\}/);
  });
});

describe('MessageSplitter', () => {
  const msgs = [message(40, 1), message(16, 2), message(1000, 3), message(24, 4)];
  const all = new Uint8Array(msgs.reduce((a, m) => a + m.length, 0));
  let o = 0;
  for (const m of msgs) {
    all.set(m, o);
    o += m.length;
  }

  for (const chunk of [1, 3, 16, 17, 999, all.length]) {
    it(`cuts a stream delivered in ${chunk}-byte chunks into the same messages, each in its own buffer`, () => {
      const s = new MessageSplitter(4096);
      const got: Uint8Array[] = [];
      for (let i = 0; i < all.length; i += chunk) got.push(...s.push(all.subarray(i, i + chunk)));
      expect(got.length).toBe(msgs.length);
      got.forEach((g, i) => {
        expect(g.byteOffset).toBe(0);
        expect(g.buffer.byteLength).toBe(msgs[i]!.length);
        expect(Buffer.from(g).equals(Buffer.from(msgs[i]!))).toBe(true);
      });
      expect(s.count).toBe(msgs.length);
      expect(s.pending).toBe(0);
    });
  }

  it('reports an incomplete message as pending bytes', () => {
    const s = new MessageSplitter(4096);
    expect(s.push(all.subarray(0, 50))).toHaveLength(1);
    expect(s.pending).toBe(10);
  });

  it('refuses lengths that cannot be a message (under 16, not a multiple of 4, over the bound)', () => {
    for (const len of [0, 12, 18, 8192]) {
      const m = message(40, 0);
      new DataView(m.buffer).setUint32(12, len, true);
      expect(() => new MessageSplitter(4096).push(m), String(len)).toThrow(/message 1 of the batch says it is \d+ bytes long/);
    }
  });
});
