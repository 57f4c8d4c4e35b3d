import { describe, expect, it } from 'vitest';
import { FrameStreamError, MAX_RECORD_PAYLOAD, RecordParser, type StreamRecord } from '../src/frame-stream-records.ts';

function record(kind: number, payload: Uint8Array, reserved = [0, 0, 0]): Uint8Array {
  const out = new Uint8Array(8 + payload.byteLength);
  new DataView(out.buffer).setUint32(0, payload.byteLength, true);
  out[4] = kind;
  out.set(reserved, 5);
  out.set(payload, 8);
  return out;
}

function concat(parts: Uint8Array[]): Uint8Array {
  const out = new Uint8Array(parts.reduce((n, p) => n + p.byteLength, 0));
  let o = 0;
  for (const p of parts) {
    out.set(p, o);
    o += p.byteLength;
  }
  return out;
}

function drain(p: RecordParser): StreamRecord[] {
  const out: StreamRecord[] = [];
  for (let r = p.next(); r !== null; r = p.next()) out.push(r);
  return out;
}

describe('RecordParser', () => {
  const bin = Uint8Array.from({ length: 37 }, (_, i) => (i * 7) & 255);
  const body = concat([record(1, new TextEncoder().encode('{"op":"opened","é":1}')), record(0, bin), record(0, new Uint8Array(0)), record(1, new TextEncoder().encode('{"op":"end"}'))]);

  it('gives the same records whatever the chunking, split at every byte', () => {
    for (let cut = 0; cut <= body.byteLength; cut++) {
      for (const step of [1, 3, 1000]) {
        const p = new RecordParser();
        const got: StreamRecord[] = [];
        const chunks = [body.subarray(0, cut), ...Array.from({ length: Math.ceil((body.byteLength - cut) / step) }, (_, k) => body.subarray(cut + k * step, Math.min(body.byteLength, cut + (k + 1) * step)))];
        for (const c of chunks) {
          p.push(c);
          got.push(...drain(p));
        }
        p.end();
        expect(got.length, `cut ${cut} step ${step}`).toBe(4);
        expect(got[0]).toEqual({ kind: 'json', text: '{"op":"opened","é":1}' });
        expect(got[1]!.kind).toBe('binary');
        expect(Array.from(new Uint8Array((got[1] as { payload: ArrayBuffer }).payload))).toEqual(Array.from(bin));
        expect((got[2] as { payload: ArrayBuffer }).payload.byteLength).toBe(0);
        expect(got[3]).toEqual({ kind: 'json', text: '{"op":"end"}' });
      }
    }
  });

  it('hands each binary payload over as its own ArrayBuffer (transferable, not a view into a chunk)', () => {
    const p = new RecordParser();
    p.push(body);
    const r = drain(p)[1] as { payload: ArrayBuffer };
    expect(r.payload.byteLength).toBe(bin.byteLength);
    expect(r.payload).not.toBe(body.buffer);
  });

  it('names the byte offset of a bad kind, non-zero reserved bytes, an oversized record, bad UTF-8 and a cut-off end', () => {
    const bad = (bytes: Uint8Array, re: RegExp) => {
      const p = new RecordParser();
      p.push(bytes);
      expect(() => {
        drain(p);
        p.end();
      }).toThrow(re);
    };
    const ok = record(0, bin);
    bad(concat([ok, record(2, bin)]), new RegExp(`byte ${ok.byteLength + 4}: record kind 2 is neither 0 \\(binary\\) nor 1 \\(JSON\\)`));
    bad(record(0, bin, [0, 1, 0]), /byte 5: reserved record header bytes are not zero/);
    const huge = new Uint8Array(8);
    new DataView(huge.buffer).setUint32(0, MAX_RECORD_PAYLOAD + 1, true);
    bad(huge, new RegExp(`byte 0: record of ${MAX_RECORD_PAYLOAD + 1} bytes exceeds the ${MAX_RECORD_PAYLOAD}-byte limit`));
    bad(concat([ok, record(1, Uint8Array.of(0xff, 0xfe))]), new RegExp(`byte ${ok.byteLength + 8}: JSON record is not valid UTF-8`));
    bad(concat([ok, record(0, bin).subarray(0, 20)]), new RegExp(`byte ${ok.byteLength}: the stream ended inside a record \\(20 bytes left over\\)`));
    expect(() => {
      throw new FrameStreamError(3, 'x');
    }).toThrow('frame stream, byte 3: x');
  });
});
