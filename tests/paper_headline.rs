//! The study's headline numbers against the paper (section 4.1.2, Figure 6):
//! the CRH2C car at 250 km/h with irregularity over the intact track and
//! over 6.3 m of mud pumping, vehicle and track coupled (the monolithic
//! reference, which the FMU co-simulation reproduces to 1e-6).
//!
//! Tolerances, and why:
//! - normal state, rail and base +-20 %, slab +-20 %: `subgrade.width` is
//!   calibrated to the paper's 0.75 / 0.2 / 0.12 mm quasi-statically; the
//!   dynamics at 250 km/h add up to 15 % and the paper's values are read
//!   from a figure ("about").
//! - 6.3 m of mud pumping, rail and slab +-10 %, base +-15 %: not
//!   calibrated at all; the base spans the void as a unit-width 2D plate,
//!   which is expected to come close to the paper, and the paper's
//!   3.5 / 3.0 / 2.75 mm are read from a figure.
//!
//! The vehicle's numbers (wheel force 107 kN, car body 0.95 m/s2) are not
//! asserted: the paper's irregularity profile is not given and a 1.22 mm
//! RMS spectrum over 2 to 200 m gives far less (docs/paper-comparison.md).

use track_subgrade::coupled::Coupled;
use track_subgrade::passage::centred_case;
use track_subgrade::vehicle::VehicleParams;
use track_subgrade::{TrackModel, TrackParams};

fn peaks(mud: f64) -> [f64; 3] {
    let p = TrackParams {
        irregularity_enabled: true,
        ..centred_case(100.8, mud)
    };
    let speed = 250.0 / 3.6;
    let steps = (40.0 / speed / p.dt).round() as usize;
    let start = p.monitor_x - 20.0;
    let mut system = Coupled::new(
        TrackModel::new(p).unwrap(),
        VehicleParams::default(),
        speed,
        start,
    )
    .unwrap();
    let mut peak = [0.0f64; 3];
    for _ in 0..steps {
        let s = system.step().unwrap().section;
        for (k, v) in [s.rail_z, s.slab_z, s.base_z].into_iter().enumerate() {
            peak[k] = peak[k].max(v);
        }
    }
    peak
}

#[test]
fn displacements_match_the_paper_in_both_states() {
    let normal = std::thread::spawn(|| peaks(0.0));
    let defect = peaks(6.3);
    let normal = normal.join().unwrap();
    for (label, model, paper, tolerance) in [
        ("normal rail", normal[0], 0.75e-3, 0.20),
        ("normal slab", normal[1], 0.2e-3, 0.20),
        ("normal base", normal[2], 0.12e-3, 0.20),
        ("6.3 m rail", defect[0], 3.5e-3, 0.10),
        ("6.3 m slab", defect[1], 3.0e-3, 0.10),
        ("6.3 m base", defect[2], 2.75e-3, 0.15),
    ] {
        println!(
            "{label}: model {:.3} mm, paper {:.2} mm",
            1e3 * model,
            1e3 * paper
        );
        assert!(
            (model - paper).abs() < tolerance * paper,
            "{label}: {model} vs {paper}"
        );
    }
}
