;; Area-weighted vertex normals (the sum of the raw face cross products around each vertex),
;; the kernel behind geometry/normalsWasm.js. WebAssembly SIMD: one f32x4 per position and per
;; accumulator slot (stride 16 bytes, so each vertex's sum is one aligned 128-bit add).
;; Memory layout, chosen by the caller: indices (u32), positions (3 x f32, plus 16 bytes of
;; padding after the last), accumulator (4 x f32 a vertex), output (3 x f32 a vertex).
(module
  (memory (export "memory") 1)

  ;; acc[v] += cross(p[b] - p[a], p[c] - p[a]) for the three corners of every triangle.
  (func (export "accumulate") (param $idx i32) (param $count i32) (param $pos i32) (param $acc i32)
    (local $end i32) (local $a i32) (local $b i32) (local $c i32)
    (local $pa v128) (local $e1 v128) (local $e2 v128) (local $n v128) (local $addr i32)
    (local.set $end (i32.add (local.get $idx) (i32.shl (local.get $count) (i32.const 2))))
    (block $done
      (loop $tri
        (br_if $done (i32.ge_u (local.get $idx) (local.get $end)))
        (local.set $a (i32.load (local.get $idx)))
        (local.set $b (i32.load offset=4 (local.get $idx)))
        (local.set $c (i32.load offset=8 (local.get $idx)))
        (local.set $pa (v128.load (i32.add (local.get $pos) (i32.mul (local.get $a) (i32.const 12)))))
        (local.set $e1 (f32x4.sub
          (v128.load (i32.add (local.get $pos) (i32.mul (local.get $b) (i32.const 12))))
          (local.get $pa)))
        (local.set $e2 (f32x4.sub
          (v128.load (i32.add (local.get $pos) (i32.mul (local.get $c) (i32.const 12))))
          (local.get $pa)))
        ;; n = e1.yzx * e2.zxy - e1.zxy * e2.yzx (lane 3 is left as whatever: never read)
        (local.set $n (f32x4.sub
          (f32x4.mul
            (i8x16.shuffle 4 5 6 7 8 9 10 11 0 1 2 3 12 13 14 15 (local.get $e1) (local.get $e1))
            (i8x16.shuffle 8 9 10 11 0 1 2 3 4 5 6 7 12 13 14 15 (local.get $e2) (local.get $e2)))
          (f32x4.mul
            (i8x16.shuffle 8 9 10 11 0 1 2 3 4 5 6 7 12 13 14 15 (local.get $e1) (local.get $e1))
            (i8x16.shuffle 4 5 6 7 8 9 10 11 0 1 2 3 12 13 14 15 (local.get $e2) (local.get $e2)))))
        (local.set $addr (i32.add (local.get $acc) (i32.shl (local.get $a) (i32.const 4))))
        (v128.store (local.get $addr) (f32x4.add (v128.load (local.get $addr)) (local.get $n)))
        (local.set $addr (i32.add (local.get $acc) (i32.shl (local.get $b) (i32.const 4))))
        (v128.store (local.get $addr) (f32x4.add (v128.load (local.get $addr)) (local.get $n)))
        (local.set $addr (i32.add (local.get $acc) (i32.shl (local.get $c) (i32.const 4))))
        (v128.store (local.get $addr) (f32x4.add (v128.load (local.get $addr)) (local.get $n)))
        (local.set $idx (i32.add (local.get $idx) (i32.const 12)))
        (br $tri))))

  ;; out[v] = acc[v].xyz / |acc[v].xyz|, or (0, 0, 1) where the sum is zero or not finite.
  (func (export "normalize") (param $acc i32) (param $count i32) (param $out i32)
    (local $end i32) (local $v v128) (local $x f32) (local $y f32) (local $z f32) (local $l2 f32)
    (local $s f32)
    (local.set $end (i32.add (local.get $acc) (i32.shl (local.get $count) (i32.const 4))))
    (block $done
      (loop $vert
        (br_if $done (i32.ge_u (local.get $acc) (local.get $end)))
        (local.set $v (v128.load (local.get $acc)))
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
