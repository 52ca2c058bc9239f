//! Step sizes as masters pass them: h = t[k+1] - t[k] on a time grid far
//! from t = 0 wobbles in its last bits, and some masters alternate a few
//! step sizes. Neither may refactorize the effective matrix on every step:
//! counted, not timed.

use track_subgrade::params::MudPumping;
use track_subgrade::{TrackModel, TrackParams, WheelLoad};

fn model() -> TrackModel {
    let p = TrackParams {
        track_length: 60.48,
        monitor_x: 32.76,
        mud_pumping: MudPumping {
            start: 32.76,
            ..TrackParams::default().mud_pumping
        },
        ..TrackParams::default()
    };
    let mut m = TrackModel::new(p).expect("valid parameters");
    m.equilibrate(&[WheelLoad {
        x: 30.0,
        force: 68.7e3,
    }])
    .expect("static");
    m
}

#[test]
fn steps_from_a_time_grid_far_from_zero_reuse_the_factor() {
    for start in [1.0, 1e3, 1e5] {
        let mut m = model();
        let wheel = [WheelLoad {
            x: 30.0,
            force: 68.7e3,
        }];
        let mut wobbled = false;
        for k in 0..200 {
            let h = (start + (k + 1) as f64 * 1e-4) - (start + k as f64 * 1e-4);
            wobbled |= h != 1e-4;
            m.step(h, &wheel).expect("step");
        }
        assert!(
            start < 10.0 || wobbled,
            "t = {start}: the grid should wobble"
        );
        assert_eq!(m.factorizations(), 1, "t = {start}");
    }
}

#[test]
fn alternating_step_sizes_factorize_each_once() {
    let mut m = model();
    let wheel = [WheelLoad {
        x: 30.0,
        force: 68.7e3,
    }];
    for k in 0..100 {
        let h = [1e-4, 7.5e-5, 5e-5][k % 3];
        m.step(h, &wheel).expect("step");
    }
    assert_eq!(m.factorizations(), 3);
}
