;; Element-wise running minimum and maximum of u8 arrays, 16 lanes at a time (WebAssembly SIMD):
;; the bulk of OccupancyGrid.update (packages/render/src/volume/occupancy.ts), which folds the
;; planes and rows a cell reaches into per-cell minima and maxima.
;;
;; accumulate(aMin, aMax, dMin, dMax, n), all byte offsets into the exported memory:
;;   for i < n:  dMin[i] = min(dMin[i], aMin[i]);  dMax[i] = max(dMax[i], aMax[i])   (unsigned)
;; aMin = aMax folds voxel data; distinct arrays fold earlier partial minima and maxima.
;; Ranges may not overlap except aMin = aMax. No alignment is required.
(module
  (memory (export "memory") 1)
  (func (export "accumulate") (param $aMin i32) (param $aMax i32) (param $dMin i32) (param $dMax i32) (param $n i32)
    (local $i i32) (local $end i32) (local $a i32) (local $d i32)
    (local.set $end (i32.and (local.get $n) (i32.const -16)))
    (block $vdone
      (loop $v
        (br_if $vdone (i32.ge_u (local.get $i) (local.get $end)))
        (v128.store (i32.add (local.get $dMin) (local.get $i))
          (i8x16.min_u
            (v128.load (i32.add (local.get $dMin) (local.get $i)))
            (v128.load (i32.add (local.get $aMin) (local.get $i)))))
        (v128.store (i32.add (local.get $dMax) (local.get $i))
          (i8x16.max_u
            (v128.load (i32.add (local.get $dMax) (local.get $i)))
            (v128.load (i32.add (local.get $aMax) (local.get $i)))))
        (local.set $i (i32.add (local.get $i) (i32.const 16)))
        (br $v)))
    ;; The last n mod 16 bytes one at a time.
    (block $tdone
      (loop $t
        (br_if $tdone (i32.ge_u (local.get $i) (local.get $n)))
        (local.set $a (i32.load8_u (i32.add (local.get $aMin) (local.get $i))))
        (local.set $d (i32.load8_u (i32.add (local.get $dMin) (local.get $i))))
        (i32.store8 (i32.add (local.get $dMin) (local.get $i))
          (select (local.get $a) (local.get $d) (i32.lt_u (local.get $a) (local.get $d))))
        (local.set $a (i32.load8_u (i32.add (local.get $aMax) (local.get $i))))
        (local.set $d (i32.load8_u (i32.add (local.get $dMax) (local.get $i))))
        (i32.store8 (i32.add (local.get $dMax) (local.get $i))
          (select (local.get $a) (local.get $d) (i32.gt_u (local.get $a) (local.get $d))))
        (local.set $i (i32.add (local.get $i) (i32.const 1)))
        (br $t)))))
