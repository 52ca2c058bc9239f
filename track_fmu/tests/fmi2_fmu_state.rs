//! FMU states before the model exists: get/set, free, and the serialized
//! format (round trip, and rejection of garbage, truncation, damage and
//! foreign versions).

mod support;

use std::ptr;

use fmi2::hash::fnv1a;
use fmi2::types::fmi2Status::{fmi2Error, fmi2OK};
use fmi2::types::*;
use support::Host;
use track_fmu::exports::*;

fn serialize(h: &Host, state: fmi2FMUstate) -> Vec<u8> {
    let mut size = 0;
    assert_eq!(
        unsafe { fmi2SerializedFMUstateSize(h.c, state, &mut size) },
        fmi2OK
    );
    let mut bytes = vec![0 as fmi2Byte; size];
    let status = unsafe { fmi2SerializeFMUstate(h.c, state, bytes.as_mut_ptr(), size) };
    assert_eq!(status, fmi2OK);
    bytes.iter().map(|&b| b as u8).collect()
}

fn deserialize(h: &Host, bytes: &[u8], slot: &mut fmi2FMUstate) -> fmi2Status {
    let raw: Vec<fmi2Byte> = bytes.iter().map(|&b| b as fmi2Byte).collect();
    unsafe { fmi2DeSerializeFMUstate(h.c, raw.as_ptr(), raw.len(), slot) }
}

fn configured() -> (Host, fmi2FMUstate) {
    let h = Host::new();
    h.enter_init();
    assert_eq!(h.set_real("slab.thickness", 0.25), fmi2OK);
    assert_eq!(h.set_real("wheel[3].x", 101.5), fmi2OK);
    let mut state = ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(h.c, &mut state) }, fmi2OK);
    assert!(!state.is_null());
    (h, state)
}

#[test]
fn get_set_restores_parameters_inputs_and_mode() {
    let (h, mut state) = configured();
    unsafe {
        assert_eq!(fmi2Reset(h.c), fmi2OK);
        assert_eq!(fmi2SetFMUstate(h.c, state), fmi2OK);
    }
    // The state was taken in initialization mode: reading is legal again.
    assert_eq!(h.get_real("slab.thickness"), 0.25);
    assert_eq!(h.get_real("wheel[3].x"), 101.5);
    unsafe {
        assert_eq!(fmi2FreeFMUstate(h.c, &mut state), fmi2OK);
        assert!(state.is_null());
        assert_eq!(
            fmi2FreeFMUstate(h.c, &mut state),
            fmi2OK,
            "freeing NULL is a no-op"
        );
    }
}

#[test]
fn get_fmu_state_overwrites_a_given_state() {
    let (h, mut state) = configured();
    let before = state;
    assert_eq!(h.set_real("slab.thickness", 0.3), fmi2OK);
    assert_eq!(unsafe { fmi2GetFMUstate(h.c, &mut state) }, fmi2OK);
    assert_eq!(state, before, "reused, not leaked");
    assert_eq!(h.set_real("slab.thickness", 0.1), fmi2OK);
    assert_eq!(unsafe { fmi2SetFMUstate(h.c, state) }, fmi2OK);
    assert_eq!(h.get_real("slab.thickness"), 0.3);
    unsafe { fmi2FreeFMUstate(h.c, &mut state) };
}

#[test]
fn serialized_round_trip_into_another_instance() {
    let (h, mut state) = configured();
    let bytes = serialize(&h, state);
    let other = Host::new();
    let mut copy = ptr::null_mut();
    assert_eq!(
        deserialize(&other, &bytes, &mut copy),
        fmi2OK,
        "{:?}",
        other.messages()
    );
    assert!(!copy.is_null(), "deserializing into NULL allocates");
    assert_eq!(
        serialize(&other, copy),
        bytes,
        "bytes are self-contained and stable"
    );
    assert_eq!(unsafe { fmi2SetFMUstate(other.c, copy) }, fmi2OK);
    assert_eq!(other.get_real("slab.thickness"), 0.25);
    assert_eq!(other.get_real("wheel[3].x"), 101.5);
    unsafe {
        fmi2FreeFMUstate(other.c, &mut copy);
        fmi2FreeFMUstate(h.c, &mut state);
    }
}

#[test]
fn serialize_into_a_short_buffer_is_refused() {
    let (h, mut state) = configured();
    let mut bytes = [0 as fmi2Byte; 16];
    assert_eq!(
        unsafe { fmi2SerializeFMUstate(h.c, state, bytes.as_mut_ptr(), 16) },
        fmi2Error
    );
    assert!(h.logged_error(&["buffer holds 16 bytes"]));
    unsafe { fmi2FreeFMUstate(h.c, &mut state) };
}

/// Rejects `bytes` with a message containing `needle`, leaving the slot NULL.
fn rejects(h: &Host, bytes: &[u8], needle: &str) {
    h.clear();
    let mut slot = ptr::null_mut();
    assert_eq!(deserialize(h, bytes, &mut slot), fmi2Error, "{needle}");
    assert!(slot.is_null());
    assert!(
        h.logged_error(&[
            "fmi2DeSerializeFMUstate",
            "rejected serialized state",
            needle
        ]),
        "{needle}: {:?}",
        h.messages()
    );
}

/// Recomputes the trailing checksum after an edit.
fn reseal(bytes: &mut [u8]) {
    let n = bytes.len() - 8;
    let sum = fnv1a(&bytes[..n]);
    bytes[n..].copy_from_slice(&sum.to_le_bytes());
}

#[test]
fn garbage_is_rejected_with_a_message() {
    let (h, mut state) = configured();
    let good = serialize(&h, state);

    // Random bytes (a fixed LCG, so the test is reproducible).
    let mut x: u64 = 0x2545_f491_4f6c_dd1d;
    for len in [0usize, 1, 31, 32, 500, good.len()] {
        let noise: Vec<u8> = (0..len)
            .map(|_| {
                x = x.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1);
                (x >> 56) as u8
            })
            .collect();
        rejects(&h, &noise, if len < 32 { "too short" } else { "bad magic" });
    }
    // Truncated anywhere.
    for cut in [good.len() - 1, good.len() / 2, 40] {
        rejects(&h, &good[..cut], "checksum");
    }
    // One flipped bit in the payload.
    let mut flipped = good.clone();
    flipped[60] ^= 0x10;
    rejects(&h, &flipped, "checksum mismatch");
    // A future format version.
    let mut version = good.clone();
    version[8] = 99;
    reseal(&mut version);
    rejects(&h, &version, "format version 99");
    // Another wheel count: 7 inputs where this FMU has two per wheel.
    let mut wheels = good.clone();
    wheels[12] = 7;
    reseal(&mut wheels);
    rejects(&h, &wheels, "7 inputs");
    // A resealed length field that announces more than there is.
    let mut length = good.clone();
    let at = 8 + 4 + 4 + 8 + 1 + 3 * 8;
    length[at..at + 4].copy_from_slice(&u32::MAX.to_le_bytes());
    reseal(&mut length);
    rejects(&h, &length, "Real parameters");
    // Trailing bytes.
    let mut longer = good.clone();
    longer.splice(good.len() - 8..good.len() - 8, [0u8; 3]);
    reseal(&mut longer);
    rejects(&h, &longer, "unexpected bytes");

    // The original still deserializes into an existing state, in place.
    let mut slot = state;
    assert_eq!(deserialize(&h, &good, &mut slot), fmi2OK);
    assert_eq!(slot, state);
    unsafe { fmi2FreeFMUstate(h.c, &mut state) };
}
