import { beforeAll, describe, expect, it } from 'vitest';
import { ensureSnappy, peekHeader } from '../src/index.ts';
import { decodeUtf8 } from '../src/bytes.ts';
import { concat, splitMessages, vectors } from '../scripts/vectors.ts';
import { fs, testDir } from './helpers.ts';

const dir = testDir + '/vectors/';

beforeAll(async () => {
  await ensureSnappy();
});

describe('byte-for-byte vectors (test/vectors, regenerate with scripts/gen-vectors.ts)', () => {
  it('every vector has a .bin and a .json, and no stale files', () => {
    const files = fs.readdirSync(dir).sort();
    expect(files).toEqual(vectors.flatMap((v) => [v.name + '.bin', v.name + '.json']).sort());
  });
  for (const v of vectors) {
    it(v.name, () => {
      const bin = fs.readFileSync(dir + v.name + '.bin');
      const json = JSON.parse(decodeUtf8(fs.readFileSync(dir + v.name + '.json')));
      expect(json.input).toEqual(v.input);
      const msgs = splitMessages(new Uint8Array(bin));
      expect(msgs.map((m) => m.length)).toEqual(json.messages);
      expect(peekHeader(msgs[msgs.length - 1]!)).toEqual(json.header);
      // encoding the JSON input reproduces the file exactly
      expect(Array.from(concat(v.encode(json.input)))).toEqual(Array.from(bin));
      // decoding the file gives the JSON result
      expect(v.decode(msgs)).toEqual(json.decoded);
    });
  }
});
