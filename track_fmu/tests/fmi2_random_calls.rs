//! Randomized call sequences against the C API: from any state, any call
//! with any arguments (valid and invalid value references, NaN, infinities,
//! huge and negative values, wrong communication points, corrupted
//! serialized states, impossible array counts, step sizes with the
//! round-off of a master's time grid) must come back with a status: never
//! fmi2Fatal (which the panic boundary reports for a caught panic), never a
//! crash, and every Real it hands back as fmi2OK is finite. A state saved
//! by fmi2GetFMUstate and restored by fmi2SetFMUstate, in whatever state
//! the instance was at either call, gives back the outputs it had when it
//! was saved, bitwise (or, resumed in initialization mode from the error
//! state, a warning that they cannot be computed yet). The generator is
//! seeded, so a failing sequence can be replayed from the printed seed.
//!
//! The default run makes 40 000 calls; the long variant makes a million:
//! `FMI_RANDOM_SEQUENCES=25000 cargo test --release -p track_fmu --test
//! fmi2_random_calls`.

mod support;

use std::ptr;

use fmi2::types::*;
use fmi2::variables::Kind;
use support::{vr, Host};
use track_fmu::exports::*;
use track_fmu::variables::{table, WHEELS};
use track_subgrade::splitmix::SplitMix64;

/// Reproducible choices from the library's generator.
struct Rng(SplitMix64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0.next_u64()
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }

    fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[self.below(items.len())]
    }
}

