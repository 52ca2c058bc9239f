//! The subgrade integrated explicitly (`explicit_soil`): stable at the
//! stable step it reports, keeping implicit the elements `solver.dt` would
//! make unstable, refusing any step above the stable step with the limit in
//! the error, and agreeing with the implicit track where the two should
//! agree (the static state, which no mass enters).

use track_subgrade::error::{Input, InputValid};
use track_subgrade::passage::centred_case;
use track_subgrade::{ModelError, TrackModel, TrackParams, TrackState, WheelLoad};

fn explicit(mud: f64) -> TrackParams {
    TrackParams {
        explicit_soil: true,
        ..centred_case(60.48, mud)
    }
}

/// 1/2 v^T M v + 1/2 u^T K u, J.
fn energy(model: &TrackModel, state: &TrackState) -> f64 {
    let system = model.system();
    let pattern = &system.pattern;
    let mut total = 0.0;
    for col in 0..pattern.n {
        for p in pattern.col_ptr[col]..pattern.col_ptr[col + 1] {
            let row = pattern.rows[p];
            total += 0.5 * system.mass.0[p] * state.velocity[row] * state.velocity[col];
            total +=
                0.5 * system.stiffness.0[p] * state.displacement[row] * state.displacement[col];
        }
    }
    total
}

/// Released from a displacement field that excites every mode up to the
/// mesh's highest, without damping (where the stable step is 2 / omega
/// exactly) and with the default damping, a track stepping at exactly its
/// stable step keeps its energy bounded over 3000 steps. An unstable scheme
/// grows by a factor per step (about 1.15 at 1 % above the limit), so 10
/// times the initial energy, the bound asserted, would be passed within a
/// few hundred steps; a stable one stays within the few-fold ratio of its
/// discrete energy to the physical one near the limit.
#[test]
fn free_vibration_at_the_stable_step_stays_bounded() {
    for damping_ratio in [0.0, 0.02] {
        let mut model = TrackModel::new(TrackParams {
            damping_ratio,
            ..explicit(6.3)
        })
        .expect("an explicit-soil track");
        let dt = model.stable_step().expect("a stable step");
        let n = model.dof_count();
        let field = TrackState {
            time: 0.0,
            displacement: (0..n)
                .map(|i| 1e-6 * (((i * 7919) % 1000) as f64 / 500.0 - 1.0))
                .collect(),
            velocity: vec![0.0; n],
            acceleration: vec![0.0; n],
        };
        model.restore(&field).expect("a state of this model");
        let initial = energy(&model, &field);
        let mut largest = initial;
        for _ in 0..3000 {
            model.step(dt, &[]).expect("a bounded step");
            largest = largest.max(energy(&model, &model.state()));
        }
        println!(
            "damping {damping_ratio}: stable step {dt:.4e} s, largest energy {:.3} of the initial",
            largest / initial
        );
        assert!(largest < 10.0 * initial, "{largest:e} against {initial:e}");
    }
}

/// The elements a larger `solver.dt` would make unstable stay implicit:
/// the stable step is never below it, and the reduced factor grows.
#[test]
fn a_larger_solver_dt_keeps_more_soil_implicit() {
    let default = TrackModel::new(explicit(0.0)).expect("an explicit-soil track");
    let limit = default.stable_step().expect("a stable step");
    assert!(limit >= 1e-4, "{limit:e}");
    for dt in [1.001 * limit, 2e-4, 5e-4] {
        let model = TrackModel::new(TrackParams {
            dt,
            ..explicit(0.0)
        })
        .expect("an explicit-soil track");
        let stable = model.stable_step().expect("a stable step");
        println!(
            "solver.dt {dt:.3e} s: stable step {stable:.3e} s, factor {}",
            model.factor_nnz()
        );
        assert!(stable >= dt, "{stable:e} below {dt:e}");
        assert!(model.factor_nnz() > default.factor_nnz());
    }
}

/// A step above the stable step is refused with the limit, and leaves
/// the state as it was.
#[test]
fn a_step_above_the_stable_step_is_refused() {
    let mut model = TrackModel::new(explicit(0.0)).expect("an explicit-soil track");
    let limit = model.stable_step().expect("a stable step");
    let wheel = [WheelLoad {
        x: 30.0,
        force: 68.7e3,
    }];
    model.equilibrate(&wheel).expect("static start");
    model.step(1e-4, &wheel).expect("a stable step");
    let before = model.state();
    match model.step(1.001 * limit, &wheel) {
        Err(ModelError::InvalidInput {
            input: Input::StepSize,
            valid: InputValid::ExplicitSoilStable { limit: reported },
            ..
        }) => assert_eq!(reported, limit),
        other => panic!("not refused: {other:?}"),
    }
    assert_eq!(model.state(), before);
}

/// The static state has no mass in it: with the soil explicit it is the
/// implicit track's to round-off (1e-12 of the largest displacement).
#[test]
fn the_static_state_is_the_implicit_tracks() {
    let wheel = [WheelLoad {
        x: 32.76,
        force: 68.7e3,
    }];
    let [implicit, explicit] = [false, true].map(|explicit_soil| {
        let mut model = TrackModel::new(TrackParams {
            explicit_soil,
            ..centred_case(60.48, 6.3)
        })
        .expect("a track");
        model.equilibrate(&wheel).expect("static state");
        model.state().displacement
    });
    let largest = implicit.iter().fold(0.0f64, |m, u| m.max(u.abs()));
    let difference = implicit
        .iter()
        .zip(&explicit)
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    assert!(
        difference <= 1e-12 * largest,
        "{difference:e} of {largest:e}"
    );
}
