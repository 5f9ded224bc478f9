/**
 * mulberry32 (Tommy Ettinger's 32-bit generator): a seeded PRNG, uniform in [0, 1). Shared by
 * the Node fuzzers (scripts/fuzz-lib.ts) and the harness page's material fuzzer, so that a
 * printed seed reruns a case exactly in either.
 */
export function mulberry32(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