/// Sequences run; `FMI_RANDOM_SEQUENCES` lowers it for runs under valgrind.
fn sequences() -> u64 {
    std::env::var("FMI_RANDOM_SEQUENCES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1000)
}
const CALLS: usize = 40;

/// A small track, so that every initialization is quick.
fn small_track(host: &Host) {
    for (name, value) in [
        ("track.length", 20.16),
        // A quarter of the shortest track picked below: the longest
        // absorbing layer both lengths take.
        ("boundary.absorbingLength", 2.52),
        ("monitor.x", 7.56),
        ("mudPumping.start", 6.0),
    ] {
        host.set_real(name, value);
    }
}

fn value(rng: &mut Rng, name: &str, start: f64) -> f64 {
    // The track length is kept small: a legal 5000 m would only make the
    // test slow, not different.
    if name == "track.length" {
        return rng.pick(&[20.16, 10.08, 0.0, -1.0, f64::NAN, 1e9]);
    }
    let scale = rng.pick(&[1.0, 0.5, 2.0, 0.0, -1.0, 1e-3]);
    rng.pick(&[
        start * scale,
        f64::NAN,
        f64::INFINITY,
        -f64::INFINITY,
        1e300,
        -1e300,
        start * scale + 1.0,
    ])
}

#[test]
fn random_call_sequences_always_answer_with_a_status() {
    let table = table(WHEELS);
    let reals: Vec<(u32, String, f64)> = table
        .variables
        .iter()
        .filter(|v| v.kind == Kind::Real)
        .map(|v| {
            let start = match v.start {
                Some(fmi2::variables::Start::Real(s)) => s,
                _ => 0.0,
            };
            (v.vr, v.name.clone(), start)
        })
        .collect();
    let fatal = fmi2Status::fmi2Fatal;
    let mut calls = 0;
    let mut restores = 0;
    let count = sequences();
    for seed in 0..count {
        let mut rng = Rng(SplitMix64(seed));
        let host = Host::new();
        small_track(&host);
        // Each state with the outputs read when it was saved (None when
        // they could not be read, or for a deserialized copy).
        let mut states: Vec<(fmi2FMUstate, Option<Vec<f64>>)> = Vec::new();
        let mut time = 0.0;
        for _ in 0..CALLS {
            calls += 1;
            let action = rng.below(17);
            // SAFETY (whole block): the instance is live, every pointer
            // points at a live local of the right length.
            let status = unsafe {
                match action {
                    0 => fmi2SetupExperiment(
                        host.c,
                        0,
                        0.0,
                        rng.pick(&[0.0, -1.0, f64::NAN]),
                        0,
                        0.0,
                    ),
                    1 => fmi2EnterInitializationMode(host.c),
                    2 => fmi2ExitInitializationMode(host.c),
                    3 | 4 => {
                        let (r, name, start) = reals[rng.below(reals.len())].clone();
                        let r = if rng.below(10) == 0 { 999_999 } else { r };
                        let v = value(&mut rng, &name, start);
                        fmi2SetReal(host.c, &r, 1, &v)
                    }
                    5 => {
                        let (r, _, _) = reals[rng.below(reals.len())].clone();
                        let mut v = f64::NAN;
                        let s = fmi2GetReal(host.c, &r, 1, &mut v);
                        assert!(
                            s != fmi2Status::fmi2OK || v.is_finite(),
                            "seed {seed}: GetReal {r} = {v}"
                        );
                        s
                    }
                    6 | 7 => {
                        let h = rng.pick(&[
                            1e-4,
                            1e-3,
                            3.3e-4,
                            0.0,
                            -1e-3,
                            f64::NAN,
                            f64::INFINITY,
                            0.02,
                        ]);
                        // Some masters pass h as the difference of two time
                        // points on a grid: h then carries their round-off.
                        let h = if rng.below(3) == 0 && h.is_finite() {
                            (time + 1e3 + h) - (time + 1e3)
                        } else {
                            h
                        };
                        let t = if rng.below(4) == 0 { time + 1.0 } else { time };
                        let s = fmi2DoStep(host.c, t, h, fmi2False);
                        if s == fmi2Status::fmi2OK {
                            time = t + h;
                        }
                        s
                    }
                    8 => {
                        let mut state: fmi2FMUstate = ptr::null_mut();
                        let s = fmi2GetFMUstate(host.c, &mut state);
                        if !state.is_null() {
                            states.push((state, host.try_outputs()));
                        }
                        s
                    }
                    9 => match states.last() {
                        Some((state, saved)) => {
                            let s = fmi2SetFMUstate(host.c, *state);
                            if let (fmi2Status::fmi2OK, Some(saved)) = (s, saved) {
                                // A state saved in the error state before any
                                // build resumes in initialization mode, where
                                // outputs that cannot be computed are a warning.
                                match host.try_outputs() {
                                    Some(now) => {
                                        assert_eq!(
                                            &now, saved,
                                            "seed {seed}: outputs after restoring a state"
                                        );
                                        restores += 1;
                                    }
                                    None => assert!(
                                        host.messages().last().is_some_and(|m| m.status
                                            == fmi2Status::fmi2Warning as i32
                                            && m.text.contains("cannot be computed yet")),
                                        "seed {seed}: {:?}",
                                        host.messages().last()
                                    ),
                                }
                            }
                            s
                        }
                        None => fmi2SetFMUstate(host.c, ptr::null_mut()),
                    },
                    10 => {
                        let Some(&(state, _)) = states.last() else {
                            continue;
                        };
                        let mut size = 0usize;
                        let s = fmi2SerializedFMUstateSize(host.c, state, &mut size);
                        if s != fmi2Status::fmi2OK {
                            s
                        } else {
                            let mut bytes = vec![0 as fmi2Byte; size];
                            let s = fmi2SerializeFMUstate(host.c, state, bytes.as_mut_ptr(), size);
                            assert_ne!(s, fatal);
                            // Corrupt some of them: a byte flipped or the tail cut.
                            match rng.below(3) {
                                0 if size > 0 => {
                                    let k = rng.below(size);
                                    bytes[k] = bytes[k].wrapping_add(1);
                                }
                                1 => bytes.truncate(rng.below(size.max(1))),
                                _ => {}
                            }
                            let mut fresh: fmi2FMUstate = ptr::null_mut();
                            let s = fmi2DeSerializeFMUstate(
                                host.c,
                                bytes.as_ptr(),
                                bytes.len(),
                                &mut fresh,
                            );
                            if !fresh.is_null() {
                                states.push((fresh, None));
                            }
                            s
                        }
                    }
                    11 => match states.pop() {
                        Some((mut state, _)) => fmi2FreeFMUstate(host.c, &mut state),
                        None => continue,
                    },
                    12 => {
                        let r = [vr("wheel[1].x"), vr("wheel[1].F")];
                        let order = [rng.pick(&[1, 0, 2]), 1];
                        let values = [
                            rng.pick(&[69.4, f64::NAN, -5.0]),
                            rng.pick(&[0.0, 1e7, f64::INFINITY]),
                        ];
                        fmi2SetRealInputDerivatives(
                            host.c,
                            r.as_ptr(),
                            2,
                            order.as_ptr(),
                            values.as_ptr(),
                        )
                    }
                    13 => {
                        let s = fmi2Reset(host.c);
                        if s == fmi2Status::fmi2OK {
                            time = 0.0;
                            small_track(&host);
                        }
                        s
                    }
                    14 => fmi2Terminate(host.c),
                    15 => {
                        // Counts no host can mean, with one-element arrays:
                        // refused before anything is read.
                        let n = rng.pick(&[1usize << 25, 1 << 36, usize::MAX / 16]);
                        let (r, v, order, b) = ([vr("wheel[1].F")], [1.0], [1], [fmi2True]);
                        let mut out = [0.0];
                        let s = match rng.below(4) {
                            0 => fmi2SetReal(host.c, r.as_ptr(), n, v.as_ptr()),
                            1 => fmi2GetReal(host.c, r.as_ptr(), n, out.as_mut_ptr()),
                            2 => fmi2SetBoolean(host.c, r.as_ptr(), n, b.as_ptr()),
                            _ => fmi2SetRealInputDerivatives(
                                host.c,
                                r.as_ptr(),
                                n,
                                order.as_ptr(),
                                v.as_ptr(),
                            ),
                        };
                        assert_eq!(s, fmi2Status::fmi2Error, "seed {seed}: count {n}");
                        s
                    }
                    _ => {
                        let mut t = f64::NAN;
                        fmi2GetRealStatus(host.c, fmi2LastSuccessfulTime, &mut t)
                    }
                }
            };
            assert_ne!(
                status,
                fatal,
                "seed {seed}, action {action}: {:?}",
                host.messages().last()
            );
        }
        for (mut state, _) in states {
            // SAFETY: each state came from this live instance and is freed once.
            let s = unsafe { fmi2FreeFMUstate(host.c, &mut state) };
            assert_eq!(s, fmi2Status::fmi2OK, "seed {seed}: freeing a state");
        }
    }
    println!(
        "{calls} random calls in {count} sequences, all answered; \
         {restores} restores gave back the saved outputs"
    );
    assert!(restores > 0, "no state was restored with readable outputs");
}
