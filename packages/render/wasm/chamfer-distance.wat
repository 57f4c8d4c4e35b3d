;; Chessboard distance transform of a u8 grid, in place: the two raster passes of the
;; 26-neighbourhood chamfer of @vizstream/grid emptySpaceDistance (unit weights), 16 cells per SIMD
;; instruction along x.
;;
;; Memory layout (the caller's): at `base`, a padded volume of (nx + 2) × (ny + 2) × (nz + 2)
;; bytes, x fastest, whose border cells hold 255 (they never lower a distance: 255 + 1 saturates)
;; and whose interior holds 0 for a non-empty cell and the cap (≤ 255) for an empty one. nx ≥ 16.
;;
;; Per pass and row, the vector step takes the minimum over the 12 neighbours in the previous row
;; and the previous slab (x - 1 .. x + 1; the next ones in the backward pass), which are final
;; already, plus one; then a scalar scan along the row adds the neighbour at x - 1 (x + 1), whose
;; value depends on the cell before it. Together that is exactly the sequential recurrence of the
;; JavaScript chamfer. A row's last 16-cell chunk is aligned to its end and may overlap the one
;; before it: the step is idempotent, so recomputing those cells changes nothing.
;;
;; `octant` runs the directional transform of @vizstream/grid emptySpaceOctantDistance on the same
;; padded layout (border 255 = beyond the grid, which counts as empty): one pass towards -s, where
;; s = (sx, sy, sz) = (±1, ±1, ±1) is the octant's direction; per row the vector step takes the
;; minimum over the 6 forward neighbours in other rows (c + r, c + q, c + r + q and the same
;; shifted by sx), then a vector min-plus scan adds the neighbour at x + sx (scanDown / scanUp). `codes` then ORs the 4-bit
;; code of every interior cell's distance into a u32 per cell (unpadded, x fastest).
(module
  (memory (export "memory") 1)

  ;; cell[c..c+15] = min(cell, 1 + min of the 3 cells around c + r and the 9 around c + s).
  (func $step (param $c i32) (param $r i32) (param $s i32) (param $px i32)
    (local $b i32) (local $m v128)
    (local.set $b (i32.add (local.get $c) (local.get $r)))
    (local.set $m
      (i8x16.min_u
        (v128.load (i32.sub (local.get $b) (i32.const 1)))
        (i8x16.min_u (v128.load (local.get $b)) (v128.load (i32.add (local.get $b) (i32.const 1))))))
    (local.set $b (i32.sub (i32.add (local.get $c) (local.get $s)) (local.get $px)))
    (local.set $m (i8x16.min_u (local.get $m)
      (i8x16.min_u
        (v128.load (i32.sub (local.get $b) (i32.const 1)))
        (i8x16.min_u (v128.load (local.get $b)) (v128.load (i32.add (local.get $b) (i32.const 1)))))))
    (local.set $b (i32.add (local.get $b) (local.get $px)))
    (local.set $m (i8x16.min_u (local.get $m)
      (i8x16.min_u
        (v128.load (i32.sub (local.get $b) (i32.const 1)))
        (i8x16.min_u (v128.load (local.get $b)) (v128.load (i32.add (local.get $b) (i32.const 1)))))))
    (local.set $b (i32.add (local.get $b) (local.get $px)))
    (local.set $m (i8x16.min_u (local.get $m)
      (i8x16.min_u
        (v128.load (i32.sub (local.get $b) (i32.const 1)))
        (i8x16.min_u (v128.load (local.get $b)) (v128.load (i32.add (local.get $b) (i32.const 1)))))))
    (v128.store (local.get $c)
      (i8x16.min_u
        (v128.load (local.get $c))
        (i8x16.add_sat_u (local.get $m) (v128.const i8x16 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1)))))

  ;; The vector steps of one row (cells row + 1 .. row + nx), neighbours at r (row) and s (slab).
  (func $row (param $row i32) (param $nx i32) (param $r i32) (param $s i32) (param $px i32)
    (local $x i32) (local $last i32)
    (local.set $last (i32.sub (local.get $nx) (i32.const 15)))
    (local.set $x (i32.const 1))
    (loop $chunks
      (call $step
        (i32.add (local.get $row)
          (select (local.get $x) (local.get $last) (i32.lt_s (local.get $x) (local.get $last))))
        (local.get $r) (local.get $s) (local.get $px))
      (local.set $x (i32.add (local.get $x) (i32.const 16)))
      (br_if $chunks (i32.le_s (local.get $x) (local.get $nx)))))

  (func (export "chamfer") (param $base i32) (param $nx i32) (param $ny i32) (param $nz i32)
    (local $px i32) (local $sz i32) (local $j i32) (local $k i32) (local $x i32)
    (local $row i32) (local $c i32) (local $d i32) (local $prev i32)
    (local.set $px (i32.add (local.get $nx) (i32.const 2)))
    (local.set $sz (i32.mul (local.get $px) (i32.add (local.get $ny) (i32.const 2))))

    ;; Forward pass: slabs k = 1 .. nz, rows j = 1 .. ny, then the scan x = 2 .. nx.
    (local.set $k (i32.const 1))
    (loop $slabs
      (local.set $j (i32.const 1))
      (loop $rows
        (local.set $row (i32.add (local.get $base)
          (i32.add (i32.mul (local.get $k) (local.get $sz)) (i32.mul (local.get $j) (local.get $px)))))
        (call $row (local.get $row) (local.get $nx)
          (i32.sub (i32.const 0) (local.get $px)) (i32.sub (i32.const 0) (local.get $sz)) (local.get $px))
        (local.set $prev (i32.load8_u (i32.add (local.get $row) (i32.const 1))))
        (local.set $x (i32.const 2))
        (loop $scan
          (local.set $c (i32.add (local.get $row) (local.get $x)))
          (local.set $d (i32.load8_u (local.get $c)))
          (local.set $prev (i32.add (local.get $prev) (i32.const 1)))
          (local.set $prev (select (local.get $d) (local.get $prev) (i32.lt_u (local.get $d) (local.get $prev))))
          (i32.store8 (local.get $c) (local.get $prev))
          (local.set $x (i32.add (local.get $x) (i32.const 1)))
          (br_if $scan (i32.le_s (local.get $x) (local.get $nx))))
        (local.set $j (i32.add (local.get $j) (i32.const 1)))
        (br_if $rows (i32.le_s (local.get $j) (local.get $ny))))
      (local.set $k (i32.add (local.get $k) (i32.const 1)))
      (br_if $slabs (i32.le_s (local.get $k) (local.get $nz))))

    ;; Backward pass: slabs k = nz .. 1, rows j = ny .. 1, then the scan x = nx - 1 .. 1.
    (local.set $k (local.get $nz))
    (loop $slabs
      (local.set $j (local.get $ny))
      (loop $rows
        (local.set $row (i32.add (local.get $base)
          (i32.add (i32.mul (local.get $k) (local.get $sz)) (i32.mul (local.get $j) (local.get $px)))))
        (call $row (local.get $row) (local.get $nx) (local.get $px) (local.get $sz) (local.get $px))
        (local.set $prev (i32.load8_u (i32.add (local.get $row) (local.get $nx))))
        (local.set $x (i32.sub (local.get $nx) (i32.const 1)))
        (loop $scan
          (local.set $c (i32.add (local.get $row) (local.get $x)))
          (local.set $d (i32.load8_u (local.get $c)))
          (local.set $prev (i32.add (local.get $prev) (i32.const 1)))
          (local.set $prev (select (local.get $d) (local.get $prev) (i32.lt_u (local.get $d) (local.get $prev))))
          (i32.store8 (local.get $c) (local.get $prev))
          (local.set $x (i32.sub (local.get $x) (i32.const 1)))
          (br_if $scan (i32.ge_s (local.get $x) (i32.const 1))))
        (local.set $j (i32.sub (local.get $j) (i32.const 1)))
        (br_if $rows (i32.ge_s (local.get $j) (i32.const 1))))
      (local.set $k (i32.sub (local.get $k) (i32.const 1)))
      (br_if $slabs (i32.ge_s (local.get $k) (i32.const 1)))))

  ;; cell[c..c+15] = min(cell, 1 + min of the 6 cells at c + r, c + q, c + r + q and those + sx).
  (func $ostep (param $c i32) (param $r i32) (param $q i32) (param $sx i32)
    (local $m v128) (local $b i32)
    (local.set $b (i32.add (local.get $c) (local.get $r)))
    (local.set $m (i8x16.min_u (v128.load (local.get $b)) (v128.load (i32.add (local.get $b) (local.get $sx)))))
    (local.set $b (i32.add (local.get $c) (local.get $q)))
    (local.set $m (i8x16.min_u (local.get $m)
      (i8x16.min_u (v128.load (local.get $b)) (v128.load (i32.add (local.get $b) (local.get $sx))))))
    (local.set $b (i32.add (local.get $b) (local.get $r)))
    (local.set $m (i8x16.min_u (local.get $m)
      (i8x16.min_u (v128.load (local.get $b)) (v128.load (i32.add (local.get $b) (local.get $sx))))))
    (v128.store (local.get $c)
      (i8x16.min_u
        (v128.load (local.get $c))
        (i8x16.add_sat_u (local.get $m) (v128.const i8x16 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1)))))

  ;; The row scan of `octant` on the 16 cells at c: cell[x] = min(cell[x], cell[x + 1] + 1) from
  ;; the chunk's top down (scanDown, sx = +1; cell[c + 16], just past the chunk, is final or the
  ;; border) or cell[x] = min(cell[x], cell[x - 1] + 1) upwards (scanUp, sx = -1; cell[c - 1] is).
  ;; A min-plus prefix scan in four doubling steps (lane i takes lane i ± s plus s), then the cell
  ;; beyond the chunk plus its distance to each lane; additions saturate at 255 like the scalar
  ;; recurrence's stored values.
  (func $scanDown (param $c i32)
    (local $v v128)
    (local.set $v (v128.load (local.get $c)))
    (local.set $v (i8x16.min_u (local.get $v) (i8x16.add_sat_u
      (i8x16.shuffle 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 (local.get $v) (v128.const i8x16 255 255 255 255 255 255 255 255 255 255 255 255 255 255 255 255))
      (v128.const i8x16 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1))))
    (local.set $v (i8x16.min_u (local.get $v) (i8x16.add_sat_u
      (i8x16.shuffle 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 16 (local.get $v) (v128.const i8x16 255 255 255 255 255 255 255 255 255 255 255 255 255 255 255 255))
      (v128.const i8x16 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2))))
    (local.set $v (i8x16.min_u (local.get $v) (i8x16.add_sat_u
      (i8x16.shuffle 4 5 6 7 8 9 10 11 12 13 14 15 16 16 16 16 (local.get $v) (v128.const i8x16 255 255 255 255 255 255 255 255 255 255 255 255 255 255 255 255))
      (v128.const i8x16 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4))))
    (local.set $v (i8x16.min_u (local.get $v) (i8x16.add_sat_u
      (i8x16.shuffle 8 9 10 11 12 13 14 15 16 16 16 16 16 16 16 16 (local.get $v) (v128.const i8x16 255 255 255 255 255 255 255 255 255 255 255 255 255 255 255 255))
      (v128.const i8x16 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8))))
    (v128.store (local.get $c) (i8x16.min_u (local.get $v) (i8x16.add_sat_u
      (i8x16.splat (i32.load8_u offset=16 (local.get $c)))
      (v128.const i8x16 16 15 14 13 12 11 10 9 8 7 6 5 4 3 2 1)))))

  (func $scanUp (param $c i32)
    (local $v v128)
    (local.set $v (v128.load (local.get $c)))
    (local.set $v (i8x16.min_u (local.get $v) (i8x16.add_sat_u
      (i8x16.shuffle 16 0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 (local.get $v) (v128.const i8x16 255 255 255 255 255 255 255 255 255 255 255 255 255 255 255 255))
      (v128.const i8x16 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1))))
    (local.set $v (i8x16.min_u (local.get $v) (i8x16.add_sat_u
      (i8x16.shuffle 16 16 0 1 2 3 4 5 6 7 8 9 10 11 12 13 (local.get $v) (v128.const i8x16 255 255 255 255 255 255 255 255 255 255 255 255 255 255 255 255))
      (v128.const i8x16 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2 2))))
    (local.set $v (i8x16.min_u (local.get $v) (i8x16.add_sat_u
      (i8x16.shuffle 16 16 16 16 0 1 2 3 4 5 6 7 8 9 10 11 (local.get $v) (v128.const i8x16 255 255 255 255 255 255 255 255 255 255 255 255 255 255 255 255))
      (v128.const i8x16 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4))))
    (local.set $v (i8x16.min_u (local.get $v) (i8x16.add_sat_u
      (i8x16.shuffle 16 16 16 16 16 16 16 16 0 1 2 3 4 5 6 7 (local.get $v) (v128.const i8x16 255 255 255 255 255 255 255 255 255 255 255 255 255 255 255 255))
      (v128.const i8x16 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8))))
    (v128.store (local.get $c) (i8x16.min_u (local.get $v) (i8x16.add_sat_u
      (i8x16.splat (i32.load8_u (i32.sub (local.get $c) (i32.const 1))))
      (v128.const i8x16 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16)))))

  ;; One octant pass over the padded volume at base; sx, sy, sz are +1 or -1.
  (func (export "octant") (param $base i32) (param $nx i32) (param $ny i32) (param $nz i32)
    (param $sx i32) (param $sy i32) (param $sz i32)
    (local $px i32) (local $pz i32) (local $r i32) (local $q i32) (local $j i32) (local $k i32)
    (local $x i32) (local $last i32) (local $row i32)
    (local.set $px (i32.add (local.get $nx) (i32.const 2)))
    (local.set $pz (i32.mul (local.get $px) (i32.add (local.get $ny) (i32.const 2))))
    (local.set $r (i32.mul (local.get $sy) (local.get $px)))
    (local.set $q (i32.mul (local.get $sz) (local.get $pz)))
    (local.set $last (i32.sub (local.get $nx) (i32.const 15)))
    ;; slabs and rows from the far side: k = nz .. 1 when sz = +1, 1 .. nz when sz = -1
    (local.set $k (select (local.get $nz) (i32.const 1) (i32.gt_s (local.get $sz) (i32.const 0))))
    (loop $slabs
      (local.set $j (select (local.get $ny) (i32.const 1) (i32.gt_s (local.get $sy) (i32.const 0))))
      (loop $rows
        (local.set $row (i32.add (local.get $base)
          (i32.add (i32.mul (local.get $k) (local.get $pz)) (i32.mul (local.get $j) (local.get $px)))))
        (local.set $x (i32.const 1))
        (loop $chunks
          (call $ostep
            (i32.add (local.get $row)
              (select (local.get $x) (local.get $last) (i32.lt_s (local.get $x) (local.get $last))))
            (local.get $r) (local.get $q) (local.get $sx))
          (local.set $x (i32.add (local.get $x) (i32.const 16)))
          (br_if $chunks (i32.le_s (local.get $x) (local.get $nx))))
        ;; then the neighbour at x + sx, 16 cells at a time from the row's far end (x = nx when
        ;; sx = +1, x = 1 when sx = -1); the chunk nearest the row's start is aligned to it and may
        ;; overlap the one before it (the scan is idempotent on cells already final).
        (if (i32.gt_s (local.get $sx) (i32.const 0))
          (then
            (local.set $x (local.get $last))
            (loop $back
              (local.set $x (select (local.get $x) (i32.const 1) (i32.gt_s (local.get $x) (i32.const 1))))
              (call $scanDown (i32.add (local.get $row) (local.get $x)))
              (local.set $x (i32.sub (local.get $x) (i32.const 16)))
              (br_if $back (i32.gt_s (local.get $x) (i32.const -15)))))
          (else
            (local.set $x (i32.const 1))
            (loop $fwd
              (local.set $x (select (local.get $x) (local.get $last) (i32.lt_s (local.get $x) (local.get $last))))
              (call $scanUp (i32.add (local.get $row) (local.get $x)))
              (local.set $x (i32.add (local.get $x) (i32.const 16)))
              (br_if $fwd (i32.lt_s (local.get $x) (i32.add (local.get $last) (i32.const 16)))))))
        (local.set $j (i32.sub (local.get $j) (local.get $sy)))
        (br_if $rows (i32.and (i32.ge_s (local.get $j) (i32.const 1)) (i32.le_s (local.get $j) (local.get $ny)))))
      (local.set $k (i32.sub (local.get $k) (local.get $sz)))
      (br_if $slabs (i32.and (i32.ge_s (local.get $k) (i32.const 1)) (i32.le_s (local.get $k) (local.get $nz))))))

