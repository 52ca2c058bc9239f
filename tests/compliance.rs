//! The rail compliance under the wheels against its definition: the change
//! of the rail displacement under wheel i after one communication step per
//! newton added to wheel j's force, held over the step, measured with the
//! model's own step from the same state. The model is linear, so the two
//! agree to round-off; the tolerance, 1e-9 of the largest entry, is far
//! above the round-off of a difference of displacements (about 1e-12
//! relative) and far below any error of method.

use track_subgrade::passage::centred_case;
use track_subgrade::{TrackModel, TrackParams, WheelLoad};

/// The monitoring section of `centred_case(60.48, _)`, m.
const CENTRE: f64 = 30.24 + 2.52;

fn model(mud: f64, explicit_soil: bool) -> TrackModel {
    TrackModel::new(TrackParams {
        explicit_soil,
        ..centred_case(60.48, mud)
    })
    .expect("valid parameters")
}

/// Wheels of a bogie and the next, one of them off the track.
fn wheels(force: [f64; 4]) -> Vec<WheelLoad> {
    [CENTRE - 1.3, CENTRE + 1.2, CENTRE + 3.9, 61.0]
        .iter()
        .zip(force)
        .map(|(&x, force)| WheelLoad {
            x,
            force: if x > 60.48 { 0.0 } else { force },
        })
        .collect()
}

fn z_after(model: &mut TrackModel, dt: f64, substeps: usize, force: [f64; 4]) -> Vec<f64> {
    let start = model.state();
    let loads = wheels(force);
    for _ in 0..substeps {
        model.step(dt, &loads).expect("step");
    }
    let z = loads.iter().map(|w| model.rail_displacement(w.x)).collect();
    model.restore(&start).expect("restore");
    z
}

fn check(mud: f64, dt: f64, substeps: usize, explicit_soil: bool) {
    let mut m = model(mud, explicit_soil);
    let base = [68.7e3, 70.1e3, 66.0e3, 0.0];
    m.equilibrate(&wheels(base)).expect("static");
    // Move off equilibrium first, so that the state is not special.
    for k in 0..5 {
        let f = base.map(|f| f * (1.0 + 0.05 * k as f64));
        m.step(dt, &wheels(f)).expect("step");
    }
    let x: Vec<f64> = wheels(base).iter().map(|w| w.x).collect();
    let mut c = vec![0.0; 16];
    m.compliance(&x, dt, substeps, &mut c).expect("compliance");
    let reference = z_after(&mut m, dt, substeps, base);
    let largest = c.iter().fold(0.0f64, |a, &v| a.max(v.abs()));
    assert!(
        largest > 1e-10,
        "compliance {largest:e} m/N is implausibly small"
    );
    let delta = 1e4;
    for j in 0..3 {
        let mut pushed = base;
        pushed[j] += delta;
        let z = z_after(&mut m, dt, substeps, pushed);
        for i in 0..4 {
            let measured = (z[i] - reference[i]) / delta;
            let error = (c[i * 4 + j] - measured).abs();
            assert!(
                error <= 1e-9 * largest,
                "mud {mud} m, {substeps} x {dt} s: C[{i}][{j}] = {:e}, step gives {measured:e}",
                c[i * 4 + j]
            );
        }
    }
    for i in 0..4 {
        for j in 0..4 {
            // Maxwell-Betti: the step's operator is symmetric.
            let (a, b) = (c[i * 4 + j], c[j * 4 + i]);
            assert!(
                (a - b).abs() <= 1e-9 * largest,
                "C[{i}][{j}] = {a:e}, C[{j}][{i}] = {b:e}"
            );
        }
        assert_eq!(c[i * 4 + 3], 0.0, "a force off the track moves nothing");
    }
    assert!(
        c[3 * 4..].iter().all(|&v| v == 0.0),
        "the wheel off the track"
    );
}

#[test]
fn one_substep_matches_the_step() {
    check(0.0, 1e-4, 1, false);
    check(6.3, 1e-4, 1, false);
}

#[test]
fn several_substeps_match_the_steps() {
    check(6.3, 1e-4, 4, false);
    check(0.0, 2.5e-5, 3, false);
}

/// With the subgrade integrated explicitly, whose forces enter a substep
/// from its predictors only.
#[test]
fn substeps_with_the_explicit_soil_match_the_steps() {
    check(6.3, 1e-4, 1, true);
    check(0.0, 1e-4, 4, true);
}

/// The compliance a model keeps between calls (its columns and the blocks
/// between the wheels' dofs) is the compliance a new model computes: over
/// wheels moving through several rail elements, one of them leaving the
/// track on the way, and a change of step size and back with the wheels
/// standing, each call gives the same bits as the first call of a model
/// built for it.
#[test]
fn the_kept_compliance_follows_the_wheels() {
    let mut kept = model(6.3, false);
    let n = 4;
    for k in 0..24 {
        let moved = if k < 10 { k } else { 9.max(k - 3) };
        let shift = 0.09 * moved as f64;
        let x: Vec<f64> = [CENTRE - 1.3, CENTRE + 1.2, CENTRE + 3.9, 59.6]
            .iter()
            .map(|&x| x + shift)
            .collect();
        let dt = if (10..13).contains(&k) { 5e-5 } else { 1e-4 };
        let mut c = vec![0.0; n * n];
        kept.compliance(&x, dt, 1, &mut c).expect("compliance");
        let mut fresh = vec![0.0; n * n];
        model(6.3, false)
            .compliance(&x, dt, 1, &mut fresh)
            .expect("compliance");
        assert_eq!(c, fresh, "call {k}, wheels at {x:?} m, dt {dt} s");
    }
}
