//! Four `f64` lanes for the planner's kernel: one portable implementation (arrays, which the
//! compiler vectorises as it can) and one with AVX2 registers, chosen at run time. Both perform the
//! same IEEE operations (subtract, multiply, add, clear the sign bit, compare, select), so they give
//! the same bits; the kernel is written once, generic over [`Lanes`].

/// Number of lanes.
pub(crate) const LANES: usize = 4;

/// Four `f64` lanes and their comparison masks. Every method is the lane-wise form of the scalar
/// operation named (comparisons are ordered: false when a lane is NaN, except `ne`).
pub(crate) trait Lanes: Copy {
    /// A lane-wise boolean.
    type Mask: Copy;
    fn splat(x: f64) -> Self;
    fn load(a: &[f64; LANES]) -> Self;
    fn store(self, a: &mut [f64; LANES]);
    fn add(self, o: Self) -> Self;
    fn sub(self, o: Self) -> Self;
    fn mul(self, o: Self) -> Self;
    /// `|x|` (the sign bit cleared, as [`f64::abs`]).
    fn abs(self) -> Self;
    fn lt(self, o: Self) -> Self::Mask;
    fn le(self, o: Self) -> Self::Mask;
    fn gt(self, o: Self) -> Self::Mask;
    fn eq(self, o: Self) -> Self::Mask;
    fn ne(self, o: Self) -> Self::Mask;
    fn and(a: Self::Mask, b: Self::Mask) -> Self::Mask;
    fn or(a: Self::Mask, b: Self::Mask) -> Self::Mask;
    fn any(m: Self::Mask) -> bool;
    /// `m ? a : b` lane-wise.
    fn select(m: Self::Mask, a: Self, b: Self) -> Self;
    /// `a > b ? a : b` lane-wise.
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        Self::select(self.gt(o), self, o)
    }
    /// `a < b ? a : b` lane-wise.
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        Self::select(self.lt(o), self, o)
    }
}

/// Plain arrays.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Portable([f64; LANES]);

impl Lanes for Portable {
    type Mask = [bool; LANES];
    #[inline(always)]
    fn splat(x: f64) -> Self {
        Portable([x; LANES])
    }
    #[inline(always)]
    fn load(a: &[f64; LANES]) -> Self {
        Portable(*a)
    }
    #[inline(always)]
    fn store(self, a: &mut [f64; LANES]) {
        *a = self.0;
    }
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Portable(std::array::from_fn(|l| self.0[l] + o.0[l]))
    }
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        Portable(std::array::from_fn(|l| self.0[l] - o.0[l]))
    }
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        Portable(std::array::from_fn(|l| self.0[l] * o.0[l]))
    }
    #[inline(always)]
    fn abs(self) -> Self {
        Portable(self.0.map(f64::abs))
    }
    #[inline(always)]
    fn lt(self, o: Self) -> Self::Mask {
        std::array::from_fn(|l| self.0[l] < o.0[l])
    }
    #[inline(always)]
    fn le(self, o: Self) -> Self::Mask {
        std::array::from_fn(|l| self.0[l] <= o.0[l])
    }
    #[inline(always)]
    fn gt(self, o: Self) -> Self::Mask {
        std::array::from_fn(|l| self.0[l] > o.0[l])
    }
    #[inline(always)]
    fn eq(self, o: Self) -> Self::Mask {
        std::array::from_fn(|l| self.0[l] == o.0[l])
    }
    #[inline(always)]
    fn ne(self, o: Self) -> Self::Mask {
        std::array::from_fn(|l| self.0[l] != o.0[l])
    }
    #[inline(always)]
    fn and(a: Self::Mask, b: Self::Mask) -> Self::Mask {
        std::array::from_fn(|l| a[l] & b[l])
    }
    #[inline(always)]
    fn or(a: Self::Mask, b: Self::Mask) -> Self::Mask {
        std::array::from_fn(|l| a[l] | b[l])
    }
    #[inline(always)]
    fn any(m: Self::Mask) -> bool {
        m.iter().any(|&b| b)
    }
    #[inline(always)]
    fn select(m: Self::Mask, a: Self, b: Self) -> Self {
        Portable(std::array::from_fn(|l| if m[l] { a.0[l] } else { b.0[l] }))
    }
}

/// One AVX register of four `f64`. Only ever built and used inside functions compiled for AVX2
/// (the kernel checks the CPU before it takes this path); every method is `inline(always)`, so its
/// intrinsics are inlined into that code.
#[cfg(target_arch = "x86_64")]
#[derive(Debug, Clone, Copy)]
pub(crate) struct Avx(std::arch::x86_64::__m256d);

#[cfg(target_arch = "x86_64")]
mod avx {
    use super::{Avx, Lanes, LANES};
    use std::arch::x86_64::*;

