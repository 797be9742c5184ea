//! e^x and ln x without libm: the categorical head takes an exponential and a logarithm for
//! every log-softmax, an exponential for every probability and one for every PPO ratio, and
//! libm's expf, logf and exp take a call each, one entry at a time (3.5% of a PPO run on
//! CartPole; 0.8% as these loops). These are Cody and Waite's reductions and Cephes'
//! polynomials in fused multiply-adds, without branches, so that loops over a minibatch
//! vectorise in `vectorized_fn!`'s forms; every form computes the same bits.

use super::vectorized_fn;

/// ln 2 in two parts: n times the high part is exact for the n a float's exponent reaches, so
/// x - n ln 2 loses nothing to rounding.
const LN_2_HIGH: f32 = 0.693_359_4;
const LN_2_LOW: f32 = -2.121_944_4e-4;
const LN_2_HIGH_F64: f64 = 6.931_471_803_691_238e-1;
const LN_2_LOW_F64: f64 = 1.908_214_929_270_587_7e-10;

/// For one float width: x rounded to the nearest integer n, as a float and as an integer (for
/// |x| below a quarter of 2^mantissa bits: y + 1.5 * 2^mantissa bits rounds y and holds n in the
/// sum's low bits), and 2^n as two factors of at most the square root of the largest power, so
/// that a result from the smallest subnormal to the largest float, multiplied by both in turn,
/// rounds once.
macro_rules! integer_parts {
    ($width:ident, $float:ty, $int:ty, $bits:ty, $mantissa_bits:literal, $bias:literal) => {
        mod $width {
            const ROUNDING: $float = 1.5 * (1u64 << $mantissa_bits) as $float;

            #[inline(always)]
            pub(super) fn nearest_integer(x: $float) -> ($float, $int) {
                let shifted = x + ROUNDING;
                let n = shifted - ROUNDING;
                (n, shifted.to_bits() as $int - ROUNDING.to_bits() as $int)
            }

            #[inline(always)]
            pub(super) fn two_to_the(n: $int) -> ($float, $float) {
                let half = n >> 1;
                let factor =
                    |e: $int| <$float>::from_bits(((e + $bias) as $bits) << $mantissa_bits);
                (factor(half), factor(n - half))
            }
        }
    };
}
integer_parts!(single, f32, i32, u32, 23, 127);
integer_parts!(double, f64, i64, u64, 52, 1023);

/// e^x within a float32 ulp: x = n ln 2 + r with |r| <= ln 2 / 2, e^r by Cephes' expf
/// polynomial, times 2^n. Below -104 it is 0 and above 89 infinite, as e^x rounds there; NaN
/// stays NaN.
#[inline(always)]
pub(crate) fn exp_f32(x: f32) -> f32 {
    let x = x.clamp(-104.0, 89.0);
    let (n, n_bits) = single::nearest_integer(x * std::f32::consts::LOG2_E);
    let r = n.mul_add(-LN_2_LOW, n.mul_add(-LN_2_HIGH, x));
    let p = r.mul_add(1.987_569_1e-4, 1.398_199_9e-3);
    let p = p.mul_add(r, 8.333_452e-3);
    let p = p.mul_add(r, 4.166_579_6e-2);
    let p = p.mul_add(r, 1.666_666_5e-1);
    let p = p.mul_add(r, 0.5);
    // 1 + r (1 + r p): the last step's rounding is the only one at the result's scale.
    let exp_r = p.mul_add(r, 1.0).mul_add(r, 1.0);
    let (low, high) = single::two_to_the(n_bits);
    exp_r * low * high
}

