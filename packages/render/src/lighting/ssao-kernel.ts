/**
 * SSAO sampling data, generated once per context from a fixed seed (images are reproducible):
 * hemisphere kernel (z ≥ 0 in tangent space, lengths scaled so samples cluster near the centre)
 * and a 4×4 texture of random tangent-plane rotation vectors.
 */

/** mulberry32: small seeded PRNG, uniform in [0, 1). */
export function seededRandom(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** `count` xyz samples inside the unit hemisphere around +z, sample i of length lerp(0.25, 1, i/count) × a random factor in [0.5, 1]. */
export function hemisphereKernel(count: number, seed = 0x5eed): Float32Array {
  const rnd = seededRandom(seed);
  const out = new Float32Array(3 * count);
  for (let i = 0; i < count; i++) {
    let x = 0, y = 0, z = 0, l = 0;
    do {
      x = rnd() * 2 - 1;
      y = rnd() * 2 - 1;
      z = rnd();
      l = Math.hypot(x, y, z);
    } while (l > 1 || l < 1e-3 || z < 0.05 * l);
    const f = i / count;
    const s = ((0.25 + 0.75 * f) * (0.5 + 0.5 * rnd())) / l;
    out[3 * i] = x * s;
    out[3 * i + 1] = y * s;
    out[3 * i + 2] = z * s;
  }
  return out;
}

/** 4×4 RGBA8 texels: random unit vectors in the xy plane, encoded as 0.5 + 0.5 v. */
export function rotationNoise(seed = 0x0a0c): Uint8Array {
  const rnd = seededRandom(seed);
  const out = new Uint8Array(16 * 4);
  for (let i = 0; i < 16; i++) {
    const a = rnd() * 2 * Math.PI;
    out[4 * i] = Math.round((0.5 + 0.5 * Math.cos(a)) * 255);
    out[4 * i + 1] = Math.round((0.5 + 0.5 * Math.sin(a)) * 255);
    out[4 * i + 2] = 128;
    out[4 * i + 3] = 255;
  }
  return out;
}
