/** Test helpers: a ByteSource over a Node file handle (as the server will have), and data paths. */
import { existsSync, openSync, closeSync, readSync, fstatSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import type { ByteSource } from '../../src/trajectory/index.ts';

const here = path.dirname(fileURLToPath(import.meta.url));
export const trajectoryDir = path.resolve(here, '../../../../../shared/data/trajectories');
export function trajectoryPath(name: string): string {
  return path.join(trajectoryDir, name);
}
export function hasTrajectory(...names: string[]): boolean {
  return names.every((n) => existsSync(trajectoryPath(n)));
}
export function missingMessage(...names: string[]): string {
  return `real trajectory files ${names.join(', ')} not found in ${trajectoryDir}: skipped`;
}

/** A file-handle ByteSource that counts reads and the bytes they returned. */
export interface CountingSource extends ByteSource {
  reads: number;
  bytesRead: number;
  largestRead: number;
  close(): void;
}

export function fileByteSource(file: string, opts: { readInto?: boolean } = {}): CountingSource {
  const fd = openSync(file, 'r');
  const size = fstatSync(fd).size;
  const src: CountingSource = {
    size,
    reads: 0,
    bytesRead: 0,
    largestRead: 0,
    read(offset: number, length: number): Promise<Uint8Array> {
      const n = Math.max(0, Math.min(length, size - offset));
      const buf = new Uint8Array(n);
      const got = n ? readSync(fd, buf, 0, n, offset) : 0;
      src.reads++;
      src.bytesRead += got;
      src.largestRead = Math.max(src.largestRead, got);
      return Promise.resolve(buf.subarray(0, got));
    },
    close(): void {
      closeSync(fd);
    },
  };
  if (opts.readInto !== false) {
    src.readInto = (offset: number, target: Uint8Array): Promise<number> => {
      const n = Math.max(0, Math.min(target.byteLength, size - offset));
      const got = n ? readSync(fd, target, 0, n, offset) : 0;
      src.reads++;
      src.bytesRead += got;
      src.largestRead = Math.max(src.largestRead, got);
      return Promise.resolve(got);
    };
  }
  return src;
}