/// ln x within a float32 ulp: x = m 2^e with m in [sqrt(1/2), sqrt(2)), ln m by Cephes' logf
/// polynomial in m - 1, plus e ln 2. ln 0 is -infinity, ln of a negative number or NaN is NaN,
/// and subnormal x are scaled into the normal range first.
#[inline(always)]
pub(crate) fn ln_f32(x: f32) -> f32 {
    const TWO_TO_23: f32 = 8_388_608.0;
    let subnormal = x < f32::MIN_POSITIVE;
    let scaled = if subnormal { x * TWO_TO_23 } else { x };
    let bits = scaled.to_bits();
    // m in [0.5, 1) and scaled = m 2^e.
    let m = f32::from_bits((bits & 0x007F_FFFF) | 0x3F00_0000);
    let e = ((bits >> 23) & 0xFF) as i32 - 126 - if subnormal { 23 } else { 0 };
    let below = m < std::f32::consts::FRAC_1_SQRT_2;
    let e = (e - i32::from(below)) as f32;
    let f = if below { m + m - 1.0 } else { m - 1.0 };
    let f2 = f * f;
    let p = f.mul_add(7.037_683_6e-2, -1.151_461e-1);
    let p = p.mul_add(f, 1.167_699_9e-1);
    let p = p.mul_add(f, -1.242_014_1e-1);
    let p = p.mul_add(f, 1.424_932_3e-1);
    let p = p.mul_add(f, -1.666_805_8e-1);
    let p = p.mul_add(f, 2.000_071_5e-1);
    let p = p.mul_add(f, -2.499_999_4e-1);
    let p = p.mul_add(f, 3.333_333e-1);
    let y = e.mul_add(LN_2_LOW, p * f * f2);
    let y = f2.mul_add(-0.5, y);
    let ln = e.mul_add(LN_2_HIGH, f + y);
    if x > 0.0 && x < f32::INFINITY {
        ln
    } else if x == 0.0 {
        f32::NEG_INFINITY
    } else if x == f32::INFINITY {
        x
    } else {
        f32::NAN
    }
}

/// e^x within a double ulp: x = n ln 2 + r with |r| <= ln 2 / 2, e^r by its Taylor series to
/// degree 13 (the remainder below 2^-57), times 2^n. Below -746 it is 0 and above 710
/// infinite; NaN stays NaN.
#[inline(always)]
pub(crate) fn exp_f64(x: f64) -> f64 {
    let x = x.clamp(-746.0, 710.0);
    let (n, n_bits) = double::nearest_integer(x * std::f64::consts::LOG2_E);
    let r = n.mul_add(-LN_2_LOW_F64, n.mul_add(-LN_2_HIGH_F64, x));
    let mut p: f64 = 1.0 / 6_227_020_800.0;
    for factorial in [
        479_001_600.0,
        39_916_800.0,
        3_628_800.0,
        362_880.0,
        40_320.0,
        5_040.0,
        720.0,
        120.0,
        24.0,
        6.0,
        2.0,
    ] {
        p = p.mul_add(r, 1.0 / factorial);
    }
    let exp_r = p.mul_add(r, 1.0).mul_add(r, 1.0);
    let (low, high) = double::two_to_the(n_bits);
    exp_r * low * high
}

vectorized_fn! {
    /// e^x of every entry.
    pub(crate) fn exp_in_place_f32(values: &mut [f32]) {
        values.iter_mut().for_each(|v| *v = exp_f32(*v));
    }
}

vectorized_fn! {
    /// ln x of every entry.
    pub(crate) fn ln_in_place_f32(values: &mut [f32]) {
        values.iter_mut().for_each(|v| *v = ln_f32(*v));
    }
}

