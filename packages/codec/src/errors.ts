/**
 * Typed decoding/encoding errors. Every failure of a decoder is a `CodecError` carrying a
 * machine-readable `code` and the byte offset (relative to the start of the message) where the
 * problem was detected. Decoders validate every length against the buffer before reading or
 * allocating, so a hostile message can only ever produce one of these errors.
 */
export type CodecErrorCode =
  /** the buffer ends before the message (or a section of it) does */
  | 'truncated'
  /** the first four bytes are not the vizstream magic */
  | 'bad-magic'
  /** the message was written by a newer format version than this decoder knows */
  | 'newer-version'
  /** a codec chain, data type or format number that this decoder does not know */
  | 'unknown-codec'
  /** a length/count/index field points outside the buffer or outside its valid range */
  | 'out-of-bounds'
  /** the message is of another kind than the decoder expects (e.g. a mesh given to decodeFrame) */
  | 'wrong-kind'
  /** a value is inconsistent (e.g. a grid cell count that does not match its dims) */
  | 'invalid'
  /** a delta-coded frame arrived without the frame it is coded against (decode from its key frame) */
  | 'missing-reference'
  /** the message is Snappy-coded but no Snappy codec was loaded (call ensureSnappy or setSnappy) */
  | 'codec-unavailable';

export class CodecError extends Error {
  override readonly name = 'CodecError';
  constructor(
    readonly code: CodecErrorCode,
    /** byte offset in the message where the error was detected (-1 when not applicable) */
    readonly offset: number,
    detail: string,
  ) {
    super(`${code} at byte ${offset}: ${detail}`);
  }
}