    // SAFETY (every `unsafe` block below): `Avx` values exist only on the AVX2 path of the kernel,
    // entered after `is_x86_feature_detected!("avx2")`; loads and stores go through references to
    // `[f64; 4]`, valid for 32 bytes (unaligned forms).
    impl Lanes for Avx {
        type Mask = __m256d;
        #[inline(always)]
        fn splat(x: f64) -> Self {
            Avx(unsafe { _mm256_set1_pd(x) })
        }
        #[inline(always)]
        fn load(a: &[f64; LANES]) -> Self {
            Avx(unsafe { _mm256_loadu_pd(a.as_ptr()) })
        }
        #[inline(always)]
        fn store(self, a: &mut [f64; LANES]) {
            unsafe { _mm256_storeu_pd(a.as_mut_ptr(), self.0) }
        }
        #[inline(always)]
        fn add(self, o: Self) -> Self {
            Avx(unsafe { _mm256_add_pd(self.0, o.0) })
        }
        #[inline(always)]
        fn sub(self, o: Self) -> Self {
            Avx(unsafe { _mm256_sub_pd(self.0, o.0) })
        }
        #[inline(always)]
        fn mul(self, o: Self) -> Self {
            Avx(unsafe { _mm256_mul_pd(self.0, o.0) })
        }
        #[inline(always)]
        fn abs(self) -> Self {
            Avx(unsafe { _mm256_andnot_pd(_mm256_set1_pd(-0.0), self.0) })
        }
        #[inline(always)]
        fn lt(self, o: Self) -> Self::Mask {
            unsafe { _mm256_cmp_pd::<_CMP_LT_OQ>(self.0, o.0) }
        }
        #[inline(always)]
        fn le(self, o: Self) -> Self::Mask {
            unsafe { _mm256_cmp_pd::<_CMP_LE_OQ>(self.0, o.0) }
        }
        #[inline(always)]
        fn gt(self, o: Self) -> Self::Mask {
            unsafe { _mm256_cmp_pd::<_CMP_GT_OQ>(self.0, o.0) }
        }
        #[inline(always)]
        fn eq(self, o: Self) -> Self::Mask {
            unsafe { _mm256_cmp_pd::<_CMP_EQ_OQ>(self.0, o.0) }
        }
        #[inline(always)]
        fn ne(self, o: Self) -> Self::Mask {
            unsafe { _mm256_cmp_pd::<_CMP_NEQ_UQ>(self.0, o.0) }
        }
        #[inline(always)]
        fn and(a: Self::Mask, b: Self::Mask) -> Self::Mask {
            unsafe { _mm256_and_pd(a, b) }
        }
        #[inline(always)]
        fn or(a: Self::Mask, b: Self::Mask) -> Self::Mask {
            unsafe { _mm256_or_pd(a, b) }
        }
        #[inline(always)]
        fn any(m: Self::Mask) -> bool {
            unsafe { _mm256_movemask_pd(m) != 0 }
        }
        #[inline(always)]
        fn select(m: Self::Mask, a: Self, b: Self) -> Self {
            Avx(unsafe { _mm256_blendv_pd(b.0, a.0, m) })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The AVX lanes give the portable lanes' bits on awkward values (signed zeros, subnormals,
    /// infinities, values at pi).
    #[test]
    #[cfg(target_arch = "x86_64")]
    fn avx_matches_portable() {
        if !std::arch::is_x86_feature_detected!("avx2") {
            return;
        }
        let vals = [
            0.0,
            -0.0,
            1e-310,
            -1e-310,
            std::f64::consts::PI,
            -std::f64::consts::PI,
            3.0,
            -7.5,
            f64::INFINITY,
            f64::NEG_INFINITY,
            1e300,
            0.1,
        ];
        let pick = |k: usize| -> [f64; LANES] { std::array::from_fn(|l| vals[(k * 7 + l * 5) % vals.len()]) };
        for k in 0..vals.len() * 3 {
            let (a, b) = (pick(k), pick(k + 1));
            // SAFETY: AVX2 is present (checked above).
            let avx = unsafe { avx_ops(&a, &b) };
            let por = ops::<Portable>(&a, &b);
            for (x, y) in avx.iter().zip(&por) {
                assert_eq!(x.map(f64::to_bits), y.map(f64::to_bits), "{a:?} {b:?}");
            }
        }
    }

    fn ops<V: Lanes>(a: &[f64; LANES], b: &[f64; LANES]) -> Vec<[f64; LANES]> {
        let (x, y) = (V::load(a), V::load(b));
        let one = V::splat(1.0);
        let zero = V::splat(0.0);
        let out = [
            x.add(y),
            x.sub(y),
            x.mul(y),
            x.abs(),
            x.max(y),
            x.min(y),
            V::select(x.lt(y), one, zero),
            V::select(x.le(y), one, zero),
            V::select(x.gt(y), one, zero),
            V::select(x.eq(y), one, zero),
            V::select(x.ne(y), one, zero),
            V::select(V::and(x.lt(y), y.gt(zero)), x, y),
            V::select(V::or(x.lt(y), y.gt(zero)), x, y),
        ];
        out.iter()
            .map(|v| {
                let mut r = [0.0; LANES];
                v.store(&mut r);
                r
            })
            .collect()
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn avx_ops(a: &[f64; LANES], b: &[f64; LANES]) -> Vec<[f64; LANES]> {
        ops::<Avx>(a, b)
    }
}
