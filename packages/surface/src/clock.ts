/** A millisecond clock without DOM or Node types: performance.now() where present, else Date.now(). */
const source: { now(): number } = (globalThis as { performance?: { now(): number } }).performance ?? { now: () => Date.now() };

export function now(): number {
  return source.now();
}
