//! The fuzz targets' bodies (tests/fuzz_cases) on a seeded random corpus,
//! so that every test run covers them on stable Rust; `fuzz/` runs the same
//! bodies coverage-guided under cargo-fuzz. FUZZ_CASES sets the corpus
//! size per target (default 2000).

mod fuzz_cases;

use track_subgrade::splitmix::SplitMix64;

/// A seeded, reproducible byte source.
struct Bytes(SplitMix64);

impl Bytes {
    fn next(&mut self) -> u64 {
        self.0.next_u64()
    }

    fn fill(&mut self, max_len: u64) -> Vec<u8> {
        let n = self.next() % (max_len + 1);
        (0..n).map(|_| self.next() as u8).collect()
    }
}

fn cases() -> usize {
    std::env::var("FUZZ_CASES").map_or(2000, |v| v.parse().expect("FUZZ_CASES is a count"))
}

#[test]
fn deserialize_never_crashes_and_accepts_only_what_steps() {
    let mut rng = Bytes(SplitMix64(1));
    let n = cases();
    let mut accepted = 0;
    for _ in 0..n {
        let mut data = rng.fill(64);
        if let Some(mode) = data.first_mut() {
            // Mostly mutated valid states with a re-sealed checksum: raw
            // garbage only ever reaches the first check.
            *mode = if rng.next().is_multiple_of(8) {
                *mode
            } else {
                *mode & !1 | 4
            };
        }
        accepted += usize::from(fuzz_cases::deserialize_state(&data));
    }
    println!("{accepted} of {n} serialized states accepted");
    // Unmutated or harmlessly mutated states pass; most mutations must not.
    assert!(accepted > 0 && accepted < n, "{accepted} of {n}");
}

#[test]
fn parameter_sets_are_accepted_exactly_when_valid() {
    let mut rng = Bytes(SplitMix64(2));
    let n = cases();
    let mut built = 0;
    for _ in 0..n {
        built += usize::from(fuzz_cases::parameter_set(&rng.fill(40)));
    }
    println!("{built} of {n} parameter sets built and stepped");
    assert!(built > 0 && built < n, "{built} of {n}");
}
