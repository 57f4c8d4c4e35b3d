/**
 * Low-level byte plumbing shared by every message: the common 16-byte header, a bounds-checked
 * little-endian reader that hands out typed-array views, a sized writer, and UTF-8 (written here
 * because TextEncoder/TextDecoder are not part of the ES library this package is typed against).
 *
 * Common header (16 bytes, little-endian), at offset 0 of every vizstream message:
 *
 *   0   4  magic            'V' 'Z' 'S' 'M'  (56 5A 53 4D)
 *   4   1  kind             1 molecule, 2 atom table, 3 frame, 4 mesh, 5 brick
 *   5   1  format           per kind (frames and bricks: 1 = thesis layout, 2 = vizstream)
 *   6   1  version          format version; a decoder refuses a version newer than it knows
 *   7   1  reserved         0
 *   8   2  flags            u16, per kind
 *  10   2  reserved         0
 *  12   4  byteLength       u32, length of the whole message including this header
 */
import { CodecError } from './errors.ts';

export const MAGIC = 0x4d535a56; // 'VZSM' read as a little-endian u32
export const HEADER_BYTES = 16;

export const MessageKind = {
  molecule: 1,
  atoms: 2,
  frame: 3,
  mesh: 4,
  brick: 5,
  volumeHead: 6,
} as const;
export type MessageKindName = keyof typeof MessageKind;

export interface MessageHeader {
  kind: number;
  format: number;
  version: number;
  flags: number;
  byteLength: number;
}

export function align4(n: number): number {
  return (n + 3) & ~3;
}

/** Grow-free writer over an exactly sized buffer (sizes are computed before writing). */
export class ByteWriter {
  readonly bytes: Uint8Array;
  readonly view: DataView;
  offset = 0;
  constructor(size: number) {
    this.bytes = new Uint8Array(size);
    this.view = new DataView(this.bytes.buffer);
  }
  u8(v: number): void {
    this.view.setUint8(this.offset, v);
    this.offset += 1;
  }
  u16(v: number): void {
    this.view.setUint16(this.offset, v, true);
    this.offset += 2;
  }
  u32(v: number): void {
    this.view.setUint32(this.offset, v, true);
    this.offset += 4;
  }
  f32(v: number): void {
    this.view.setFloat32(this.offset, v, true);
    this.offset += 4;
  }
  f64(v: number): void {
    this.view.setFloat64(this.offset, v, true);
    this.offset += 8;
  }
  /** Raw bytes of a typed array (host order; every supported host is little-endian, see LITTLE_ENDIAN_HOST). */
  array(a: ArrayBufferView): void {
    this.bytes.set(new Uint8Array(a.buffer, a.byteOffset, a.byteLength), this.offset);
    this.offset += a.byteLength;
  }
  raw(b: Uint8Array): void {
    this.bytes.set(b, this.offset);
    this.offset += b.length;
  }
  /** Zero padding up to the next multiple of 4 (the buffer is zero-initialised). */
  pad4(): void {
    this.offset = align4(this.offset);
  }
  header(kind: number, format: number, version: number, flags: number): void {
    if (this.offset !== 0) throw new Error('header must come first');
    this.u32(MAGIC);
    this.u8(kind);
    this.u8(format);
    this.u8(version);
    this.u8(0);
    this.u16(flags);
    this.u16(0);
    this.u32(this.bytes.length);
  }
  finish(): Uint8Array {
    if (this.offset !== this.bytes.length) throw new Error(`internal: wrote ${this.offset} of ${this.bytes.length} bytes`);
    return this.bytes;
  }
}

/** True on little-endian hosts (all browsers and Node platforms in practice); typed-array views need it. */
export const LITTLE_ENDIAN_HOST = new Uint8Array(new Uint16Array([1]).buffer)[0] === 1;

/**
 * Bounds-checked reader over one message. Offsets are relative to the message start, which is
 * 4-byte aligned in its ArrayBuffer (the constructor copies the message once when the caller's
 * view is not), so u16/u32/f32 sections at 4-aligned offsets become zero-copy typed-array views.
 */
