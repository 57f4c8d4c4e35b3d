/**
 * Random-access bytes of one file. The server implements it with fs file handles, the browser
 * with File.slice; `memoryByteSource` wraps bytes already in memory (tests, small uploads).
 */
export interface ByteSource {
  /** Total size in bytes. */
  readonly size: number;
  /**
   * Bytes [offset, offset + length), clamped to the end of the file (a shorter result means the
   * file ends there). The result may be a view that is only valid until the next call.
   */
  read(offset: number, length: number): Promise<Uint8Array>;
  /**
   * Optional: fills `target` from `offset` and resolves to the number of bytes read (less at the end
   * of the file). Readers prefer it, reusing one scratch buffer so that a frame costs no allocation.
   */
  readInto?(offset: number, target: Uint8Array): Promise<number>;
}

/** A ByteSource over bytes in memory; reads are zero-copy views. */
export function memoryByteSource(bytes: Uint8Array): ByteSource {
  return {
    size: bytes.byteLength,
    read(offset: number, length: number): Promise<Uint8Array> {
      const start = Math.max(0, Math.min(offset, bytes.byteLength));
      const end = Math.max(start, Math.min(offset + Math.max(0, length), bytes.byteLength));
      return Promise.resolve(bytes.subarray(start, end));
    },
  };
}
