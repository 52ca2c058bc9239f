//! The subgrade integrated explicitly (`explicit_soil`): stable at the
//! stable step it reports, keeping implicit the elements `solver.dt` would
//! make unstable, refusing any step above the stable step with the limit in
//! the error, and lumping the soil's mass without changing it.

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
    let (u, v) = (&state.displacement, &state.velocity);
    0.5 * system.mass.form(pattern, v, v) + 0.5 * system.stiffness.form(pattern, u, u)
}

/// Released from a displacement field that excites every mode up to the
/// mesh's highest, without damping (where the stable step is 2 / omega
/// exactly) and with the default damping, a track stepping at exactly its
/// stable step keeps its energy bounded over 3000 steps. An unstable scheme
/// grows by a factor per step, so 10 times the initial energy, the bound
/// asserted, would be passed within a few hundred steps; a stable one stays
/// within the few-fold ratio of its discrete energy to the physical one
/// near the limit. (The stable step is a bound on the safe side; the unit
/// test in `newmark` steps past the true limit and sees the growth.)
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

/// Row-sum lumping keeps the soil's mass: a rigid vertical and a rigid
/// horizontal translation of the soil carry the same kinetic energy with
/// the soil explicit as implicit (1e-12 relative, round-off of the sums),
/// and the soil's lumped mass has no entry off the diagonal. On the
/// spring-dashpot bottom, where no soil dof is fixed: over a fixed bottom
/// the consistent mass's coupling to the fixed nodes leaves the system,
/// while lumping gives that mass to the free nodes above (3.660e6 against
/// 3.902e6 kg for the horizontal translation over the default fixed
/// bottom).
#[test]
fn lumping_keeps_the_soils_mass() {
    let [implicit, explicit] = [false, true].map(|explicit_soil| {
        TrackModel::new(TrackParams {
            explicit_soil,
            bottom_absorbing: true,
            ..centred_case(60.48, 6.3)
        })
        .expect("a track")
    });
    let soil = &explicit.mesh().soil;
    for axis in 0..2 {
        let mut moved = vec![false; explicit.dof_count()];
        for row in 0..soil.rows() {
            for column in 0..soil.columns {
                if let Some(d) = soil.node(row, column)[axis] {
                    moved[d] = true;
                }
            }
        }
        let [consistent, lumped] = [&implicit, &explicit].map(|model| {
            let system = model.system();
            let pattern = &system.pattern;
            let mut total = 0.0;
            for col in (0..pattern.n).filter(|&c| moved[c]) {
                for p in pattern.col_ptr[col]..pattern.col_ptr[col + 1] {
                    let row = pattern.rows[p];
                    if moved[row] {
                        assert!(
                            !(model.params().explicit_soil
                                && row != col
                                && system.mass.0[p] != 0.0),
                            "a lumped soil mass off the diagonal at ({row}, {col})"
                        );
                        total += system.mass.0[p];
                    }
                }
            }
            total
        });
        println!("axis {axis}: soil mass {consistent:.6e} consistent, {lumped:.6e} lumped");
        assert!(consistent > 0.0);
        assert!(
            (lumped - consistent).abs() <= 1e-12 * consistent,
            "{lumped} against {consistent}"
        );
    }
}
