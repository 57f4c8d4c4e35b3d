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
;; driver places the streams (each followed by >= 32 readable bytes), the class map, the
;; reference, the output and the scratch arrays above 16384.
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

  ;; spatial(za, zb, map, out, n): key frames. Class c of atom i from the 2-bit map (checked by
  ;; the driver); class 0 predicts atom i - 1 (0 for atom 0) from stream A, class c atom i - c
  ;; from stream B. Branch-free: both stream pointers advance by select, the two previous atoms
  ;; stay in locals.
  (func (export "spatial") (param $za i32) (param $zb i32) (param $map i32) (param $out i32) (param $n i32) (result i32)
    (local $bad i32) (local $word i32) (local $i i32) (local $k i32) (local $c i32) (local $far i32)
    (local $src i32) (local $t i32) (local $v i32) (local $two i32)
    (local $o1x i32) (local $o1y i32) (local $o1z i32) (local $o2x i32) (local $o2y i32) (local $o2z i32)
    (if (i32.eqz (local.get $n)) (then (return (i32.const 0))))
    ;; atom 0: q = unzigzag(A[0..2])
    (local.set $t (i32.load (local.get $za)))
    (local.set $v (i32.xor (i32.shr_u (local.get $t) (i32.const 1)) (i32.sub (i32.const 0) (i32.and (local.get $t) (i32.const 1)))))
    (local.set $bad (local.get $v))
    (i32.store16 (local.get $out) (local.get $v))
    (local.set $o1x (i32.and (local.get $v) (i32.const 0xffff)))
    (local.set $t (i32.load offset=4 (local.get $za)))
    (local.set $v (i32.xor (i32.shr_u (local.get $t) (i32.const 1)) (i32.sub (i32.const 0) (i32.and (local.get $t) (i32.const 1)))))
    (local.set $bad (i32.or (local.get $bad) (local.get $v)))
    (i32.store16 offset=2 (local.get $out) (local.get $v))
    (local.set $o1y (i32.and (local.get $v) (i32.const 0xffff)))
    (local.set $t (i32.load offset=8 (local.get $za)))
    (local.set $v (i32.xor (i32.shr_u (local.get $t) (i32.const 1)) (i32.sub (i32.const 0) (i32.and (local.get $t) (i32.const 1)))))
    (local.set $bad (i32.or (local.get $bad) (local.get $v)))
    (i32.store16 offset=4 (local.get $out) (local.get $v))
    (local.set $o1z (i32.and (local.get $v) (i32.const 0xffff)))
    (local.set $za (i32.add (local.get $za) (i32.const 12)))
    (local.set $word (i32.shr_u (i32.load (local.get $map)) (i32.const 2)))
    (local.set $i (i32.const 1))
    (local.set $k (i32.add (local.get $out) (i32.const 6)))
    (block $done
      (loop $atoms
        (br_if $done (i32.ge_u (local.get $i) (local.get $n)))
        (if (i32.eqz (i32.and (local.get $i) (i32.const 15)))
          (then (local.set $word (i32.load (i32.add (local.get $map) (i32.shl (i32.shr_u (local.get $i) (i32.const 4)) (i32.const 2)))))))
        (local.set $c (i32.and (local.get $word) (i32.const 3)))
        (local.set $word (i32.shr_u (local.get $word) (i32.const 2)))
        (local.set $far (i32.eqz (local.get $c)))
        (local.set $src (select (local.get $za) (local.get $zb) (local.get $far)))
        ;; prediction: atom i - max(c, 1), kept in locals (o1 = atom i - 1, o2 = atom i - 2)
        (local.set $two (i32.eq (local.get $c) (i32.const 2)))
        (local.set $za (i32.add (local.get $za) (i32.mul (local.get $far) (i32.const 12))))
        (local.set $zb (i32.add (local.get $zb) (i32.mul (i32.xor (local.get $far) (i32.const 1)) (i32.const 12))))
        (local.set $t (i32.load (local.get $src)))
        (local.set $v (i32.add (select (local.get $o2x) (local.get $o1x) (local.get $two))
          (i32.xor (i32.shr_u (local.get $t) (i32.const 1)) (i32.sub (i32.const 0) (i32.and (local.get $t) (i32.const 1))))))
        (local.set $bad (i32.or (local.get $bad) (local.get $v)))
        (local.set $o2x (local.get $o1x))
        (local.set $o1x (i32.and (local.get $v) (i32.const 0xffff)))
        (i32.store16 (local.get $k) (local.get $v))
        (local.set $t (i32.load offset=4 (local.get $src)))
        (local.set $v (i32.add (select (local.get $o2y) (local.get $o1y) (local.get $two))
          (i32.xor (i32.shr_u (local.get $t) (i32.const 1)) (i32.sub (i32.const 0) (i32.and (local.get $t) (i32.const 1))))))
        (local.set $bad (i32.or (local.get $bad) (local.get $v)))
        (local.set $o2y (local.get $o1y))
        (local.set $o1y (i32.and (local.get $v) (i32.const 0xffff)))
        (i32.store16 offset=2 (local.get $k) (local.get $v))
        (local.set $t (i32.load offset=8 (local.get $src)))
        (local.set $v (i32.add (select (local.get $o2z) (local.get $o1z) (local.get $two))
          (i32.xor (i32.shr_u (local.get $t) (i32.const 1)) (i32.sub (i32.const 0) (i32.and (local.get $t) (i32.const 1))))))
        (local.set $bad (i32.or (local.get $bad) (local.get $v)))
        (local.set $o2z (local.get $o1z))
        (local.set $o1z (i32.and (local.get $v) (i32.const 0xffff)))
        (i32.store16 offset=4 (local.get $k) (local.get $v))
        (local.set $i (i32.add (local.get $i) (i32.const 1)))
        (local.set $k (i32.add (local.get $k) (i32.const 6)))
        (br $atoms)))
    (i32.ne (i32.and (local.get $bad) (i32.const 0xffff0000)) (i32.const 0)))

  ;; hybrid(za, ma, zb, mb, ref, near, out, n): delta frames. Classes from the reference (the
  ;; near rule of predict.ts: d_k = max over axes |ref[i] - ref[i-k]|, class 2 if d2 < d1 and
  ;; d2 <= near, else 1 if d1 <= near, else 0; atom -1 and -2 sit 0x40000 away); class 0 predicts
  ;; the reference atom (stream A), class c atom i - c of this frame (stream B). Status 2 / 3
  ;; when stream A / B (ma / mb values) ends before the classes do.
  (func (export "hybrid") (param $za i32) (param $ma i32) (param $zb i32) (param $mb i32) (param $ref i32)
    (param $near i32) (param $out i32) (param $n i32) (result i32)
    (local $bad i32) (local $i i32) (local $k i32) (local $r i32)
    (local $x i32) (local $y i32) (local $z i32) (local $x1 i32) (local $y1 i32) (local $z1 i32)
    (local $x2 i32) (local $y2 i32) (local $z2 i32) (local $d1 i32) (local $d2 i32) (local $t i32)
    (local $c i32) (local $far i32) (local $ua i32) (local $ub i32) (local $src i32) (local $pred i32)
    (local $v i32) (local $p0 i32) (local $p1 i32) (local $p2 i32) (local $near1 i32)
    (local $o1x i32) (local $o1y i32) (local $o1z i32) (local $o2x i32) (local $o2y i32) (local $o2z i32)
    (local.set $x1 (i32.const 0x40000)) (local.set $y1 (i32.const 0x40000)) (local.set $z1 (i32.const 0x40000))
    (local.set $x2 (i32.const 0x40000)) (local.set $y2 (i32.const 0x40000)) (local.set $z2 (i32.const 0x40000))
    (local.set $k (local.get $out))
    (local.set $r (local.get $ref))
    (block $done
      (loop $atoms
        (br_if $done (i32.ge_u (local.get $i) (local.get $n)))
        (local.set $x (i32.load16_u (local.get $r)))
        (local.set $y (i32.load16_u offset=2 (local.get $r)))
        (local.set $z (i32.load16_u offset=4 (local.get $r)))
        ;; d1 = max |ref_i - ref_{i-1}|
        (local.set $t (i32.sub (local.get $x) (local.get $x1)))
        (local.set $d1 (select (local.get $t) (i32.sub (i32.const 0) (local.get $t)) (i32.ge_s (local.get $t) (i32.const 0))))
        (local.set $t (i32.sub (local.get $y) (local.get $y1)))
        (local.set $t (select (local.get $t) (i32.sub (i32.const 0) (local.get $t)) (i32.ge_s (local.get $t) (i32.const 0))))
        (local.set $d1 (select (local.get $d1) (local.get $t) (i32.gt_s (local.get $d1) (local.get $t))))
        (local.set $t (i32.sub (local.get $z) (local.get $z1)))
        (local.set $t (select (local.get $t) (i32.sub (i32.const 0) (local.get $t)) (i32.ge_s (local.get $t) (i32.const 0))))
        (local.set $d1 (select (local.get $d1) (local.get $t) (i32.gt_s (local.get $d1) (local.get $t))))
        ;; d2 = max |ref_i - ref_{i-2}|
        (local.set $t (i32.sub (local.get $x) (local.get $x2)))
        (local.set $d2 (select (local.get $t) (i32.sub (i32.const 0) (local.get $t)) (i32.ge_s (local.get $t) (i32.const 0))))
        (local.set $t (i32.sub (local.get $y) (local.get $y2)))
        (local.set $t (select (local.get $t) (i32.sub (i32.const 0) (local.get $t)) (i32.ge_s (local.get $t) (i32.const 0))))
        (local.set $d2 (select (local.get $d2) (local.get $t) (i32.gt_s (local.get $d2) (local.get $t))))
        (local.set $t (i32.sub (local.get $z) (local.get $z2)))
        (local.set $t (select (local.get $t) (i32.sub (i32.const 0) (local.get $t)) (i32.ge_s (local.get $t) (i32.const 0))))
        (local.set $d2 (select (local.get $d2) (local.get $t) (i32.gt_s (local.get $d2) (local.get $t))))
        ;; c = d2 < d1 ? (d2 <= near ? 2 : 0) : (d1 <= near ? 1 : 0)
        (local.set $c
          (select
            (select (i32.const 2) (i32.const 0) (i32.le_s (local.get $d2) (local.get $near)))
            (select (i32.const 1) (i32.const 0) (i32.le_s (local.get $d1) (local.get $near)))
            (i32.lt_s (local.get $d2) (local.get $d1))))
        (local.set $x2 (local.get $x1)) (local.set $y2 (local.get $y1)) (local.set $z2 (local.get $z1))
        (local.set $x1 (local.get $x)) (local.set $y1 (local.get $y)) (local.set $z1 (local.get $z))
        (local.set $far (i32.eqz (local.get $c)))
        ;; stream bookkeeping first: never read past a stream
        (local.set $ua (i32.add (local.get $ua) (i32.mul (local.get $far) (i32.const 3))))
        (local.set $ub (i32.add (local.get $ub) (i32.mul (i32.xor (local.get $far) (i32.const 1)) (i32.const 3))))
        (if (i32.gt_u (local.get $ua) (local.get $ma)) (then (return (i32.const 2))))
        (if (i32.gt_u (local.get $ub) (local.get $mb)) (then (return (i32.const 3))))
        (local.set $src (select (local.get $za) (local.get $zb) (local.get $far)))
        (local.set $za (i32.add (local.get $za) (i32.mul (local.get $far) (i32.const 12))))
        (local.set $zb (i32.add (local.get $zb) (i32.mul (i32.xor (local.get $far) (i32.const 1)) (i32.const 12))))
        ;; predictions: the reference atom (class 0) or atom i - c of this frame, whose u16 values
        ;; are kept in locals (o1 = atom i - 1, o2 = atom i - 2: no store-to-load round trip)
        (local.set $near1 (i32.eq (local.get $c) (i32.const 1)))
        (local.set $p0 (select (local.get $x) (select (local.get $o1x) (local.get $o2x) (local.get $near1)) (local.get $far)))
        (local.set $p1 (select (local.get $y) (select (local.get $o1y) (local.get $o2y) (local.get $near1)) (local.get $far)))
        (local.set $p2 (select (local.get $z) (select (local.get $o1z) (local.get $o2z) (local.get $near1)) (local.get $far)))
        (local.set $o2x (local.get $o1x)) (local.set $o2y (local.get $o1y)) (local.set $o2z (local.get $o1z))
        (local.set $t (i32.load (local.get $src)))
        (local.set $v (i32.add (local.get $p0)
          (i32.xor (i32.shr_u (local.get $t) (i32.const 1)) (i32.sub (i32.const 0) (i32.and (local.get $t) (i32.const 1))))))
        (local.set $bad (i32.or (local.get $bad) (local.get $v)))
        (i32.store16 (local.get $k) (local.get $v))
        (local.set $o1x (i32.and (local.get $v) (i32.const 0xffff)))
        (local.set $t (i32.load offset=4 (local.get $src)))
        (local.set $v (i32.add (local.get $p1)
          (i32.xor (i32.shr_u (local.get $t) (i32.const 1)) (i32.sub (i32.const 0) (i32.and (local.get $t) (i32.const 1))))))
        (local.set $bad (i32.or (local.get $bad) (local.get $v)))
        (i32.store16 offset=2 (local.get $k) (local.get $v))
        (local.set $o1y (i32.and (local.get $v) (i32.const 0xffff)))
        (local.set $t (i32.load offset=8 (local.get $src)))
        (local.set $v (i32.add (local.get $p2)
          (i32.xor (i32.shr_u (local.get $t) (i32.const 1)) (i32.sub (i32.const 0) (i32.and (local.get $t) (i32.const 1))))))
        (local.set $bad (i32.or (local.get $bad) (local.get $v)))
        (i32.store16 offset=4 (local.get $k) (local.get $v))
        (local.set $o1z (i32.and (local.get $v) (i32.const 0xffff)))
        (local.set $i (i32.add (local.get $i) (i32.const 1)))
        (local.set $k (i32.add (local.get $k) (i32.const 6)))
        (local.set $r (i32.add (local.get $r) (i32.const 6)))
        (br $atoms)))
    (i32.ne (i32.and (local.get $bad) (i32.const 0xffff0000)) (i32.const 0)))
)
