//! e^x and ln x on vectors of doubles, for the arguments soft value iteration's slip backup
//! gives them (x in [0, 512 ln 2] for e^x, a positive normal double for ln x). They are
//! simdeez's `exp_u35` and `ln_u35` (the same reductions and polynomials, so the same bits,
//! 3.5 ulp), but they move between a double's exponent and an integer with a double's bits,
//! not with a conversion: simdeez converts doubles to 64-bit integers and back lane by lane
//! where AVX2 has no instruction for it, which was a quarter of an AVX2 profile of MaxEnt IRL.
//! Neither checks for arguments outside those ranges, which the slip backup never gives.

use simdeez::prelude::*;

/// 2^52: a double at or above it holds an integer in its mantissa's low bits.
const TWO_TO_52: f64 = 4_503_599_627_370_496.0;
const EXPONENT_BIAS: f64 = 1023.0;
const EXPONENT_MASK: i64 = 0x7FF0_0000_0000_0000;
const MANTISSA_MASK: i64 = 0x000F_FFFF_FFFF_FFFF;
/// The bits of 0.5: a mantissa with these exponent bits lies in [0.5, 1).
const HALF_EXPONENT: i64 = 0x3FE0_0000_0000_0000;
/// ln 2 in two parts (Cody and Waite), so that n ln 2 is subtracted without rounding error.
const LN_2_HIGH: f64 = 6.931_471_803_691_238e-1;
const LN_2_LOW: f64 = 1.908_214_929_270_587_7e-10;

/// The integer-valued double `n` (0 <= n < 2^51) as the integer in its lanes.
#[inline(always)]
fn integer_bits<S: Simd>(n: S::Vf64) -> S::Vi64 {
    (n + S::Vf64::set1(TWO_TO_52)).bitcast_i64() - S::Vf64::set1(TWO_TO_52).bitcast_i64()
}

/// The integer in `i`'s lanes (0 <= i < 2^52) as a double.
#[inline(always)]
fn integer_value<S: Simd>(i: S::Vi64) -> S::Vf64 {
    (i | S::Vf64::set1(TWO_TO_52).bitcast_i64()).bitcast_f64() - S::Vf64::set1(TWO_TO_52)
}

/// e^x for x in [0, 512 ln 2]: x = n ln 2 + r with |r| <= ln 2 / 2, e^r by its Taylor series
/// to degree 12, times 2^n built from n's bits.
#[inline(always)]
pub fn exp_of_nonnegative<S: Simd>(x: S::Vf64) -> S::Vf64 {
    let n = (x * S::Vf64::set1(std::f64::consts::LOG2_E)).round();
    let r = (x - n * S::Vf64::set1(LN_2_HIGH)) - n * S::Vf64::set1(LN_2_LOW);
    let mut poly = S::Vf64::set1(1.0 / 479_001_600.0);
    for coefficient in [
        1.0 / 39_916_800.0,
        1.0 / 3_628_800.0,
        1.0 / 362_880.0,
        1.0 / 40_320.0,
        1.0 / 5_040.0,
        1.0 / 720.0,
        1.0 / 120.0,
        1.0 / 24.0,
        1.0 / 6.0,
        0.5,
    ] {
        poly = poly * r + S::Vf64::set1(coefficient);
    }
    let exp_r = poly * r * r + r + S::Vf64::set1(1.0);
    let two_to_n = integer_bits::<S>(n + S::Vf64::set1(EXPONENT_BIAS))
        .shl_const::<52>()
        .bitcast_f64();
    exp_r * two_to_n
}

