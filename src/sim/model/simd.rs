//! Which vector instructions the kernels run with: `pulp` detects the CPU's
//! best instruction set at run time (AVX-512, AVX2 and FMA, or neither on
//! x86-64) and runs a kernel inside a function compiled for it. Every
//! kernel's bits are the same at every level (no FMA is ever written, and
//! `+`, `×`, `÷`, `√` round exactly); only the speed differs.

/// The detected instruction set, asked once.
pub(crate) static ARCH: std::sync::LazyLock<pulp::Arch> = std::sync::LazyLock::new(pulp::Arch::new);

/// pulp's instruction sets, by the name of the type its dispatch hands a
/// kernel, and the names `--headless --json` gives them (`"simd"`).
pub const SIMD_LEVELS: &[(&str, &str)] = &[
    ("V4", "avx512"),
    ("V3", "avx2"),
    ("Neon", "neon"),
    ("Simd128", "simd128"),
    ("RelaxedSimd", "relaxed-simd"),
    ("Scalar", "scalar"),
];

/// The instruction set the kernels run with on this CPU: asked of the
/// dispatch itself, so that it names what runs, not what was compiled in.
pub fn simd_level() -> &'static str {
    ARCH.dispatch(Level)
}

/// A kernel that only names the instruction set it was compiled for.
struct Level;

impl pulp::WithSimd for Level {
    type Output = &'static str;

    fn with_simd<S: pulp::Simd>(self, _: S) -> Self::Output {
        let path = std::any::type_name::<S>();
        let name = path.rsplit("::").next().unwrap_or(path);
        SIMD_LEVELS
            .iter()
            .find(|(t, _)| *t == name)
            .map_or("unknown", |(_, level)| level)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_simd_level_is_the_one_pulp_detects() {
        let level = simd_level();
        assert!(SIMD_LEVELS.iter().any(|(_, l)| *l == level), "{level}");
        #[cfg(target_arch = "x86_64")]
        {
            let detected = match pulp::Arch::new() {
                pulp::Arch::V4(_) => "avx512",
                pulp::Arch::V3(_) => "avx2",
                _ => "scalar",
            };
            assert_eq!(level, detected);
        }
    }
}