vectorized_fn! {
    /// e^x of every entry.
    pub(crate) fn exp_in_place_f64(values: &mut [f64]) {
        values.iter_mut().for_each(|v| *v = exp_f64(*v));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// How many floats lie between `got` and the correctly rounded `exact`.
    fn ulps(got: f32, exact: f64) -> f64 {
        let rounded = exact as f32;
        if got == rounded {
            return 0.0;
        }
        let ulp = (f64::from(rounded.abs().next_up()) - f64::from(rounded.abs())).max(1e-45);
        (f64::from(got) - exact).abs() / ulp
    }

    #[test]
    fn the_float_exponential_is_within_an_ulp_of_the_exact_one_over_its_range() {
        let mut worst = (0.0, 0.0);
        for i in -1_040_000..=890_000 {
            let x = i as f32 * 1e-4;
            let error = ulps(exp_f32(x), f64::from(x).exp());
            if error > worst.0 {
                worst = (error, x);
            }
        }
        assert!(worst.0 <= 1.0, "{} ulps at x = {}", worst.0, worst.1);
        assert_eq!(exp_f32(0.0), 1.0);
        assert_eq!(exp_f32(-200.0), 0.0);
        assert_eq!(exp_f32(f32::NEG_INFINITY), 0.0);
        assert_eq!(exp_f32(89.0), f32::INFINITY);
        assert!(exp_f32(f32::NAN).is_nan());
    }

    #[test]
    fn the_float_logarithm_is_within_an_ulp_of_the_exact_one_on_every_scale() {
        let mut worst = (0.0, 0.0);
        // Every 997th float from the smallest subnormal to the largest float.
        for bits in (1..f32::INFINITY.to_bits()).step_by(997) {
            let x = f32::from_bits(bits);
            let error = ulps(ln_f32(x), f64::from(x).ln());
            if error > worst.0 {
                worst = (error, x);
            }
        }
        assert!(worst.0 <= 1.0, "{} ulps at x = {:e}", worst.0, worst.1);
        assert_eq!(ln_f32(1.0), 0.0);
        assert_eq!(ln_f32(0.0), f32::NEG_INFINITY);
        assert_eq!(ln_f32(f32::INFINITY), f32::INFINITY);
        assert!(ln_f32(-1.0).is_nan() && ln_f32(f32::NAN).is_nan());
    }

    #[test]
    fn the_double_exponential_is_within_an_ulp_of_libms_over_its_range() {
        let mut worst = (0.0, 0.0);
        for i in -745_000..=709_000 {
            let x = i as f64 * 1e-3;
            let (got, libm) = (exp_f64(x), x.exp());
            let ulp = (libm.next_up() - libm).max(f64::from_bits(1));
            let error = (got - libm).abs() / ulp;
            if error > worst.0 {
                worst = (error, x);
            }
        }
        // libm's exp is itself within about half an ulp of e^x.
        assert!(
            worst.0 <= 1.0,
            "{} ulps from libm at x = {}",
            worst.0,
            worst.1
        );
        assert_eq!(exp_f64(0.0), 1.0);
        assert_eq!(exp_f64(-800.0), 0.0);
        assert_eq!(exp_f64(710.0), f64::INFINITY);
        assert!(exp_f64(f64::NAN).is_nan());
    }

    /// Runs `in_place` on `xs` and checks each entry against `scalar`, bit for bit.
    fn assert_loop_matches<T: Copy + std::fmt::Debug>(
        in_place: fn(&mut [T]),
        scalar: fn(T) -> T,
        bits: fn(T) -> u64,
        xs: &[T],
    ) {
        let mut values = xs.to_vec();
        in_place(&mut values);
        for (&got, &x) in values.iter().zip(xs) {
            assert_eq!(bits(got), bits(scalar(x)), "at {x:?}");
        }
    }

    #[test]
    fn the_vectorised_loops_give_the_same_bits_as_the_scalar_functions() {
        let xs: Vec<f32> = (0..1003).map(|i| (i as f32 - 500.0) * 0.173).collect();
        let float_bits = |v: f32| u64::from(v.to_bits());
        assert_loop_matches(exp_in_place_f32, exp_f32, float_bits, &xs);
        let positive: Vec<f32> = xs.iter().map(|&x| exp_f32(x)).collect();
        assert_loop_matches(ln_in_place_f32, ln_f32, float_bits, &positive);
        let doubles: Vec<f64> = xs.iter().map(|&x| f64::from(x) * 3.7).collect();
        assert_loop_matches(exp_in_place_f64, exp_f64, f64::to_bits, &doubles);
    }
}