/// ln x for a positive normal x: x = m 2^e with m in [sqrt(1/2), sqrt(2)), and
/// ln m = 2 atanh((m - 1) / (m + 1)) by its odd series to degree 21.
#[inline(always)]
pub fn ln_of_positive<S: Simd>(x: S::Vf64) -> S::Vf64 {
    let bits = x.bitcast_i64();
    let exponent_bits = bits & S::Vi64::set1(EXPONENT_MASK);
    // m in [0.5, 1), and x = m 2^(e + 1).
    let half_mantissa =
        ((bits & S::Vi64::set1(MANTISSA_MASK)) | S::Vi64::set1(HALF_EXPONENT)).bitcast_f64();
    let exponent =
        integer_value::<S>(exponent_bits.shr_const::<52>()) - S::Vf64::set1(EXPONENT_BIAS - 1.0);
    let (one, zero) = (S::Vf64::set1(1.0), S::Vf64::zeroes());
    let below = half_mantissa.cmp_lt(S::Vf64::set1(std::f64::consts::FRAC_1_SQRT_2));
    let exponent = exponent - below.blendv(zero, one);
    let m = below.blendv(half_mantissa, half_mantissa + half_mantissa);
    let t = (m - one) / (m + one);
    let t2 = t * t;
    let mut poly = S::Vf64::set1(1.0 / 19.0);
    for odd in [17.0, 15.0, 13.0, 11.0, 9.0, 7.0, 5.0, 3.0] {
        poly = poly * t2 + S::Vf64::set1(1.0 / odd);
    }
    let ln_m = S::Vf64::set1(2.0) * t * (poly * t2 + one);
    exponent * S::Vf64::set1(std::f64::consts::LN_2) + ln_m
}

#[cfg(test)]
mod tests {
    use super::*;
    use simdeez::math::SimdMathF64Core;
    use simdeez::simd_runtime_generate;

    simd_runtime_generate!(
        /// Each argument's e^x or ln x by this module and by simdeez, side by side.
        fn both_ways(xs: &[f64], exp: bool, ours: &mut [f64], simdeez: &mut [f64]) {
            for first in (0..xs.len()).step_by(S::Vf64::WIDTH) {
                let x = S::Vf64::load_from_slice(&xs[first..]);
                let (mine, theirs) = if exp {
                    (exp_of_nonnegative::<S>(x), x.exp_u35())
                } else {
                    (ln_of_positive::<S>(x), x.ln_u35())
                };
                mine.copy_to_slice(&mut ours[first..]);
                theirs.copy_to_slice(&mut simdeez[first..]);
            }
        }
    );

    type BothWays = fn(&[f64], bool, &mut [f64], &mut [f64]);

    /// Every instruction set this processor can run the passes on, the widest last.
    fn engines_here() -> Vec<(&'static str, BothWays)> {
        crate::kernels::simd_engines_here!(BothWays, both_ways_scalar, both_ways_generic)
    }

    fn compare(xs: &[f64], exp: bool) {
        for (engine, both) in engines_here() {
            let (mut ours, mut simdeez) = (vec![0.0; xs.len()], vec![0.0; xs.len()]);
            both(xs, exp, &mut ours, &mut simdeez);
            for ((&x, &a), &b) in xs.iter().zip(&ours).zip(&simdeez) {
                assert_eq!(
                    a.to_bits(),
                    b.to_bits(),
                    "{engine}, x = {x}: {a}, simdeez {b}"
                );
                let exact = if exp { x.exp() } else { x.ln() };
                let error = (a - exact).abs() / exact.abs().max(1e-300);
                assert!(
                    error <= 4.0 * f64::EPSILON,
                    "{engine}, x = {x}: {a} for {exact}"
                );
            }
        }
    }

    #[test]
    fn the_exponential_is_simdeezs_bit_for_bit_on_the_slip_backups_range_on_every_engine() {
        let top = 512.0 * std::f64::consts::LN_2;
        let mut xs: Vec<f64> = (0..4096).map(|i| top * i as f64 / 4095.0).collect();
        xs.extend([0.0, 1e-300, 1e-12, 0.5 * std::f64::consts::LN_2, top]);
        xs.resize(xs.len().next_multiple_of(16), 1.0);
        compare(&xs, true);
    }

    #[test]
    fn the_logarithm_is_simdeezs_bit_for_bit_on_positive_normal_numbers_on_every_engine() {
        let mut xs: Vec<f64> = (0..4096)
            .map(|i| 2f64.powf(-1000.0 + 2000.0 * i as f64 / 4095.0))
            .collect();
        xs.extend([
            1.0,
            4.0,
            f64::MIN_POSITIVE,
            2f64.powi(514),
            std::f64::consts::FRAC_1_SQRT_2,
        ]);
        xs.extend((1..=64).map(|i| 1.0 + i as f64 / 64.0));
        xs.resize(xs.len().next_multiple_of(16), 1.0);
        compare(&xs, false);
    }
}
