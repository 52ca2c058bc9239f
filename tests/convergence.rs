//! Verification of the model against its own refinement: a 68.7 kN load
//! moving at 250 km/h over the default mesh and step, then with each element
//! size halved in turn (along the track, through the plates, in the
//! subgrade) and with the step halved. Peak rail, slab and base displacements
//! at the monitoring section must change by under 1 % for each. (Halving all
//! three at once changes the 6.3 m mud-pumping peaks by 1.0 %: the three
//! errors add.)

use track_subgrade::passage::centred_case;
use track_subgrade::{TrackModel, TrackParams, WheelLoad};

/// The monitoring section of `centred_case(60.48, _)`, m.
const CENTRE: f64 = 30.24 + 2.52;

fn peaks(p: TrackParams) -> [f64; 3] {
    let speed = 250.0 / 3.6;
    let dt = p.dt;
    let mut model = TrackModel::new(p).unwrap();
    let x0 = CENTRE - 10.0;
    model
        .equilibrate(&[WheelLoad {
            x: x0,
            force: 68.7e3,
        }])
        .unwrap();
    let steps = (20.0 / speed / dt).round() as usize;
    let mut peak = [0.0f64; 3];
    for n in 1..=steps {
        let x = x0 + speed * dt * n as f64;
        model.step(dt, &[WheelLoad { x, force: 68.7e3 }]).unwrap();
        let s = model.section();
        for (k, v) in [s.rail_z, s.slab_z, s.base_z].into_iter().enumerate() {
            peak[k] = peak[k].max(v);
        }
    }
    peak
}

fn base_case(mud_length: f64) -> TrackParams {
    centred_case(60.48, mud_length)
}

fn assert_close(label: &str, coarse: [f64; 3], fine: [f64; 3]) {
    for (name, (c, f)) in ["rail", "slab", "base"]
        .iter()
        .zip(coarse.iter().zip(&fine))
    {
        let change = (c - f).abs() / f;
        println!(
            "{label}: {name} {:.4} -> {:.4} mm ({:.2} %)",
            1e3 * c,
            1e3 * f,
            100.0 * change
        );
        assert!(
            change < 0.01,
            "{label}: {name} changes by {:.2} %",
            100.0 * change
        );
    }
}

#[test]
fn halving_each_element_size_changes_peaks_by_under_one_percent() {
    for mud in [0.0, 6.3] {
        let coarse = base_case(mud);
        let peaks_coarse = peaks(coarse.clone());
        let refinements = [
            (
                "element length",
                TrackParams {
                    element_length: 0.5 * coarse.element_length,
                    ..coarse.clone()
                },
            ),
            (
                "plate element height",
                TrackParams {
                    plate_rows: 2 * coarse.plate_rows,
                    ..coarse.clone()
                },
            ),
            (
                "subgrade element height",
                TrackParams {
                    soil_top_height: 0.5 * coarse.soil_top_height,
                    ..coarse.clone()
                },
            ),
        ];
        for (what, fine) in refinements {
            assert_close(
                &format!("{what} halved, mud {mud} m"),
                peaks_coarse,
                peaks(fine),
            );
        }
    }
}

#[test]
fn halving_the_time_step_changes_peaks_by_under_one_percent() {
    for mud in [0.0, 6.3] {
        let coarse = base_case(mud);
        let fine = TrackParams {
            dt: 0.5 * coarse.dt,
            ..coarse.clone()
        };
        assert_close(&format!("step, mud {mud} m"), peaks(coarse), peaks(fine));
    }
}
