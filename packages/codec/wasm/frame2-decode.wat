;; WebAssembly value decode of frame format 2 chain [1,5,6] (predict > bitpack; layout in
;; docs/wire-format.md and src/frame2-pack.ts). Compiled by scripts/gen-wasm.ts into
;; src/frame2-wasm-bytes.ts; driven by src/frame2-wasm.ts, which runs every structural check in
;; JavaScript first (bitpackCheck, the class map, the stream headers): nothing here validates the
;; streams, it only decodes checked ones and reports what the data itself decides (a coordinate
;; outside 0..65535, a hybrid stream too short for the classes).
;;
;; Memory (one memory, grown by the driver): bytes 0..9215 hold the unpack tables (written by the
;; driver at instantiation, see frame2-wasm.ts: per width b = 1..17 and start bit s = 0..7 of a
;; group of 8 values, 64 bytes: swizzle + multiplier for values 0..3, then for values 4..7); the
;; driver places the streams, the class map, the reference, the output, the hybrid classes and
;; the scratch arrays above 16384, each followed by the slack its wide loads/stores need (see
;; frame2-wasm.ts).
;;
;; Bit extraction: every field is at most 25 bits wide, so an unaligned i32 load at byte p >> 3
;; shifted right by p & 7 holds it whole. A full group of 8 values of width b spans b bytes:
;; two unaligned v128 loads, i8x16.swizzle gathers the 4 bytes of each value into its lane,
;; i32x4.mul by 2^(7 - bit offset) aligns every lane to bit 7 (WASM SIMD has no per-lane shift),
;; shr_u 7 and the width mask cut the value out.
;;
;; Status results: 0 ok, 1 a coordinate outside 0..65535, 2 hybrid stream A ends before the
;; classes do, 3 hybrid stream B ends before the classes do (unpack: see there).
(module
  (memory (export "memory") 1)

  ;; unpack(src, count, L, dst): the `count` zigzag values of the checked stream at byte `src`
  ;; (block size 2^L) -> i32 at dst (exceptions patched, zigzag NOT undone). Writes whole groups
  ;; of 8 only inside a block, so dst needs exactly 4 · count bytes. Two exceptions with the same
  ;; index (a corrupt stream that no check catches) have their high parts ORed, as
  ;; BitStream.unpack does; the result is 1 when that happened to a value whose high part was
  ;; already set (BitStream.temporal resolves it otherwise: the driver then decodes the frame in
  ;; JavaScript), else 0.
  (func (export "unpack") (param $src i32) (param $count i32) (param $L i32) (param $dst i32) (result i32)
    (local $p i32) (local $k i32) (local $len i32) (local $h i32) (local $b i32) (local $x i32)
    (local $e i32) (local $mask i32) (local $tab i32) (local $ptr i32) (local $d i32) (local $g i32)
    (local $off1 i32) (local $q i32) (local $end i32) (local $t i32) (local $mj i32) (local $mx i32)
    (local $j i32) (local $B i32) (local $dup i32) (local $old i32)
    (local $s0 v128) (local $m0 v128) (local $s1 v128) (local $m1 v128) (local $vm v128)
    (local.set $B (i32.shl (i32.const 1) (local.get $L)))
    (local.set $mj (i32.sub (local.get $B) (i32.const 1)))
    (block $done
      (loop $blocks
        (br_if $done (i32.ge_u (local.get $k) (local.get $count)))
        (local.set $len (i32.sub (local.get $count) (local.get $k)))
        (if (i32.gt_u (local.get $len) (local.get $B)) (then (local.set $len (local.get $B))))
        ;; block header: b (5 bits), x (5 bits), e (L + 1 bits)
        (local.set $h (i32.shr_u
          (i32.load (i32.add (local.get $src) (i32.shr_u (local.get $p) (i32.const 3))))
          (i32.and (local.get $p) (i32.const 7))))
        (local.set $b (i32.and (local.get $h) (i32.const 31)))
        (local.set $x (i32.and (i32.shr_u (local.get $h) (i32.const 5)) (i32.const 31)))
        (local.set $e (i32.and (i32.shr_u (local.get $h) (i32.const 10))
          (i32.sub (i32.shl (i32.const 2) (local.get $L)) (i32.const 1))))
        (local.set $p (i32.add (local.get $p) (i32.add (i32.const 11) (local.get $L))))
        (local.set $mask (i32.sub (i32.shl (i32.const 1) (local.get $b)) (i32.const 1)))
        (local.set $d (i32.add (local.get $dst) (i32.shl (local.get $k) (i32.const 2))))
        (local.set $g (i32.shr_u (local.get $len) (i32.const 3)))
        ;; q: bit position of the first value after the full groups
        (local.set $q (i32.add (local.get $p) (i32.mul (i32.shl (local.get $g) (i32.const 3)) (local.get $b))))
        (if (local.get $g) (then
          (if (i32.eqz (local.get $b))
            (then
              (loop $zeros
                (v128.store (local.get $d) (v128.const i32x4 0 0 0 0))
                (v128.store offset=16 (local.get $d) (v128.const i32x4 0 0 0 0))
                (local.set $d (i32.add (local.get $d) (i32.const 32)))
                (br_if $zeros (local.tee $g (i32.sub (local.get $g) (i32.const 1))))))
            (else
              (local.set $tab (i32.shl
                (i32.add (i32.shl (local.get $b) (i32.const 3)) (i32.and (local.get $p) (i32.const 7)))
                (i32.const 6)))
              (local.set $s0 (v128.load (local.get $tab)))
              (local.set $m0 (v128.load offset=16 (local.get $tab)))
              (local.set $s1 (v128.load offset=32 (local.get $tab)))
              (local.set $m1 (v128.load offset=48 (local.get $tab)))
              (local.set $vm (i32x4.splat (local.get $mask)))
              (local.set $off1 (i32.shr_u
                (i32.add (i32.and (local.get $p) (i32.const 7)) (i32.shl (local.get $b) (i32.const 2)))
                (i32.const 3)))
              (local.set $ptr (i32.add (local.get $src) (i32.shr_u (local.get $p) (i32.const 3))))
              (loop $group
                (v128.store (local.get $d)
                  (v128.and
                    (i32x4.shr_u
                      (i32x4.mul (i8x16.swizzle (v128.load (local.get $ptr)) (local.get $s0)) (local.get $m0))
                      (i32.const 7))
                    (local.get $vm)))
                (v128.store offset=16 (local.get $d)
                  (v128.and
                    (i32x4.shr_u
                      (i32x4.mul
                        (i8x16.swizzle (v128.load (i32.add (local.get $ptr) (local.get $off1))) (local.get $s1))
                        (local.get $m1))
                      (i32.const 7))
                    (local.get $vm)))
                (local.set $ptr (i32.add (local.get $ptr) (local.get $b)))
                (local.set $d (i32.add (local.get $d) (i32.const 32)))
                (br_if $group (local.tee $g (i32.sub (local.get $g) (i32.const 1)))))))))
        ;; the last (len & 7) values one by one
        (local.set $end (i32.add (local.get $dst) (i32.shl (i32.add (local.get $k) (local.get $len)) (i32.const 2))))
        (block $rdone
          (loop $rest
            (br_if $rdone (i32.ge_u (local.get $d) (local.get $end)))
            (i32.store (local.get $d)
              (i32.and
                (i32.shr_u
                  (i32.load (i32.add (local.get $src) (i32.shr_u (local.get $q) (i32.const 3))))
                  (i32.and (local.get $q) (i32.const 7)))
                (local.get $mask)))
            (local.set $q (i32.add (local.get $q) (local.get $b)))
            (local.set $d (i32.add (local.get $d) (i32.const 4)))
            (br $rest)))
        ;; exceptions: L bits index j, x bits high part; value j |= high << b
        (local.set $mx (i32.sub (i32.shl (i32.const 1) (local.get $x)) (i32.const 1)))
        (local.set $d (i32.add (local.get $dst) (i32.shl (local.get $k) (i32.const 2))))
        (block $edone
          (loop $exc
            (br_if $edone (i32.eqz (local.get $e)))
            (local.set $t (i32.shr_u
              (i32.load (i32.add (local.get $src) (i32.shr_u (local.get $q) (i32.const 3))))
              (i32.and (local.get $q) (i32.const 7))))
            (local.set $j (i32.add (local.get $d) (i32.shl (i32.and (local.get $t) (local.get $mj)) (i32.const 2))))
            (local.set $old (i32.load (local.get $j)))
            (local.set $dup (i32.or (local.get $dup) (i32.and (local.get $old) (i32.xor (local.get $mask) (i32.const -1)))))
            (i32.store (local.get $j)
              (i32.or (local.get $old)
                (i32.shl (i32.and (i32.shr_u (local.get $t) (local.get $L)) (local.get $mx)) (local.get $b))))
            (local.set $q (i32.add (local.get $q) (i32.add (local.get $L) (local.get $x))))
            (local.set $e (i32.sub (local.get $e) (i32.const 1)))
            (br $exc)))
        (local.set $p (local.get $q))
        (local.set $k (i32.add (local.get $k) (local.get $len)))
        (br $blocks)))
    (i32.ne (local.get $dup) (i32.const 0)))

  ;; temporal(z, ref, out, count): out[k] = ref[k] + unzigzag(z[k]) (u16 out and ref, i32 z),
  ;; 8 at a time; status 1 when a result leaves 0..65535.
  (func (export "temporal") (param $z i32) (param $ref i32) (param $out i32) (param $count i32) (result i32)
    (local $bad v128) (local $r v128) (local $v0 v128) (local $v1 v128) (local $one v128)
    (local $end i32) (local $t i32) (local $badS i32)
    (local.set $one (v128.const i32x4 1 1 1 1))
    (local.set $end (i32.add (local.get $out) (i32.shl (i32.and (local.get $count) (i32.const -8)) (i32.const 1))))
    (block $vdone
      (loop $vec
        (br_if $vdone (i32.ge_u (local.get $out) (local.get $end)))
        (local.set $r (v128.load (local.get $ref)))
        (local.set $v0 (v128.load (local.get $z)))
        (local.set $v1 (v128.load offset=16 (local.get $z)))
        (local.set $v0 (i32x4.add (i32x4.extend_low_i16x8_u (local.get $r))
          (v128.xor (i32x4.shr_u (local.get $v0) (i32.const 1)) (i32x4.neg (v128.and (local.get $v0) (local.get $one))))))
        (local.set $v1 (i32x4.add (i32x4.extend_high_i16x8_u (local.get $r))
          (v128.xor (i32x4.shr_u (local.get $v1) (i32.const 1)) (i32x4.neg (v128.and (local.get $v1) (local.get $one))))))
        (local.set $bad (v128.or (local.get $bad) (v128.or (local.get $v0) (local.get $v1))))
        (v128.store (local.get $out) (i16x8.narrow_i32x4_u (local.get $v0) (local.get $v1)))
        (local.set $ref (i32.add (local.get $ref) (i32.const 16)))
        (local.set $z (i32.add (local.get $z) (i32.const 32)))
        (local.set $out (i32.add (local.get $out) (i32.const 16)))
        (br $vec)))
    (local.set $end (i32.add (local.get $end) (i32.shl (i32.and (local.get $count) (i32.const 7)) (i32.const 1))))
    (block $sdone
      (loop $scalar
        (br_if $sdone (i32.ge_u (local.get $out) (local.get $end)))
        (local.set $t (i32.load (local.get $z)))
        (local.set $t (i32.add (i32.load16_u (local.get $ref))
          (i32.xor (i32.shr_u (local.get $t) (i32.const 1)) (i32.sub (i32.const 0) (i32.and (local.get $t) (i32.const 1))))))
        (local.set $badS (i32.or (local.get $badS) (local.get $t)))
        (i32.store16 (local.get $out) (local.get $t))
        (local.set $ref (i32.add (local.get $ref) (i32.const 2)))
        (local.set $z (i32.add (local.get $z) (i32.const 4)))
        (local.set $out (i32.add (local.get $out) (i32.const 2)))
        (br $scalar)))
    (local.set $badS (i32.or (local.get $badS)
      (i32.or
        (i32.or (i32x4.extract_lane 0 (local.get $bad)) (i32x4.extract_lane 1 (local.get $bad)))
        (i32.or (i32x4.extract_lane 2 (local.get $bad)) (i32x4.extract_lane 3 (local.get $bad))))))
    (i32.ne (i32.and (local.get $badS) (i32.const 0xffff0000)) (i32.const 0)))

  ;; Spatial and hybrid reconstruct one atom per iteration with its x, y, z in lanes 0..2 of an
  ;; i32x4 (lane 3 carries junk that never reaches lanes 0..2 and is masked out of the range
  ;; check): the residuals are one v128 load at the stream pointer (3 values + the next one,
  ;; hence the driver's slack after each stream), zigzag undone in the vector, the prediction a
  ;; v128 select among the reference atom and the two previous atoms of this frame (kept in
  ;; locals), the result stored as 4 u16 (the 4th is overwritten by the next atom; the driver
  ;; leaves 8 bytes of slack after the output). Both stream pointers advance branch-free.

  ;; spatial(za, zb, map, out, n): key frames. Class c of atom i from the 2-bit map (checked by
  ;; the driver: its class-0 count matches stream A); class 0 predicts atom i - 1 (0 for atom 0)
  ;; from stream A, class c atom i - c from stream B.
  (func (export "spatial") (param $za i32) (param $zb i32) (param $map i32) (param $out i32) (param $n i32) (result i32)
    (local $i i32) (local $word i32) (local $c i32) (local $far i32) (local $src i32) (local $t i32)
    (local $res v128) (local $v v128) (local $o1 v128) (local $o2 v128) (local $bad v128) (local $one v128)
    (local.set $one (v128.const i32x4 1 1 1 1))
    (block $done
      (loop $atoms
        (br_if $done (i32.ge_u (local.get $i) (local.get $n)))
        (if (i32.eqz (i32.and (local.get $i) (i32.const 15)))
          (then (local.set $word (i32.load (i32.add (local.get $map) (i32.shl (i32.shr_u (local.get $i) (i32.const 4)) (i32.const 2)))))))
        (local.set $c (i32.and (local.get $word) (i32.const 3)))
        (local.set $word (i32.shr_u (local.get $word) (i32.const 2)))
        (local.set $far (i32.eqz (local.get $c)))
        (local.set $src (select (local.get $za) (local.get $zb) (local.get $far)))
        (local.set $t (i32.mul (local.get $far) (i32.const 12)))
        (local.set $za (i32.add (local.get $za) (local.get $t)))
        (local.set $zb (i32.sub (i32.add (local.get $zb) (i32.const 12)) (local.get $t)))
        (local.set $res (v128.load (local.get $src)))
        (local.set $v (i32x4.add
          (select (result v128) (local.get $o2) (local.get $o1) (i32.eq (local.get $c) (i32.const 2)))
          (v128.xor (i32x4.shr_u (local.get $res) (i32.const 1)) (i32x4.neg (v128.and (local.get $res) (local.get $one))))))
        (local.set $bad (v128.or (local.get $bad) (local.get $v)))
        (v128.store64_lane 0 (local.get $out) (i16x8.narrow_i32x4_u (local.get $v) (local.get $v)))
        (local.set $o2 (local.get $o1))
        (local.set $o1 (local.get $v))
        (local.set $out (i32.add (local.get $out) (i32.const 6)))
        (local.set $i (i32.add (local.get $i) (i32.const 1)))
        (br $atoms)))
    (v128.any_true (v128.and (local.get $bad) (v128.const i32x4 0xffff0000 0xffff0000 0xffff0000 0))))

  ;; classes(ref, near, n, cls): the hybrid class of every atom (the near rule of predict.ts:
  ;; d_k = max over axes |ref[i] - ref[i-k]|, class 2 if d2 < d1 and d2 <= near, else 1 if
  ;; d1 <= near, else 0) as one byte per atom at cls, 8 atoms per iteration: the 24 u16 of 8
  ;; atoms de-interleaved into x, y, z vectors (each the OR of three constant-mask swizzles, one
  ;; per source vector: cheaper in V8 than two-input shuffles), atoms i - 1 and i - 2 shifted in
  ;; from the previous group (byte-window shuffles), |a - b| as the OR of the two saturated
  ;; differences. Reads up to 48
  ;; bytes past the reference and writes up to 8 past cls[n - 1] (the driver's slack); atoms 0
  ;; and 1 (whose atoms -1 and -2 lie "infinitely far") are then set one by one.
  (func $classes (param $ref i32) (param $near i32) (param $n i32) (param $cls i32)
    (local $p i32) (local $end i32) (local $d i32) (local $t i32)
    (local $v0 v128) (local $v1 v128) (local $v2 v128) (local $x v128) (local $y v128) (local $z v128)
    (local $px v128) (local $py v128) (local $pz v128) (local $a v128) (local $b v128)
    (local $d1 v128) (local $d2 v128) (local $lt v128) (local $nv v128)
    (local.set $nv (i16x8.splat (local.get $near)))
    (local.set $p (local.get $cls))
    (local.set $end (i32.add (local.get $cls) (local.get $n)))
    (block $done
      (loop $groups
        (br_if $done (i32.ge_u (local.get $p) (local.get $end)))
        (local.set $v0 (v128.load (local.get $ref)))
        (local.set $v1 (v128.load offset=16 (local.get $ref)))
        (local.set $v2 (v128.load offset=32 (local.get $ref)))
        (local.set $x (v128.or (v128.or
          (i8x16.swizzle (local.get $v0) (v128.const i8x16 0 1 6 7 12 13 255 255 255 255 255 255 255 255 255 255))
          (i8x16.swizzle (local.get $v1) (v128.const i8x16 255 255 255 255 255 255 2 3 8 9 14 15 255 255 255 255)))
          (i8x16.swizzle (local.get $v2) (v128.const i8x16 255 255 255 255 255 255 255 255 255 255 255 255 4 5 10 11))))
        (local.set $y (v128.or (v128.or
          (i8x16.swizzle (local.get $v0) (v128.const i8x16 2 3 8 9 14 15 255 255 255 255 255 255 255 255 255 255))
          (i8x16.swizzle (local.get $v1) (v128.const i8x16 255 255 255 255 255 255 4 5 10 11 255 255 255 255 255 255)))
          (i8x16.swizzle (local.get $v2) (v128.const i8x16 255 255 255 255 255 255 255 255 255 255 0 1 6 7 12 13))))
        (local.set $z (v128.or (v128.or
          (i8x16.swizzle (local.get $v0) (v128.const i8x16 4 5 10 11 255 255 255 255 255 255 255 255 255 255 255 255))
          (i8x16.swizzle (local.get $v1) (v128.const i8x16 255 255 255 255 0 1 6 7 12 13 255 255 255 255 255 255)))
          (i8x16.swizzle (local.get $v2) (v128.const i8x16 255 255 255 255 255 255 255 255 255 255 2 3 8 9 14 15))))
        ;; d1: against atoms i - 1
        (local.set $a (i8x16.shuffle 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 (local.get $px) (local.get $x)))
        (local.set $d1 (v128.or (i16x8.sub_sat_u (local.get $x) (local.get $a)) (i16x8.sub_sat_u (local.get $a) (local.get $x))))
        (local.set $a (i8x16.shuffle 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 (local.get $py) (local.get $y)))
        (local.set $d1 (i16x8.max_u (local.get $d1) (v128.or (i16x8.sub_sat_u (local.get $y) (local.get $a)) (i16x8.sub_sat_u (local.get $a) (local.get $y)))))
        (local.set $a (i8x16.shuffle 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 (local.get $pz) (local.get $z)))
        (local.set $d1 (i16x8.max_u (local.get $d1) (v128.or (i16x8.sub_sat_u (local.get $z) (local.get $a)) (i16x8.sub_sat_u (local.get $a) (local.get $z)))))
        ;; d2: against atoms i - 2
        (local.set $b (i8x16.shuffle 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 (local.get $px) (local.get $x)))
        (local.set $d2 (v128.or (i16x8.sub_sat_u (local.get $x) (local.get $b)) (i16x8.sub_sat_u (local.get $b) (local.get $x))))
        (local.set $b (i8x16.shuffle 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 (local.get $py) (local.get $y)))
        (local.set $d2 (i16x8.max_u (local.get $d2) (v128.or (i16x8.sub_sat_u (local.get $y) (local.get $b)) (i16x8.sub_sat_u (local.get $b) (local.get $y)))))
        (local.set $b (i8x16.shuffle 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 (local.get $pz) (local.get $z)))
        (local.set $d2 (i16x8.max_u (local.get $d2) (v128.or (i16x8.sub_sat_u (local.get $z) (local.get $b)) (i16x8.sub_sat_u (local.get $b) (local.get $z)))))
        ;; class 2 where d2 < d1 and d2 <= near; class 1 where not (d2 < d1) and d1 <= near
        (local.set $lt (i16x8.lt_u (local.get $d2) (local.get $d1)))
        (v128.store64_lane 0 (local.get $p) (i8x16.narrow_i16x8_u
          (v128.or
            (v128.and (v128.and (local.get $lt) (i16x8.le_u (local.get $d2) (local.get $nv))) (v128.const i16x8 2 2 2 2 2 2 2 2))
            (v128.and (v128.andnot (i16x8.le_u (local.get $d1) (local.get $nv)) (local.get $lt)) (v128.const i16x8 1 1 1 1 1 1 1 1)))
          (local.get $v0)))
        (local.set $px (local.get $x)) (local.set $py (local.get $y)) (local.set $pz (local.get $z))
        (local.set $ref (i32.add (local.get $ref) (i32.const 48)))
        (local.set $p (i32.add (local.get $p) (i32.const 8)))
        (br $groups)))
    (if (i32.eqz (local.get $n)) (then (return)))
    (i32.store8 (local.get $cls) (i32.const 0))
    (if (i32.lt_u (local.get $n) (i32.const 2)) (then (return)))
    ;; atom 1: d1 = max |ref_1 - ref_0| (its d2 is infinite), ref rewound to atom 0
    (local.set $ref (i32.sub (local.get $ref) (i32.mul (i32.sub (local.get $p) (local.get $cls)) (i32.const 6))))
    (local.set $t (i32.sub (i32.load16_u offset=6 (local.get $ref)) (i32.load16_u (local.get $ref))))
    (local.set $d (select (local.get $t) (i32.sub (i32.const 0) (local.get $t)) (i32.ge_s (local.get $t) (i32.const 0))))
    (local.set $t (i32.sub (i32.load16_u offset=8 (local.get $ref)) (i32.load16_u offset=2 (local.get $ref))))
    (local.set $t (select (local.get $t) (i32.sub (i32.const 0) (local.get $t)) (i32.ge_s (local.get $t) (i32.const 0))))
    (local.set $d (select (local.get $d) (local.get $t) (i32.gt_s (local.get $d) (local.get $t))))
    (local.set $t (i32.sub (i32.load16_u offset=10 (local.get $ref)) (i32.load16_u offset=4 (local.get $ref))))
    (local.set $t (select (local.get $t) (i32.sub (i32.const 0) (local.get $t)) (i32.ge_s (local.get $t) (i32.const 0))))
    (local.set $d (select (local.get $d) (local.get $t) (i32.gt_s (local.get $d) (local.get $t))))
    (i32.store8 offset=1 (local.get $cls) (i32.le_s (local.get $d) (local.get $near))))

  ;; hybrid(za, ma, zb, mb, ref, near, out, n, cls): delta frames. Classes from the reference
  ;; ($classes, into the n + 8 bytes at cls); class 0 predicts the reference atom (stream A),
  ;; class c atom i - c of this frame (stream B). Needs ma + mb = 3n (checked by the driver) and
  ;; 12n + 16 readable bytes at za and at zb (corrupt classes may run a pointer past its stream's
  ;; values; the result is then discarded). Status 2 / 3 when the classes need more values than
  ;; stream A / B holds (with ma + mb = 3n exactly one of them runs out first, as in JavaScript).
  (func (export "hybrid") (param $za i32) (param $ma i32) (param $zb i32) (param $mb i32) (param $ref i32)
    (param $near i32) (param $out i32) (param $n i32) (param $cls i32) (result i32)
    (local $end i32) (local $c i32) (local $far i32) (local $src i32) (local $nf i32) (local $t i32) (local $za0 i32)
    (local $res v128) (local $rv v128) (local $v v128) (local $o1 v128) (local $o2 v128) (local $bad v128) (local $one v128)
    (local.set $za0 (local.get $za))
    (call $classes (local.get $ref) (local.get $near) (local.get $n) (local.get $cls))
    (local.set $one (v128.const i32x4 1 1 1 1))
    (local.set $end (i32.add (local.get $cls) (local.get $n)))
    ;; two atoms per iteration (the step below, written out twice), then the odd one
    (block $done
      (loop $pairs
        (br_if $done (i32.gt_s (i32.add (local.get $cls) (i32.const 2)) (local.get $end)))
        (local.set $c (i32.load8_u (local.get $cls)))
        (local.set $far (i32.eqz (local.get $c)))
        (local.set $src (select (local.get $za) (local.get $zb) (local.get $far)))
        (local.set $t (i32.mul (local.get $far) (i32.const 12)))
        (local.set $za (i32.add (local.get $za) (local.get $t)))
        (local.set $zb (i32.sub (i32.add (local.get $zb) (i32.const 12)) (local.get $t)))
        (local.set $res (v128.load (local.get $src)))
        (local.set $rv (i32x4.extend_low_i16x8_u (v128.load64_zero (local.get $ref))))
        (local.set $v (i32x4.add
          (select (result v128) (local.get $rv)
            (select (result v128) (local.get $o1) (local.get $o2) (i32.eq (local.get $c) (i32.const 1)))
            (local.get $far))
          (v128.xor (i32x4.shr_u (local.get $res) (i32.const 1)) (i32x4.neg (v128.and (local.get $res) (local.get $one))))))
        (local.set $bad (v128.or (local.get $bad) (local.get $v)))
        (v128.store64_lane 0 (local.get $out) (i16x8.narrow_i32x4_u (local.get $v) (local.get $v)))
        (local.set $o2 (local.get $o1))
        (local.set $o1 (local.get $v))
        (local.set $c (i32.load8_u offset=1 (local.get $cls)))
        (local.set $far (i32.eqz (local.get $c)))
        (local.set $src (select (local.get $za) (local.get $zb) (local.get $far)))
        (local.set $t (i32.mul (local.get $far) (i32.const 12)))
        (local.set $za (i32.add (local.get $za) (local.get $t)))
        (local.set $zb (i32.sub (i32.add (local.get $zb) (i32.const 12)) (local.get $t)))
        (local.set $res (v128.load (local.get $src)))
        (local.set $rv (i32x4.extend_low_i16x8_u (v128.load64_zero offset=6 (local.get $ref))))
        (local.set $v (i32x4.add
          (select (result v128) (local.get $rv)
            (select (result v128) (local.get $o1) (local.get $o2) (i32.eq (local.get $c) (i32.const 1)))
            (local.get $far))
          (v128.xor (i32x4.shr_u (local.get $res) (i32.const 1)) (i32x4.neg (v128.and (local.get $res) (local.get $one))))))
        (local.set $bad (v128.or (local.get $bad) (local.get $v)))
        (v128.store64_lane offset=6 0 (local.get $out) (i16x8.narrow_i32x4_u (local.get $v) (local.get $v)))
        (local.set $o2 (local.get $o1))
        (local.set $o1 (local.get $v))
        (local.set $out (i32.add (local.get $out) (i32.const 12)))
        (local.set $ref (i32.add (local.get $ref) (i32.const 12)))
        (local.set $cls (i32.add (local.get $cls) (i32.const 2)))
        (br $pairs)))
    (if (i32.lt_u (local.get $cls) (local.get $end)) (then
        (local.set $c (i32.load8_u (local.get $cls)))
        (local.set $far (i32.eqz (local.get $c)))
        (local.set $src (select (local.get $za) (local.get $zb) (local.get $far)))
        (local.set $t (i32.mul (local.get $far) (i32.const 12)))
        (local.set $za (i32.add (local.get $za) (local.get $t)))
        (local.set $zb (i32.sub (i32.add (local.get $zb) (i32.const 12)) (local.get $t)))
        (local.set $res (v128.load (local.get $src)))
        (local.set $rv (i32x4.extend_low_i16x8_u (v128.load64_zero (local.get $ref))))
        (local.set $v (i32x4.add
          (select (result v128) (local.get $rv)
            (select (result v128) (local.get $o1) (local.get $o2) (i32.eq (local.get $c) (i32.const 1)))
            (local.get $far))
          (v128.xor (i32x4.shr_u (local.get $res) (i32.const 1)) (i32x4.neg (v128.and (local.get $res) (local.get $one))))))
        (local.set $bad (v128.or (local.get $bad) (local.get $v)))
        (v128.store64_lane 0 (local.get $out) (i16x8.narrow_i32x4_u (local.get $v) (local.get $v)))
        (local.set $o2 (local.get $o1))
        (local.set $o1 (local.get $v))
    ))
    ;; 3 × the class-0 atoms: za advanced 12 bytes per class-0 atom
    (local.set $nf (i32.shr_u (i32.sub (local.get $za) (local.get $za0)) (i32.const 2)))
    (if (i32.gt_u (local.get $nf) (local.get $ma)) (then (return (i32.const 2))))
    (if (i32.lt_u (local.get $nf) (local.get $ma)) (then (return (i32.const 3))))
    (v128.any_true (v128.and (local.get $bad) (v128.const i32x4 0xffff0000 0xffff0000 0xffff0000 0))))
)
