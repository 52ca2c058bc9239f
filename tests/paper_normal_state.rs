//! Verification rung 7, normal state: the default model under the paper's car
//! (four 68.7 kN wheels, bogie centres 17.5 m apart, wheelbase 2.5 m) passing
//! a slab centre quasi-statically. The paper reports about 0.75, 0.2 and
//! 0.12 mm for rail, slab and base under the moving car at 250 km/h.
//! `subgrade.width` is calibrated to these values (docs/model.md), so
//! this is a regression guard on that calibration; the tolerances are the
//! precision the paper's "about" values are read with from its Figure 6
//! (rail and base +-5 %, slab +-10 %, whose model gap to the base is
//! 0.1 mm where the paper's is 0.08 mm).

use track_subgrade::params::MudPumping;
use track_subgrade::passage::quasi_static_peaks;
use track_subgrade::vehicle::VehicleParams;
use track_subgrade::{TrackModel, TrackParams, WheelLoad};

const CENTRE: f64 = 50.4 + 2.52;

#[test]
fn car_passage_matches_the_papers_normal_state() {
    let p = TrackParams {
        track_length: 100.8,
        monitor_x: CENTRE,
        mud_pumping: MudPumping {
            start: CENTRE,
            ..TrackParams::default().mud_pumping
        },
        ..TrackParams::default()
    };
    let mut model = TrackModel::new(p).unwrap();
    let peak = quasi_static_peaks(&mut model, &VehicleParams::default()).unwrap();
    model
        .equilibrate(&[WheelLoad {
            x: CENTRE,
            force: 68.7e3,
        }])
        .unwrap();
    let one = model.section();
    println!(
        "car passage: rail {:.3} slab {:.3} base {:.3} mm; one wheel: rail {:.3} slab {:.3} base {:.3} subgrade {:.3} mm",
        1e3 * peak[0], 1e3 * peak[1], 1e3 * peak[2], 1e3 * one.rail_z, 1e3 * one.slab_z, 1e3 * one.base_z, 1e3 * one.subgrade_z
    );
    for (value, paper, tolerance) in [
        (peak[0], 0.75e-3, 0.05),
        (peak[1], 0.2e-3, 0.10),
        (peak[2], 0.12e-3, 0.05),
    ] {
        assert!(
            (value - paper).abs() < tolerance * paper,
            "{value} vs {paper}"
        );
    }
}
