//! Which instructions each of the engine's numeric kernels runs on this processor, so that a
//! speed figure names the path it was measured on. Each answer follows the rule its kernel
//! dispatches by at run time.

use serde::Serialize;

/// The instruction set a kernel runs on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum SimdPath {
    Avx512,
    Avx2,
    Sse41,
    Sse2,
    Scalar,
}

/// The paths of the engine's kernels on this processor.
#[derive(Debug, Clone, Serialize)]
pub struct KernelPaths {
    /// The networks' matrix products whose rows fill whole vectors, as a hidden layer of the
    /// default 64 units does: this crate's FMA tiles (`nn::fma_tiles`), the same bits at
    /// either width; gemm's kernels where a processor has no FMA.
    pub matrix_products: SimdPath,
    /// The products of fewer rows, such as the output layers' (one value, two logits): on this
    /// crate's AVX2 kernels (`fma_tiles::columns_in_vectors` for the logits on a batch,
    /// `fma_tiles::dot_products` for the values, the weight gradients on the tiles, run
    /// transposed), on AVX-512 processors too; gemm's kernels where a processor has no AVX2.
    pub thin_products: SimdPath,
    /// tanh and the elementwise loops over activations and parameters (`vectorized_fn!`).
    pub elementwise: SimdPath,
    /// Soft value iteration's log-sum-exp (`simdeez`, which also takes AVX-512 when it can).
    pub soft_value_iteration: SimdPath,
}

#[cfg(target_arch = "x86_64")]
fn has(feature: &str) -> bool {
    match feature {
        "avx512f" => std::arch::is_x86_feature_detected!("avx512f"),
        "avx512bw" => std::arch::is_x86_feature_detected!("avx512bw"),
        "avx512dq" => std::arch::is_x86_feature_detected!("avx512dq"),
        "avx2" => std::arch::is_x86_feature_detected!("avx2"),
        "fma" => std::arch::is_x86_feature_detected!("fma"),
        "sse4.1" => std::arch::is_x86_feature_detected!("sse4.1"),
        "sse2" => std::arch::is_x86_feature_detected!("sse2"),
        _ => false,
    }
}

#[cfg(not(target_arch = "x86_64"))]
fn has(_feature: &str) -> bool {
    false
}

/// Whether `vectorized_fn!` may run its AVX-512 form (the subsets it is compiled for).
#[cfg(target_arch = "x86_64")]
pub fn has_avx512() -> bool {
    std::arch::is_x86_feature_detected!("avx512f")
        && std::arch::is_x86_feature_detected!("avx512bw")
        && std::arch::is_x86_feature_detected!("avx512dq")
        && std::arch::is_x86_feature_detected!("avx512vl")
        && has_avx2_fma()
}

/// Whether `vectorized_fn!` may run its AVX2 form.
#[cfg(target_arch = "x86_64")]
pub fn has_avx2_fma() -> bool {
    std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
}

#[cfg(not(target_arch = "x86_64"))]
pub fn has_avx512() -> bool {
    false
}

#[cfg(not(target_arch = "x86_64"))]
pub fn has_avx2_fma() -> bool {
    false
}

/// What this processor makes each kernel run.
pub fn on_this_processor() -> KernelPaths {
    let avx2_fma = has_avx2_fma();
    let avx512 = has("avx512f") && has("avx512bw") && has("avx512dq");
    // gemm-common's `init_gemm_fn`: FMA kernels when the processor has FMA, else scalar.
    let gemm = if has("fma") {
        SimdPath::Avx2
    } else {
        SimdPath::Scalar
    };
    KernelPaths {
        matrix_products: crate::nn::fma_tiles::path_for_rows(64).unwrap_or(gemm),
        thin_products: if avx2_fma { SimdPath::Avx2 } else { gemm },
        // Baseline x86-64 has SSE2.
        elementwise: match () {
            _ if has_avx512() => SimdPath::Avx512,
            _ if avx2_fma => SimdPath::Avx2,
            _ if has("sse2") => SimdPath::Sse2,
            _ => SimdPath::Scalar,
        },
        // simdeez's `__run_simd_runtime_decide`, widest first.
        soft_value_iteration: match () {
            _ if avx512 => SimdPath::Avx512,
            _ if avx2_fma => SimdPath::Avx2,
            _ if has("sse4.1") => SimdPath::Sse41,
            _ if has("sse2") => SimdPath::Sse2,
            _ => SimdPath::Scalar,
        },
    }
}

/// The machine a speed figure was measured on: the processor and the path each kernel took.
#[derive(Debug, Clone, Serialize)]
pub struct Machine {
    /// The model name as the operating system gives it ("unknown" where it does not).
    pub cpu: String,
    /// The family and model numbers, which tell processors apart where a virtual machine names
    /// every generation alike ("AMD EPYC" is Zen 2 as family 23 model 49, Zen 3 as family 25
    /// model 1, Zen 5 as family 26).
    pub cpu_family: Option<u32>,
    pub cpu_model: Option<u32>,
    pub kernels: KernelPaths,
}

/// This machine, read from `/proc/cpuinfo` and the processor's flags.
pub fn this_machine() -> Machine {
    let cpuinfo = std::fs::read_to_string("/proc/cpuinfo").unwrap_or_default();
    let field = |key: &str| {
        cpuinfo.lines().find_map(|line| {
            let (name, value) = line.split_once(':')?;
            (name.trim() == key).then(|| value.trim().to_string())
        })
    };
    Machine {
        cpu: field("model name").unwrap_or_else(|| "unknown".to_string()),
        cpu_family: field("cpu family").and_then(|number| number.parse().ok()),
        cpu_model: field("model").and_then(|number| number.parse().ok()),
        kernels: on_this_processor(),
    }
}

/// A `simd_runtime_generate!` function (its `_scalar` and `_generic` forms, of type `$kind`)
/// on every instruction set this processor can run soft value iteration's kernels on, named,
/// the widest last: for tests that the widths give the same bits.
#[cfg(test)]
macro_rules! simd_engines_here {
    ($kind:ty, $scalar:path, $generic:ident) => {{
        use crate::kernels::{SimdPath, on_this_processor};
        use simdeez::engines::{avx2::Avx2, avx512::Avx512, sse2::Sse2, sse41::Sse41};
        let all: [(&'static str, $kind); 5] = [
            ("scalar", $scalar),
            ("sse2", $generic::<Sse2>),
            ("sse4.1", $generic::<Sse41>),
            ("avx2", $generic::<Avx2>),
            ("avx-512", $generic::<Avx512>),
        ];
        let widest = match on_this_processor().soft_value_iteration {
            SimdPath::Scalar => 1,
            SimdPath::Sse2 => 2,
            SimdPath::Sse41 => 3,
            SimdPath::Avx2 => 4,
            SimdPath::Avx512 => 5,
        };
        all[..widest].to_vec()
    }};
}
#[cfg(test)]
pub(crate) use simd_engines_here;