export class ByteReader {
  readonly bytes: Uint8Array;
  readonly view: DataView;
  offset = 0;
  /** End of the message (header byteLength), never beyond the buffer. */
  end: number;
  constructor(input: ArrayBuffer | Uint8Array, align = 4) {
    let bytes = input instanceof Uint8Array ? input : new Uint8Array(input);
    if (bytes.byteOffset % align !== 0) bytes = bytes.slice();
    this.bytes = bytes;
    this.view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    this.end = bytes.length;
  }
  need(n: number, what: string): void {
    if (!(n >= 0) || this.offset + n > this.end) {
      throw new CodecError('truncated', this.offset, `${what}: needs ${n} bytes, ${Math.max(0, this.end - this.offset)} left`);
    }
  }
  u8(what = 'u8'): number {
    this.need(1, what);
    return this.view.getUint8(this.offset++);
  }
  u16(what = 'u16'): number {
    this.need(2, what);
    const v = this.view.getUint16(this.offset, true);
    this.offset += 2;
    return v;
  }
  u32(what = 'u32'): number {
    this.need(4, what);
    const v = this.view.getUint32(this.offset, true);
    this.offset += 4;
    return v;
  }
  f32(what = 'f32'): number {
    this.need(4, what);
    const v = this.view.getFloat32(this.offset, true);
    this.offset += 4;
    return v;
  }
  f64(what = 'f64'): number {
    this.need(8, what);
    const v = this.view.getFloat64(this.offset, true);
    this.offset += 8;
    return v;
  }
  pad4(): void {
    const next = align4(this.offset);
    this.need(next - this.offset, 'padding');
    this.offset = next;
  }
  /** Check that `count` elements of `size` bytes fit; raises out-of-bounds (a count field that points outside the buffer). */
  checkCount(count: number, size: number, what: string): number {
    const bytes = count * size;
    if (!Number.isSafeInteger(bytes) || this.offset + bytes > this.end) {
      throw new CodecError('out-of-bounds', this.offset, `${what}: ${count} × ${size} bytes exceed the ${this.end - this.offset} bytes left`);
    }
    return bytes;
  }
  rawView(count: number, what: string): Uint8Array {
    this.checkCount(count, 1, what);
    const v = this.bytes.subarray(this.offset, this.offset + count);
    this.offset += count;
    return v;
  }
  u8View(count: number, what: string): Uint8Array {
    return this.rawView(count, what);
  }
  u16View(count: number, what: string): Uint16Array {
    this.checkCount(count, 2, what);
    const v = makeView(Uint16Array, this.bytes, this.offset, count);
    this.offset += count * 2;
    return v;
  }
  u32View(count: number, what: string): Uint32Array {
    this.checkCount(count, 4, what);
    const v = makeView(Uint32Array, this.bytes, this.offset, count);
    this.offset += count * 4;
    return v;
  }
  f32View(count: number, what: string): Float32Array {
    this.checkCount(count, 4, what);
    const v = makeView(Float32Array, this.bytes, this.offset, count);
    this.offset += count * 4;
    return v;
  }
  string(byteLength: number, what: string): string {
    return decodeUtf8(this.rawView(byteLength, what));
  }
}

type ViewCtor<T> = { new (buffer: ArrayBufferLike, byteOffset: number, length: number): T; new (length: number): T; BYTES_PER_ELEMENT: number };

/** A view when the absolute offset is aligned and the host is little-endian, else a copy. */
function makeView<T extends ArrayBufferView>(Ctor: ViewCtor<T>, bytes: Uint8Array, offset: number, count: number): T {
  const abs = bytes.byteOffset + offset;
  if (abs % Ctor.BYTES_PER_ELEMENT === 0 && LITTLE_ENDIAN_HOST) return new Ctor(bytes.buffer, abs, count);
  const out = new Ctor(count);
  const src = new DataView(bytes.buffer, abs, count * Ctor.BYTES_PER_ELEMENT);
  const dst = new DataView(out.buffer);
  // byte-wise little-endian copy (only reached for unaligned sections of the thesis formats or big-endian hosts)
  for (let i = 0; i < count * Ctor.BYTES_PER_ELEMENT; i++) dst.setUint8(i, src.getUint8(i));
  if (!LITTLE_ENDIAN_HOST) swapInPlace(out);
  return out;
}

function swapInPlace(a: ArrayBufferView): void {
  const b = new Uint8Array(a.buffer, a.byteOffset, a.byteLength);
  const size = (a as unknown as { BYTES_PER_ELEMENT: number }).BYTES_PER_ELEMENT;
  for (let i = 0; i < b.length; i += size) b.subarray(i, i + size).reverse();
}

/** Read and validate the common header. `maxVersion` is the newest version this decoder knows. */
export function readHeader(r: ByteReader, kind: number, knownFormats: Record<number, number>): MessageHeader {
  r.need(HEADER_BYTES, 'header');
  const magic = r.u32();
  if (magic !== MAGIC) throw new CodecError('bad-magic', 0, `expected 'VZSM', got 0x${magic.toString(16).padStart(8, '0')}`);
  const k = r.u8();
  const format = r.u8();
  const version = r.u8();
  r.u8();
  const flags = r.u16();
  r.u16();
  const byteLength = r.u32();
  if (k !== kind) throw new CodecError('wrong-kind', 4, `message kind ${k}, expected ${kind}`);
  const maxVersion = knownFormats[format];
  if (maxVersion === undefined) throw new CodecError('unknown-codec', 5, `unknown format ${format} for message kind ${kind}`);
  if (version > maxVersion) throw new CodecError('newer-version', 6, `format ${format} version ${version}, this decoder knows up to ${maxVersion}`);
  if (byteLength < HEADER_BYTES) throw new CodecError('out-of-bounds', 12, `byteLength ${byteLength} is smaller than the header`);
  if (byteLength > r.bytes.length) throw new CodecError('truncated', r.bytes.length, `message is ${byteLength} bytes, buffer has ${r.bytes.length}`);
  r.end = byteLength;
  return { kind: k, format, version, flags, byteLength };
}

