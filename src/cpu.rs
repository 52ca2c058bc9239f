//! What the processor offers beyond the x86-64 baseline, read at run time,
//! so that one binary runs everywhere and uses wider registers where
//! they exist.

/// Whether the processor has AVX2 (never on other architectures). The
/// kernels that use it do the same arithmetic in the same order as
/// without it, so the answers do not depend on the machine.
pub fn has_avx2() -> bool {
    #[cfg(target_arch = "x86_64")]
    return std::arch::is_x86_feature_detected!("avx2");
    #[cfg(not(target_arch = "x86_64"))]
    false
}