;; out[c] |= code(d) << shift for every interior cell (out: u32 per cell, x fastest, at outBase),
  ;; code(d) = min(d, 7) + #{t in 8 12 16 24 32 48 64 96 : d >= t}: the largest 4-bit code whose
  ;; distance (see empty-space-wasm.ts) does not exceed d. 16 cells per step; a row's last chunk is
  ;; aligned to its end and may overlap the one before it (OR-ing a code twice changes nothing).
  (func $codes16 (param $src i32) (param $dst i32) (param $shift i32)
    (local $d v128) (local $c v128) (local $h v128)
    (local.set $d (v128.load (local.get $src)))
    (local.set $c (i8x16.min_u (local.get $d) (v128.const i8x16 7 7 7 7 7 7 7 7 7 7 7 7 7 7 7 7)))
    (local.set $c (i8x16.sub (local.get $c) (i8x16.ge_u (local.get $d) (v128.const i8x16 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8))))
    (local.set $c (i8x16.sub (local.get $c) (i8x16.ge_u (local.get $d) (v128.const i8x16 12 12 12 12 12 12 12 12 12 12 12 12 12 12 12 12))))
    (local.set $c (i8x16.sub (local.get $c) (i8x16.ge_u (local.get $d) (v128.const i8x16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16))))
    (local.set $c (i8x16.sub (local.get $c) (i8x16.ge_u (local.get $d) (v128.const i8x16 24 24 24 24 24 24 24 24 24 24 24 24 24 24 24 24))))
    (local.set $c (i8x16.sub (local.get $c) (i8x16.ge_u (local.get $d) (v128.const i8x16 32 32 32 32 32 32 32 32 32 32 32 32 32 32 32 32))))
    (local.set $c (i8x16.sub (local.get $c) (i8x16.ge_u (local.get $d) (v128.const i8x16 48 48 48 48 48 48 48 48 48 48 48 48 48 48 48 48))))
    (local.set $c (i8x16.sub (local.get $c) (i8x16.ge_u (local.get $d) (v128.const i8x16 64 64 64 64 64 64 64 64 64 64 64 64 64 64 64 64))))
    (local.set $c (i8x16.sub (local.get $c) (i8x16.ge_u (local.get $d) (v128.const i8x16 96 96 96 96 96 96 96 96 96 96 96 96 96 96 96 96))))
    (local.set $h (i16x8.extend_low_i8x16_u (local.get $c)))
    (v128.store (local.get $dst) (v128.or (v128.load (local.get $dst))
      (i32x4.shl (i32x4.extend_low_i16x8_u (local.get $h)) (local.get $shift))))
    (v128.store offset=16 (local.get $dst) (v128.or (v128.load offset=16 (local.get $dst))
      (i32x4.shl (i32x4.extend_high_i16x8_u (local.get $h)) (local.get $shift))))
    (local.set $h (i16x8.extend_high_i8x16_u (local.get $c)))
    (v128.store offset=32 (local.get $dst) (v128.or (v128.load offset=32 (local.get $dst))
      (i32x4.shl (i32x4.extend_low_i16x8_u (local.get $h)) (local.get $shift))))
    (v128.store offset=48 (local.get $dst) (v128.or (v128.load offset=48 (local.get $dst))
      (i32x4.shl (i32x4.extend_high_i16x8_u (local.get $h)) (local.get $shift)))))

  (func (export "codes") (param $base i32) (param $outBase i32) (param $nx i32) (param $ny i32) (param $nz i32)
    (param $shift i32)
    (local $px i32) (local $pz i32) (local $j i32) (local $k i32) (local $x i32) (local $src i32)
    (local $dst i32) (local $last i32) (local $at i32)
    (local.set $px (i32.add (local.get $nx) (i32.const 2)))
    (local.set $pz (i32.mul (local.get $px) (i32.add (local.get $ny) (i32.const 2))))
    (local.set $last (i32.sub (local.get $nx) (i32.const 16)))
    (local.set $dst (local.get $outBase))
    (local.set $k (i32.const 1))
    (loop $slabs
      (local.set $j (i32.const 1))
      (loop $rows
        (local.set $src (i32.add (local.get $base)
          (i32.add (i32.mul (local.get $k) (local.get $pz)) (i32.add (i32.mul (local.get $j) (local.get $px)) (i32.const 1)))))
        (local.set $x (i32.const 0))
        (loop $chunks
          (local.set $at (select (local.get $x) (local.get $last) (i32.lt_s (local.get $x) (local.get $last))))
          (call $codes16 (i32.add (local.get $src) (local.get $at))
            (i32.add (local.get $dst) (i32.shl (local.get $at) (i32.const 2))) (local.get $shift))
          (local.set $x (i32.add (local.get $x) (i32.const 16)))
          (br_if $chunks (i32.lt_s (local.get $x) (local.get $nx))))
        (local.set $dst (i32.add (local.get $dst) (i32.shl (local.get $nx) (i32.const 2))))
        (local.set $j (i32.add (local.get $j) (i32.const 1)))
        (br_if $rows (i32.le_s (local.get $j) (local.get $ny))))
      (local.set $k (i32.add (local.get $k) (i32.const 1)))
      (br_if $slabs (i32.le_s (local.get $k) (local.get $nz))))))
