// Minimal typing of the snappyjs CommonJS module (no bundled types); only used by snappy.ts.
declare module 'snappyjs' {
  export function compress(data: Uint8Array): Uint8Array;
  export function uncompress(data: Uint8Array, maxLength?: number): Uint8Array;
}
