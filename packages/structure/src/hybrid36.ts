/**
 * Hybrid-36 numbers (the PDB convention for serials past 99999 and residue numbers past 9999):
 * plain decimal while it fits, then base-36 with upper-case letters ("A0000" = 100000 for width 5),
 * then base-36 with lower-case letters.
 */

function digit36(c: number, upper: boolean): number {
  if (c >= 48 && c <= 57) return c - 48;
  if (upper && c >= 65 && c <= 90) return c - 55;
  if (!upper && c >= 97 && c <= 122) return c - 87;
  return -1;
}

/**
 * Decode the hybrid-36 field `s[start, end)` (right-justified, leading blanks allowed). Returns
 * -1 for blank fields, "*****" overflow markers and anything else unreadable.
 */
export function decodeHybrid36(s: string, start: number, end: number): number {
  if (end > s.length) end = s.length;
  const width = end - start;
  while (start < end && s.charCodeAt(start) === 32) start++;
  while (end > start && s.charCodeAt(end - 1) === 32) end--;
  if (start >= end) return -1;
  const c0 = s.charCodeAt(start);
  const neg = c0 === 45;
  if (neg || (c0 >= 48 && c0 <= 57)) {
    let v = 0;
    for (let i = neg ? start + 1 : start; i < end; i++) {
      const c = s.charCodeAt(i);
      if (c < 48 || c > 57) return -1;
      v = v * 10 + (c - 48);
    }
    if (neg && end - start === 1) return -1;
    return neg ? -v : v;
  }
  // Letter forms use the full field width.
  if (end - start !== width) return -1;
  const upper = c0 >= 65 && c0 <= 90;
  if (!upper && !(c0 >= 97 && c0 <= 122)) return -1;
  let v = 0;
  for (let i = start; i < end; i++) {
    const d = digit36(s.charCodeAt(i), upper);
    if (d < 0) return -1;
    v = v * 36 + d;
  }
  const block = 26 * 36 ** (width - 1); // numbers per letter block
  const first = 10 * 36 ** (width - 1); // value of "A000.." in base 36
  const decimalMax = 10 ** width;
  return v - first + decimalMax + (upper ? 0 : block);
}
