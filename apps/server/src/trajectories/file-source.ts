/**
 * A `ByteSource` over a file on disk (random access through one `fs.FileHandle`), so readers pull
 * one frame's bytes at a time and never hold the whole trajectory in memory.
 */
import { promises as fs } from 'node:fs';
import type { ByteSource } from './readers.ts';

export interface FileByteSource extends ByteSource {
  close(): Promise<void>;
}

export async function openFileByteSource(file: string): Promise<FileByteSource> {
  const fh = await fs.open(file, 'r');
  let size: number;
  try {
    size = (await fh.stat()).size;
  } catch (err) {
    await fh.close();
    throw err;
  }
  let closed = false;
  const fill = async (offset: number, target: Uint8Array): Promise<number> => {
    if (closed) throw new Error(`${file}: read after close`);
    let done = 0;
    // Loop: a positional read may return fewer bytes than asked before the end of the file.
    while (done < target.byteLength && offset + done < size) {
      const { bytesRead } = await fh.read(target, done, target.byteLength - done, offset + done);
      if (bytesRead === 0) break;
      done += bytesRead;
    }
    return done;
  };
  return {
    size,
    async read(offset: number, length: number): Promise<Uint8Array> {
      const start = Math.max(0, Math.min(offset, size));
      const n = Math.max(0, Math.min(length, size - start));
      const out = new Uint8Array(n);
      const got = await fill(start, out);
      return got === n ? out : out.subarray(0, got);
    },
    readInto(offset: number, target: Uint8Array): Promise<number> {
      const start = Math.max(0, Math.min(offset, size));
      return fill(start, target.subarray(0, Math.max(0, Math.min(target.byteLength, size - start))));
    },
    async close(): Promise<void> {
      if (closed) return;
      closed = true;
      await fh.close();
    },
  };
}