/** Peek at the header of any vizstream message without decoding it. */
export function peekHeader(bytes: ArrayBuffer | Uint8Array): MessageHeader {
  const b = bytes instanceof Uint8Array ? bytes : new Uint8Array(bytes);
  if (b.length < HEADER_BYTES) throw new CodecError('truncated', b.length, 'header needs 16 bytes');
  const v = new DataView(b.buffer, b.byteOffset, b.byteLength);
  if (v.getUint32(0, true) !== MAGIC) throw new CodecError('bad-magic', 0, 'not a vizstream message');
  return { kind: v.getUint8(4), format: v.getUint8(5), version: v.getUint8(6), flags: v.getUint16(8, true), byteLength: v.getUint32(12, true) };
}

// ---------------------------------------------------------------------------------------------
// UTF-8

export function utf8Length(s: string): number {
  let n = 0;
  for (let i = 0; i < s.length; i++) {
    const c = s.charCodeAt(i);
    if (c < 0x80) n += 1;
    else if (c < 0x800) n += 2;
    else if (c >= 0xd800 && c < 0xdc00 && i + 1 < s.length && (s.charCodeAt(i + 1) & 0xfc00) === 0xdc00) {
      n += 4;
      i++;
    } else n += 3; // BMP, or a lone surrogate written as U+FFFD
  }
  return n;
}

export function encodeUtf8(s: string): Uint8Array {
  const out = new Uint8Array(utf8Length(s));
  let o = 0;
  for (let i = 0; i < s.length; i++) {
    let c = s.charCodeAt(i);
    if (c < 0x80) {
      out[o++] = c;
    } else if (c < 0x800) {
      out[o++] = 0xc0 | (c >> 6);
      out[o++] = 0x80 | (c & 63);
    } else if (c >= 0xd800 && c < 0xdc00 && i + 1 < s.length && (s.charCodeAt(i + 1) & 0xfc00) === 0xdc00) {
      c = 0x10000 + ((c - 0xd800) << 10) + (s.charCodeAt(++i) - 0xdc00);
      out[o++] = 0xf0 | (c >> 18);
      out[o++] = 0x80 | ((c >> 12) & 63);
      out[o++] = 0x80 | ((c >> 6) & 63);
      out[o++] = 0x80 | (c & 63);
    } else {
      if (c >= 0xd800 && c < 0xe000) c = 0xfffd;
      out[o++] = 0xe0 | (c >> 12);
      out[o++] = 0x80 | ((c >> 6) & 63);
      out[o++] = 0x80 | (c & 63);
    }
  }
  return out;
}

/** Decode UTF-8; malformed sequences become U+FFFD (never throws, never reads past the view). */
export function decodeUtf8(b: Uint8Array): string {
  let s = '';
  const parts: string[] = [];
  let i = 0;
  const n = b.length;
  const codes: number[] = [];
  while (i < n) {
    const c = b[i]!;
    let cp = 0xfffd;
    let len = 1;
    if (c < 0x80) cp = c;
    else if (c >= 0xc2 && c < 0xe0 && i + 1 < n && (b[i + 1]! & 0xc0) === 0x80) {
      cp = ((c & 31) << 6) | (b[i + 1]! & 63);
      len = 2;
    } else if (c >= 0xe0 && c < 0xf0 && i + 2 < n && (b[i + 1]! & 0xc0) === 0x80 && (b[i + 2]! & 0xc0) === 0x80) {
      const v = ((c & 15) << 12) | ((b[i + 1]! & 63) << 6) | (b[i + 2]! & 63);
      if (v >= 0x800 && (v < 0xd800 || v >= 0xe000)) cp = v;
      len = 3;
    } else if (c >= 0xf0 && c < 0xf5 && i + 3 < n && (b[i + 1]! & 0xc0) === 0x80 && (b[i + 2]! & 0xc0) === 0x80 && (b[i + 3]! & 0xc0) === 0x80) {
      const v = ((c & 7) << 18) | ((b[i + 1]! & 63) << 12) | ((b[i + 2]! & 63) << 6) | (b[i + 3]! & 63);
      if (v >= 0x10000 && v <= 0x10ffff) cp = v;
      len = 4;
    }
    i += len;
    if (cp >= 0x10000) {
      cp -= 0x10000;
      codes.push(0xd800 + (cp >> 10), 0xdc00 + (cp & 1023));
    } else codes.push(cp);
    if (codes.length >= 4096) {
      parts.push(String.fromCharCode(...codes));
      codes.length = 0;
    }
  }
  parts.push(String.fromCharCode(...codes));
  s = parts.join('');
  return s;
}
