;; Area-weighted vertex normals (the sum of the raw face cross products around each vertex),
;; the kernel behind geometry/normalsWasm.js. WebAssembly SIMD: one f32x4 per position and per
;; accumulator slot (stride 16 bytes, so each vertex's sum is one aligned 128-bit add).
;; Memory layout, chosen by the caller except for the first part: positions (3 x f32) at address 0,
;; so that a position's address is just index * 12 (then 16 bytes of padding: the kernel reads a
;; position as one 128-bit word); then indices (u32), accumulator (4 x f32 a vertex), output
;; (3 x f32 a vertex).
;; The accumulate loop is bound by instruction throughput (its 12 memory accesses and about 35
;; instructions a triangle), not by memory: so the base address the positions do not need, the
;; 3-shuffle cross product and two triangles an iteration (one loop and stack check for the two)
;; each take instructions off it. Together about 20 % faster than the plain version on x86-64.
(module
  (memory (export "memory") 1)

  ;; acc[v] += cross(p[b] - p[a], p[c] - p[a]) for the three corners of every triangle.
  (func (export "accumulate") (param $idx i32) (param $count i32) (param $acc i32)
    (local $end i32) (local $pairs i32)
    (local $a0 i32) (local $b0 i32) (local $c0 i32) (local $a1 i32) (local $b1 i32) (local $c1 i32)
    (local $pa v128) (local $e1 v128) (local $e2 v128) (local $n v128) (local $addr i32)
    (local.set $end (i32.add (local.get $idx) (i32.shl (local.get $count) (i32.const 2))))
    ;; Two triangles (24 bytes of indices) an iteration, then the odd one. The triangle's code is
    ;; written out each time: V8 (Node 20) does not inline a small function here, and calling
    ;; one per triangle made the loop twice as slow.
    (local.set $pairs (i32.add (local.get $idx)
      (i32.mul (i32.div_u (local.get $count) (i32.const 6)) (i32.const 24))))
    (block $done
      (loop $two
        (br_if $done (i32.ge_u (local.get $idx) (local.get $pairs)))
        (local.set $a0 (i32.load offset=0 (local.get $idx)))
        (local.set $b0 (i32.load offset=4 (local.get $idx)))
        (local.set $c0 (i32.load offset=8 (local.get $idx)))
        (local.set $pa (v128.load (i32.mul (local.get $a0) (i32.const 12))))
        (local.set $e1 (f32x4.sub (v128.load (i32.mul (local.get $b0) (i32.const 12))) (local.get $pa)))
        (local.set $e2 (f32x4.sub (v128.load (i32.mul (local.get $c0) (i32.const 12))) (local.get $pa)))
        ;; n = (e1 * e2.yzx - e1.yzx * e2).yzx (lane 3 comes out 0 and is never read)
        (local.set $n (i8x16.shuffle 4 5 6 7 8 9 10 11 0 1 2 3 12 13 14 15
          (f32x4.sub
            (f32x4.mul (local.get $e1)
              (i8x16.shuffle 4 5 6 7 8 9 10 11 0 1 2 3 12 13 14 15 (local.get $e2) (local.get $e2)))
            (f32x4.mul (local.get $e2)
              (i8x16.shuffle 4 5 6 7 8 9 10 11 0 1 2 3 12 13 14 15 (local.get $e1) (local.get $e1))))
          (local.get $n)))
        (local.set $addr (i32.add (local.get $acc) (i32.shl (local.get $a0) (i32.const 4))))
        (v128.store (local.get $addr) (f32x4.add (v128.load (local.get $addr)) (local.get $n)))
        (local.set $addr (i32.add (local.get $acc) (i32.shl (local.get $b0) (i32.const 4))))
        (v128.store (local.get $addr) (f32x4.add (v128.load (local.get $addr)) (local.get $n)))
        (local.set $addr (i32.add (local.get $acc) (i32.shl (local.get $c0) (i32.const 4))))
        (v128.store (local.get $addr) (f32x4.add (v128.load (local.get $addr)) (local.get $n)))
        (local.set $a1 (i32.load offset=12 (local.get $idx)))
        (local.set $b1 (i32.load offset=16 (local.get $idx)))
        (local.set $c1 (i32.load offset=20 (local.get $idx)))
        (local.set $pa (v128.load (i32.mul (local.get $a1) (i32.const 12))))
        (local.set $e1 (f32x4.sub (v128.load (i32.mul (local.get $b1) (i32.const 12))) (local.get $pa)))
        (local.set $e2 (f32x4.sub (v128.load (i32.mul (local.get $c1) (i32.const 12))) (local.get $pa)))
        ;; n = (e1 * e2.yzx - e1.yzx * e2).yzx (lane 3 comes out 0 and is never read)
        (local.set $n (i8x16.shuffle 4 5 6 7 8 9 10 11 0 1 2 3 12 13 14 15
          (f32x4.sub
            (f32x4.mul (local.get $e1)
              (i8x16.shuffle 4 5 6 7 8 9 10 11 0 1 2 3 12 13 14 15 (local.get $e2) (local.get $e2)))
            (f32x4.mul (local.get $e2)
              (i8x16.shuffle 4 5 6 7 8 9 10 11 0 1 2 3 12 13 14 15 (local.get $e1) (local.get $e1))))
          (local.get $n)))
        (local.set $addr (i32.add (local.get $acc) (i32.shl (local.get $a1) (i32.const 4))))
        (v128.store (local.get $addr) (f32x4.add (v128.load (local.get $addr)) (local.get $n)))
        (local.set $addr (i32.add (local.get $acc) (i32.shl (local.get $b1) (i32.const 4))))
        (v128.store (local.get $addr) (f32x4.add (v128.load (local.get $addr)) (local.get $n)))
        (local.set $addr (i32.add (local.get $acc) (i32.shl (local.get $c1) (i32.const 4))))
        (v128.store (local.get $addr) (f32x4.add (v128.load (local.get $addr)) (local.get $n)))
        (local.set $idx (i32.add (local.get $idx) (i32.const 24)))
        (br $two)))
    (if (i32.lt_u (local.get $idx) (local.get $end))
      (then
        (local.set $a0 (i32.load offset=0 (local.get $idx)))
        (local.set $b0 (i32.load offset=4 (local.get $idx)))
        (local.set $c0 (i32.load offset=8 (local.get $idx)))
        (local.set $pa (v128.load (i32.mul (local.get $a0) (i32.const 12))))
        (local.set $e1 (f32x4.sub (v128.load (i32.mul (local.get $b0) (i32.const 12))) (local.get $pa)))
        (local.set $e2 (f32x4.sub (v128.load (i32.mul (local.get $c0) (i32.const 12))) (local.get $pa)))
        ;; n = (e1 * e2.yzx - e1.yzx * e2).yzx (lane 3 comes out 0 and is never read)
        (local.set $n (i8x16.shuffle 4 5 6 7 8 9 10 11 0 1 2 3 12 13 14 15
          (f32x4.sub
            (f32x4.mul (local.get $e1)
              (i8x16.shuffle 4 5 6 7 8 9 10 11 0 1 2 3 12 13 14 15 (local.get $e2) (local.get $e2)))
            (f32x4.mul (local.get $e2)
              (i8x16.shuffle 4 5 6 7 8 9 10 11 0 1 2 3 12 13 14 15 (local.get $e1) (local.get $e1))))
          (local.get $n)))
        (local.set $addr (i32.add (local.get $acc) (i32.shl (local.get $a0) (i32.const 4))))
        (v128.store (local.get $addr) (f32x4.add (v128.load (local.get $addr)) (local.get $n)))
        (local.set $addr (i32.add (local.get $acc) (i32.shl (local.get $b0) (i32.const 4))))
        (v128.store (local.get $addr) (f32x4.add (v128.load (local.get $addr)) (local.get $n)))
        (local.set $addr (i32.add (local.get $acc) (i32.shl (local.get $c0) (i32.const 4))))
        (v128.store (local.get $addr) (f32x4.add (v128.load (local.get $addr)) (local.get $n)))
      )))

  ;; out[v] = acc[v].xyz / |acc[v].xyz|, or (0, 0, 1) where the sum is zero or not finite; and
  ;; acc[v] = 0, ready for the next accumulate.
  ;; Four vertices at a time: the four sums transposed to x, y, z lanes (one sqrt and one divide
  ;; for the four), and written back a vertex at a time.
  ;; The last count % 4 vertices go through the scalar loop.
  (func (export "normalize") (param $acc i32) (param $count i32) (param $out i32)
    (local $end i32) (local $v v128) (local $x f32) (local $y f32) (local $z f32) (local $l2 f32)
    (local $s f32)
    (local $a0 v128) (local $a1 v128) (local $a2 v128) (local $a3 v128)
    (local $t0 v128) (local $t1 v128) (local $t2 v128) (local $t3 v128)
    (local $X v128) (local $Y v128) (local $Z v128) (local $L v128) (local $m v128)
    (local $p0 v128) (local $p1 v128) (local $one v128) (local $inf v128) (local $zero v128)
    ;; Constants in locals: V8 would otherwise rebuild each in every iteration.
    (local.set $one (v128.const f32x4 1 1 1 1))
    (local.set $inf (v128.const f32x4 inf inf inf inf))
    (local.set $end (i32.add (local.get $acc)
      (i32.shl (i32.and (local.get $count) (i32.const -4)) (i32.const 4))))
    (block $done4
      (loop $four
        (br_if $done4 (i32.ge_u (local.get $acc) (local.get $end)))
        (local.set $a0 (v128.load (local.get $acc)))
        (local.set $a1 (v128.load offset=16 (local.get $acc)))
        (local.set $a2 (v128.load offset=32 (local.get $acc)))
        (local.set $a3 (v128.load offset=48 (local.get $acc)))
        ;; Cleared for the next call while the line is in cache (no separate zeroing pass, which
        ;; from memory costs as much as a sixth of the whole computation).
        (v128.store (local.get $acc) (local.get $zero))
        (v128.store offset=16 (local.get $acc) (local.get $zero))
        (v128.store offset=32 (local.get $acc) (local.get $zero))
        (v128.store offset=48 (local.get $acc) (local.get $zero))
        ;; t0 = x0 x1 y0 y1, t1 = x2 x3 y2 y3, t2 = z0 z1 . ., t3 = z2 z3 . .
        (local.set $t0 (i8x16.shuffle 0 1 2 3 16 17 18 19 4 5 6 7 20 21 22 23 (local.get $a0) (local.get $a1)))
        (local.set $t1 (i8x16.shuffle 0 1 2 3 16 17 18 19 4 5 6 7 20 21 22 23 (local.get $a2) (local.get $a3)))
        (local.set $t2 (i8x16.shuffle 8 9 10 11 24 25 26 27 12 13 14 15 28 29 30 31 (local.get $a0) (local.get $a1)))
        (local.set $t3 (i8x16.shuffle 8 9 10 11 24 25 26 27 12 13 14 15 28 29 30 31 (local.get $a2) (local.get $a3)))
        (local.set $X (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 20 21 22 23 (local.get $t0) (local.get $t1)))
        (local.set $Y (i8x16.shuffle 8 9 10 11 12 13 14 15 24 25 26 27 28 29 30 31 (local.get $t0) (local.get $t1)))
        (local.set $Z (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 20 21 22 23 (local.get $t2) (local.get $t3)))
        (local.set $L (f32x4.add (f32x4.add
          (f32x4.mul (local.get $X) (local.get $X))
          (f32x4.mul (local.get $Y) (local.get $Y)))
          (f32x4.mul (local.get $Z) (local.get $Z))))
        ;; Lanes with 0 < l2 < inf get v / |v|; the others (0, 0, 1), as in the scalar loop.
        (local.set $m (v128.and
          (f32x4.gt (local.get $L) (local.get $zero))
          (f32x4.lt (local.get $L) (local.get $inf))))
        (local.set $L (f32x4.div (local.get $one) (f32x4.sqrt (local.get $L))))
        (local.set $X (v128.and (f32x4.mul (local.get $X) (local.get $L)) (local.get $m)))
        (local.set $Y (v128.and (f32x4.mul (local.get $Y) (local.get $L)) (local.get $m)))
        (local.set $Z (v128.bitselect (f32x4.mul (local.get $Z) (local.get $L))
          (local.get $one) (local.get $m)))
        ;; Back to one vertex a word: p0 = x0 y0 x1 y1, p1 = x2 y2 x3 y3, t0 = z0 z0 z1 z1,
        ;; t1 = z2 z2 z3 z3, each word x y z z. Words 0-2 are stored 12 bytes apart (each one's
        ;; fourth lane is overwritten by the next) and word 3 as 8 + 4 bytes, so exactly the 48
        ;; output bytes are written: single-instruction shuffles only, about 10 % faster than
        ;; assembling the three 16-byte words.
        (local.set $p0 (i8x16.shuffle 0 1 2 3 16 17 18 19 4 5 6 7 20 21 22 23 (local.get $X) (local.get $Y)))
        (local.set $p1 (i8x16.shuffle 8 9 10 11 24 25 26 27 12 13 14 15 28 29 30 31 (local.get $X) (local.get $Y)))
        (local.set $t0 (i8x16.shuffle 0 1 2 3 0 1 2 3 4 5 6 7 4 5 6 7 (local.get $Z) (local.get $Z)))
        (local.set $t1 (i8x16.shuffle 8 9 10 11 8 9 10 11 12 13 14 15 12 13 14 15 (local.get $Z) (local.get $Z)))
        (v128.store (local.get $out)
          (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 20 21 22 23 (local.get $p0) (local.get $t0)))
        (v128.store offset=12 (local.get $out)
          (i8x16.shuffle 8 9 10 11 12 13 14 15 24 25 26 27 28 29 30 31 (local.get $p0) (local.get $t0)))
        (v128.store offset=24 (local.get $out)
          (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 20 21 22 23 (local.get $p1) (local.get $t1)))
        (local.set $t2
          (i8x16.shuffle 8 9 10 11 12 13 14 15 24 25 26 27 28 29 30 31 (local.get $p1) (local.get $t1)))
        (v128.store64_lane offset=36 0 (local.get $out) (local.get $t2))
        (v128.store32_lane offset=44 2 (local.get $out) (local.get $t2))
        (local.set $acc (i32.add (local.get $acc) (i32.const 64)))
        (local.set $out (i32.add (local.get $out) (i32.const 48)))
        (br $four)))
    (local.set $end (i32.add (local.get $end) (i32.shl (i32.and (local.get $count) (i32.const 3)) (i32.const 4))))
    (block $done
      (loop $vert
        (br_if $done (i32.ge_u (local.get $acc) (local.get $end)))
        (local.set $v (v128.load (local.get $acc)))
        (v128.store (local.get $acc) (local.get $zero))
        (local.set $x (f32x4.extract_lane 0 (local.get $v)))
        (local.set $y (f32x4.extract_lane 1 (local.get $v)))
        (local.set $z (f32x4.extract_lane 2 (local.get $v)))
        (local.set $l2 (f32.add (f32.add (f32.mul (local.get $x) (local.get $x))
                                         (f32.mul (local.get $y) (local.get $y)))
                                (f32.mul (local.get $z) (local.get $z))))
        (if (i32.and (f32.gt (local.get $l2) (f32.const 0))
                     (f32.lt (local.get $l2) (f32.const inf)))
          (then
            (local.set $s (f32.div (f32.const 1) (f32.sqrt (local.get $l2))))
            (f32.store (local.get $out) (f32.mul (local.get $x) (local.get $s)))
            (f32.store offset=4 (local.get $out) (f32.mul (local.get $y) (local.get $s)))
            (f32.store offset=8 (local.get $out) (f32.mul (local.get $z) (local.get $s))))
          (else
            (f32.store (local.get $out) (f32.const 0))
            (f32.store offset=4 (local.get $out) (f32.const 0))
            (f32.store offset=8 (local.get $out) (f32.const 1))))
        (local.set $acc (i32.add (local.get $acc) (i32.const 16)))
        (local.set $out (i32.add (local.get $out) (i32.const 12)))
        (br $vert))))
)
