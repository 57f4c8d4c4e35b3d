;; WebAssembly (SIMD) kernels of the server's per-frame position work, compiled by
;; scripts/gen-wasm.ts into src/positions-wasm-bytes.ts and driven by src/positions-wasm.ts, which
;; copies the inputs in and the results out:
;;
;;   interleave  planar x[], y[], z[] (a DCD frame's three blocks) -> interleaved xyz, plus the
;;               per-axis min and max with NaN skipped (src/positions.ts interleaveAxes)
;;   quantize    interleaved float32 xyz -> u16 levels (src/quantize.ts quantizeInterleaved)
;;
;; --- quantize ---
;;
;; Same levels as the JavaScript loop, bit for bit. The arithmetic is float64: each float32 is
;; widened exactly, and t = (v - min) · scale is computed in float64 as JavaScript computes it.
;; The level is floor(t + 0.5), less 1 when t + 0.5 rounded up to that integer in float64
;; (floor(t + 0.5) - 0.5 > t, exact for integers >= 1; t = 0.49999999999999994 is the case),
;; which is Math.round(t). The clamp to 0..65535 costs nothing: i32x4.trunc_sat_f64x2_s_zero
;; saturates (NaN -> 0) and i16x8.narrow_i32x4_u clamps signed i32 to 0..65535, so t <= 0 or NaN
;; gives 0 and t >= 65535 gives 65535, as in the JavaScript loop.
;;
;; Loop: four atoms (12 floats) per step, as six float64 pairs, each a 64-bit load widened to one
;; f64x2. With x y z cycling, the pairs are (x,y) (z,x) (y,z) (x,y) (z,x) (y,z): three constant
;; pairs of (min, scale) serve every step. The 12 levels go out as one v128 (8 u16) and one 64-bit
;; lane (4 u16). Unrolled (not a loop over pairs with rotated constants): 959 k atoms in ~4 ms
;; against ~7.5 on the dev machine. `n3` (the float count) must be a multiple of 12; the driver
;; does the last 0..3 atoms in JavaScript. src and dst need no alignment.
(module
  (memory (export "memory") 1)

  ;; quantize(src, n3, dst, mx, my, mz, sx, sy, sz): n3 float32 at src -> n3 u16 at dst
  (func (export "quantize") (param $src i32) (param $n3 i32) (param $dst i32)
    (param $mx f64) (param $my f64) (param $mz f64) (param $sx f64) (param $sy f64) (param $sz f64)
    (local $end i32) (local $t v128) (local $r v128) (local $half v128) (local $one v128)
    (local $m0 v128) (local $m1 v128) (local $m2 v128) (local $s0 v128) (local $s1 v128) (local $s2 v128)
    (local $q0 v128) (local $q1 v128) (local $q2 v128) (local $q3 v128) (local $q4 v128) (local $q5 v128) (local $a v128) (local $b v128) (local $c v128)
    (local.set $half (f64x2.splat (f64.const 0.5)))
    (local.set $one (f64x2.splat (f64.const 1)))
    ;; (min, scale) of the pairs (x,y), (z,x), (y,z)
    (local.set $m0 (f64x2.replace_lane 1 (f64x2.splat (local.get $mx)) (local.get $my)))
    (local.set $m1 (f64x2.replace_lane 1 (f64x2.splat (local.get $mz)) (local.get $mx)))
    (local.set $m2 (f64x2.replace_lane 1 (f64x2.splat (local.get $my)) (local.get $mz)))
    (local.set $s0 (f64x2.replace_lane 1 (f64x2.splat (local.get $sx)) (local.get $sy)))
    (local.set $s1 (f64x2.replace_lane 1 (f64x2.splat (local.get $sz)) (local.get $sx)))
    (local.set $s2 (f64x2.replace_lane 1 (f64x2.splat (local.get $sy)) (local.get $sz)))
    (local.set $end (i32.add (local.get $src) (i32.shl (local.get $n3) (i32.const 2))))
    (block $done
      (loop $step
        (br_if $done (i32.ge_u (local.get $src) (local.get $end)))
        ;; x0 y0: t = (v - min) · scale; r = floor(t + 0.5), less 1 where r - 0.5 > t
        (local.set $t (f64x2.mul (f64x2.sub (f64x2.promote_low_f32x4 (v128.load64_zero offset=0 align=4 (local.get $src))) (local.get $m0)) (local.get $s0)))
        (local.set $r (f64x2.floor (f64x2.add (local.get $t) (local.get $half))))
        (local.set $r (f64x2.sub (local.get $r) (v128.and (f64x2.gt (f64x2.sub (local.get $r) (local.get $half)) (local.get $t)) (local.get $one))))
        (local.set $q0 (i32x4.trunc_sat_f64x2_s_zero (local.get $r)))
        ;; z0 x1: t = (v - min) · scale; r = floor(t + 0.5), less 1 where r - 0.5 > t
        (local.set $t (f64x2.mul (f64x2.sub (f64x2.promote_low_f32x4 (v128.load64_zero offset=8 align=4 (local.get $src))) (local.get $m1)) (local.get $s1)))
        (local.set $r (f64x2.floor (f64x2.add (local.get $t) (local.get $half))))
        (local.set $r (f64x2.sub (local.get $r) (v128.and (f64x2.gt (f64x2.sub (local.get $r) (local.get $half)) (local.get $t)) (local.get $one))))
        (local.set $q1 (i32x4.trunc_sat_f64x2_s_zero (local.get $r)))
        ;; y1 z1: t = (v - min) · scale; r = floor(t + 0.5), less 1 where r - 0.5 > t
        (local.set $t (f64x2.mul (f64x2.sub (f64x2.promote_low_f32x4 (v128.load64_zero offset=16 align=4 (local.get $src))) (local.get $m2)) (local.get $s2)))
        (local.set $r (f64x2.floor (f64x2.add (local.get $t) (local.get $half))))
        (local.set $r (f64x2.sub (local.get $r) (v128.and (f64x2.gt (f64x2.sub (local.get $r) (local.get $half)) (local.get $t)) (local.get $one))))
        (local.set $q2 (i32x4.trunc_sat_f64x2_s_zero (local.get $r)))
        ;; x2 y2: t = (v - min) · scale; r = floor(t + 0.5), less 1 where r - 0.5 > t
        (local.set $t (f64x2.mul (f64x2.sub (f64x2.promote_low_f32x4 (v128.load64_zero offset=24 align=4 (local.get $src))) (local.get $m0)) (local.get $s0)))
        (local.set $r (f64x2.floor (f64x2.add (local.get $t) (local.get $half))))
        (local.set $r (f64x2.sub (local.get $r) (v128.and (f64x2.gt (f64x2.sub (local.get $r) (local.get $half)) (local.get $t)) (local.get $one))))
        (local.set $q3 (i32x4.trunc_sat_f64x2_s_zero (local.get $r)))
        ;; z2 x3: t = (v - min) · scale; r = floor(t + 0.5), less 1 where r - 0.5 > t
        (local.set $t (f64x2.mul (f64x2.sub (f64x2.promote_low_f32x4 (v128.load64_zero offset=32 align=4 (local.get $src))) (local.get $m1)) (local.get $s1)))
        (local.set $r (f64x2.floor (f64x2.add (local.get $t) (local.get $half))))
        (local.set $r (f64x2.sub (local.get $r) (v128.and (f64x2.gt (f64x2.sub (local.get $r) (local.get $half)) (local.get $t)) (local.get $one))))
        (local.set $q4 (i32x4.trunc_sat_f64x2_s_zero (local.get $r)))
        ;; y3 z3: t = (v - min) · scale; r = floor(t + 0.5), less 1 where r - 0.5 > t
        (local.set $t (f64x2.mul (f64x2.sub (f64x2.promote_low_f32x4 (v128.load64_zero offset=40 align=4 (local.get $src))) (local.get $m2)) (local.get $s2)))
        (local.set $r (f64x2.floor (f64x2.add (local.get $t) (local.get $half))))
        (local.set $r (f64x2.sub (local.get $r) (v128.and (f64x2.gt (f64x2.sub (local.get $r) (local.get $half)) (local.get $t)) (local.get $one))))
        (local.set $q5 (i32x4.trunc_sat_f64x2_s_zero (local.get $r)))
        ;; the levels side by side (each q has two), narrowed to u16 with the clamp
        (local.set $a (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 20 21 22 23 (local.get $q0) (local.get $q1)))
        (local.set $b (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 20 21 22 23 (local.get $q2) (local.get $q3)))
        (local.set $c (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 20 21 22 23 (local.get $q4) (local.get $q5)))
        (v128.store align=2 (local.get $dst) (i16x8.narrow_i32x4_u (local.get $a) (local.get $b)))
        (v128.store64_lane offset=16 align=2 0 (local.get $dst) (i16x8.narrow_i32x4_u (local.get $c) (local.get $c)))
        (local.set $src (i32.add (local.get $src) (i32.const 48)))
        (local.set $dst (i32.add (local.get $dst) (i32.const 24)))
        (br $step))))
;; --- interleave ---
  ;;
  ;; interleave(x, y, z, n, dst, acc): the n float32 of each block at x, y, z (n a multiple of 4)
  ;; -> 3n float32 at dst (x0 y0 z0 x1 ...), and at acc six f32x4 accumulators: min of x, y, z,
  ;; then max of x, y, z, each over the lanes j = 0..3 mod 4 (the driver reduces the lanes). The
  ;; accumulators start at +Infinity / -Infinity; f32x4.pmin(acc, v) is v < acc ? v : acc and
  ;; pmax(acc, v) is acc < v ? v : acc, so a NaN coordinate never replaces a number.
  ;; Four atoms per step: [x0 y0 z0 x1] [y1 z1 x2 y2] [z2 x3 y3 z3] from two shuffles each.
  (func (export "interleave") (param $x i32) (param $y i32) (param $z i32) (param $n i32) (param $dst i32) (param $acc i32)
    (local $end i32) (local $vx v128) (local $vy v128) (local $vz v128) (local $t v128)
    (local $x0 v128) (local $y0 v128) (local $z0 v128) (local $x1 v128) (local $y1 v128) (local $z1 v128)
    (local.set $x0 (f32x4.splat (f32.const inf)))
    (local.set $y0 (local.get $x0))
    (local.set $z0 (local.get $x0))
    (local.set $x1 (f32x4.splat (f32.const -inf)))
    (local.set $y1 (local.get $x1))
    (local.set $z1 (local.get $x1))
    (local.set $end (i32.add (local.get $x) (i32.shl (local.get $n) (i32.const 2))))
    (block $done
      (loop $step
        (br_if $done (i32.ge_u (local.get $x) (local.get $end)))
        (local.set $vx (v128.load align=4 (local.get $x)))
        (local.set $vy (v128.load align=4 (local.get $y)))
        (local.set $vz (v128.load align=4 (local.get $z)))
        (local.set $x0 (f32x4.pmin (local.get $x0) (local.get $vx)))
        (local.set $y0 (f32x4.pmin (local.get $y0) (local.get $vy)))
        (local.set $z0 (f32x4.pmin (local.get $z0) (local.get $vz)))
        (local.set $x1 (f32x4.pmax (local.get $x1) (local.get $vx)))
        (local.set $y1 (f32x4.pmax (local.get $y1) (local.get $vy)))
        (local.set $z1 (f32x4.pmax (local.get $z1) (local.get $vz)))
        ;; [x0 y0 x1 y1] -> [x0 y0 z0 x1]
        (local.set $t (i8x16.shuffle 0 1 2 3 16 17 18 19 4 5 6 7 20 21 22 23 (local.get $vx) (local.get $vy)))
        (v128.store align=4 (local.get $dst)
          (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 8 9 10 11 (local.get $t) (local.get $vz)))
        ;; [y1 z1 y2 z2] -> [y1 z1 x2 y2]
        (local.set $t (i8x16.shuffle 4 5 6 7 20 21 22 23 8 9 10 11 24 25 26 27 (local.get $vy) (local.get $vz)))
        (v128.store offset=16 align=4 (local.get $dst)
          (i8x16.shuffle 0 1 2 3 4 5 6 7 24 25 26 27 8 9 10 11 (local.get $t) (local.get $vx)))
        ;; [z2 x3 z3 .] -> [z2 x3 y3 z3]
        (local.set $t (i8x16.shuffle 8 9 10 11 28 29 30 31 12 13 14 15 12 13 14 15 (local.get $vz) (local.get $vx)))
        (v128.store offset=32 align=4 (local.get $dst)
          (i8x16.shuffle 0 1 2 3 4 5 6 7 28 29 30 31 8 9 10 11 (local.get $t) (local.get $vy)))
        (local.set $x (i32.add (local.get $x) (i32.const 16)))
        (local.set $y (i32.add (local.get $y) (i32.const 16)))
        (local.set $z (i32.add (local.get $z) (i32.const 16)))
        (local.set $dst (i32.add (local.get $dst) (i32.const 48)))
        (br $step)))
    (v128.store align=4 (local.get $acc) (local.get $x0))
    (v128.store offset=16 align=4 (local.get $acc) (local.get $y0))
    (v128.store offset=32 align=4 (local.get $acc) (local.get $z0))
    (v128.store offset=48 align=4 (local.get $acc) (local.get $x1))
    (v128.store offset=64 align=4 (local.get $acc) (local.get $y1))
    (v128.store offset=80 align=4 (local.get $acc) (local.get $z1)))
)
