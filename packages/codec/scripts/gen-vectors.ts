/**
 * Writes packages/codec/test/vectors/<name>.bin + <name>.json.
 *   pnpm tsx packages/codec/scripts/gen-vectors.ts
 * The .json holds the input, the decoded result and the header fields; the .bin the message(s).
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { ensureSnappy, peekHeader } from '../src/index.ts';
import { concat, vectors } from './vectors.ts';

await ensureSnappy();
const dir = fileURLToPath(new URL('../test/vectors/', import.meta.url));
mkdirSync(dir, { recursive: true });
for (const v of vectors) {
  const msgs = v.encode(v.input);
  const bin = concat(msgs);
  const header = peekHeader(msgs[msgs.length - 1]!);
  const json = { name: v.name, description: v.description, snappy: v.snappy, messages: msgs.map((m) => m.length), header, input: v.input, decoded: v.decode(msgs) };
  writeFileSync(dir + v.name + '.bin', bin);
  writeFileSync(dir + v.name + '.json', JSON.stringify(json, null, 1) + '\n');
  console.log(`${v.name}: ${bin.length} bytes`);
}
