//! The moving window against the same line computed as one fixed track.
//!
//! The tolerances are the accuracy asked of the window: 1 % of the peak
//! displacements, 3 % of the peak slab and base accelerations. The peak
//! subgrade acceleration is printed, not asserted: the fixed track itself
//! changes it by 3.1 % when lengthened beyond its far end (the
//! `window_margins` program prints both), so it cannot judge a window to
//! 3 %.

use track_subgrade::error::InputValid;
use track_subgrade::line::{LineTrack, WindowSettings};
use track_subgrade::params::MudPumping;
use track_subgrade::passage::{raise_peaks, static_wheels, PASSAGE_PEAKS};
use track_subgrade::vehicle::VehicleParams;
use track_subgrade::{ModelError, TrackModel, TrackParams, WheelLoad};

const MONITOR: f64 = 103.32;
const SPEED: f64 = 250.0 / 3.6;
/// The passage: the car centre within the car's length (25 m) and 5 m
/// of the section, m.
const PASSAGE: f64 = 30.0;

fn line(length: f64) -> TrackParams {
    TrackParams {
        track_length: length,
        monitor_x: MONITOR,
        mud_pumping: MudPumping {
            start: MONITOR - 3.15,
            length: 6.3,
            ..TrackParams::default().mud_pumping
        },
        ..TrackParams::default()
    }
}

fn settings() -> WindowSettings {
    WindowSettings {
        length: 100.8,
        rear_margin: 30.0,
        front_margin: 30.0,
        section_margin: 60.0,
    }
}

/// [`settings`] with the window's ends following the wheels alone: the
/// section margin would hold most of a short line in the window while
/// the car is on it, and these tests need moves.
fn following_the_wheels() -> WindowSettings {
    WindowSettings {
        section_margin: 0.0,
        ..settings()
    }
}

fn wheels_at(centre: f64) -> [WheelLoad; 4] {
    static_wheels(&VehicleParams::default(), centre)
}

#[test]
fn a_window_as_long_as_the_line_is_the_fixed_track() {
    let p = line(201.6);
    let whole = WindowSettings {
        length: 201.6,
        ..settings()
    };
    let mut fixed = TrackModel::new(p.clone()).unwrap();
    let mut moving = LineTrack::new(TrackParams {
        window: whole,
        ..p.clone()
    })
    .unwrap();
    fixed.equilibrate(&wheels_at(60.0)).unwrap();
    moving.equilibrate(&wheels_at(60.0)).unwrap();
    for k in 1..=200 {
        let w = wheels_at(60.0 + SPEED * p.dt * k as f64);
        fixed.step(p.dt, &w).unwrap();
        moving.step(p.dt, &w).unwrap();
    }
    assert_eq!(moving.moves(), 0);
    assert_eq!(moving.section(), fixed.section());
    assert_eq!(
        moving.rail_displacement(70.0),
        fixed.rail_displacement(70.0)
    );
}

#[test]
fn peaks_of_a_passage_on_a_moving_window_match_the_fixed_track() {
    passage_on_a_window_against_the_fixed_track(line(201.6), settings(), 3);
}

/// With the base-subgrade contact in compression only, the base lifts
/// beside the void on the window as on the fixed track: the same
/// tolerances, the accuracy asked of a window whatever the contact.
#[test]
fn with_the_unilateral_contact_too() {
    let wide = WindowSettings {
        length: 151.2,
        rear_margin: 50.0,
        front_margin: 50.0,
        ..WindowSettings::default()
    };
    passage_on_a_window_against_the_fixed_track(
        TrackParams {
            contact_unilateral: true,
            ..line(201.6)
        },
        wide,
        2,
    );
}

/// With the subgrade integrated explicitly the window carries the same
/// state across its moves: the same tolerances against the fixed track
/// with the explicit soil.
#[test]
fn with_the_explicit_soil_too() {
    passage_on_a_window_against_the_fixed_track(
        TrackParams {
            explicit_soil: true,
            ..line(201.6)
        },
        settings(),
        3,
    );
}

/// A zone longer than the window's room to spare (20.16 m, with the
/// window's 100.8 m and 30 m margins about a car of 20 m between its outer
/// wheels) is modelled whole while the car is near it: the window grows
/// over it and shrinks back past it, and the passage's peaks keep the
/// window's accuracy against the fixed track. The residual support (0.1)
/// keeps the base of the long void within the displacement limit.
#[test]
fn a_zone_longer_than_the_windows_room_is_modelled_whole() {
    let p = TrackParams {
        mud_pumping: MudPumping {
            start: MONITOR - 10.08,
            length: 20.16,
            residual: 0.1,
            ..TrackParams::default().mud_pumping
        },
        ..line(201.6)
    };
    passage_on_a_window_against_the_fixed_track(p.clone(), settings(), 3);
    // On a longer line, so that the window leaves the zone behind.
    let mut moving = LineTrack::new(TrackParams {
        window: settings(),
        track_length: 403.2,
        ..p.clone()
    })
    .unwrap();
    moving.equilibrate(&wheels_at(40.0)).unwrap();
    let mut longest = 0.0f64;
    for k in 1..=((220.0 - 40.0) / SPEED / p.dt) as usize {
        let centre = 40.0 + SPEED * p.dt * k as f64;
        moving.step(p.dt, &wheels_at(centre)).unwrap();
        longest = longest.max(moving.span().length);
    }
    println!("longest window {longest} m, last {:?}", moving.span());
    assert!(longest > 100.8 + 1e-9, "the window never grew: {longest} m");
    assert!(
        (moving.span().length - 100.8).abs() < 1e-9,
        "past the zone the window is {:?}",
        moving.span()
    );
}

/// The car's static loads at 250 km/h over the line `p`: the peaks at
/// the section on a moving window against the fixed track, while the car
/// is within [`PASSAGE`] of the section; the window moves at least
/// `moves` times on the way.
fn passage_on_a_window_against_the_fixed_track(
    p: TrackParams,
    window: WindowSettings,
    moves: usize,
) {
    peaks_on_a_window_against_the_fixed_track(p, window, moves, PASSAGE);
}

/// The car's static loads at 250 km/h over the line `p`, from 53.32 m
/// before its section (or 10 m before `before`) to [`PASSAGE`] past it:
/// the peaks at the section on a moving window against the fixed track,
/// while the car centre is less than `before` before the section or
/// within [`PASSAGE`] past it; the window moves at least `moves` times on
/// the way.
fn peaks_on_a_window_against_the_fixed_track(
    p: TrackParams,
    window: WindowSettings,
    moves: usize,
    before: f64,
) {
    let monitor = p.monitor_x;
    let (first, last) = (monitor - (before + 10.0).max(53.32), monitor + 36.68);
    let mut fixed = TrackModel::new(p.clone()).unwrap();
    let mut moving = LineTrack::new(TrackParams {
        window,
        ..p.clone()
    })
    .unwrap();
    fixed.equilibrate(&wheels_at(first)).unwrap();
    moving.equilibrate(&wheels_at(first)).unwrap();
    let steps = ((last - first) / SPEED / p.dt).round() as usize;
    let (mut peak_fixed, mut peak_moving) = ([0.0f64; 6], [0.0f64; 6]);
    for k in 1..=steps {
        let centre = first + SPEED * p.dt * k as f64;
        let w = wheels_at(centre);
        fixed.step(p.dt, &w).unwrap();
        moving.step(p.dt, &w).unwrap();
        if centre - monitor > PASSAGE || monitor - centre > before {
            continue;
        }
        raise_peaks(&mut peak_fixed, &fixed.section());
        raise_peaks(&mut peak_moving, &moving.section());
    }
    assert!(moving.moves() >= moves, "{} moves", moving.moves());
    let names = PASSAGE_PEAKS;
    let tolerance = [0.01, 0.01, 0.01, 0.03, 0.03, f64::INFINITY];
    for k in 0..6 {
        let (m, f) = (peak_moving[k], peak_fixed[k]);
        let error = (m / f - 1.0).abs();
        println!(
            "{}: fixed {f:.6e}, moving {m:.6e}, error {:.4} %",
            names[k],
            100.0 * error
        );
        assert!(error < tolerance[k], "{}", names[k]);
    }
}

/// An intact 302.4 m line, its section at 204.12 m, soil explicit (the
/// rolled study's scheme).
fn intact_line_soil_explicit() -> TrackParams {
    let p = TrackParams {
        track_length: 302.4,
        monitor_x: 204.12,
        explicit_soil: true,
        ..line(201.6)
    };
    TrackParams {
        mud_pumping: MudPumping {
            length: 0.0,
            ..p.mud_pumping
        },
        ..p
    }
}

/// The default window keeps its ends a section margin from the section
/// while the car nears and passes it: on intact track, where the
/// section's own accelerations are small, its peaks from 100 m before
/// the section keep the window's accuracy. Soil explicit, as in the
/// rolled study.
#[test]
fn a_window_keeps_its_ends_away_from_a_section_the_car_nears() {
    peaks_on_a_window_against_the_fixed_track(intact_line_soil_explicit(), settings(), 3, 100.0);
}

/// A section enters the window at its front end, and the next moves take
/// that end away again: on intact track, where the section's own
/// accelerations are small, a transient of a move would show. The track
/// that enters a window starts in static equilibrium with the track
/// carried across, so the peaks from 100 m before the section keep the
/// window's accuracy even with no section margin. Started at
/// rest instead, the base acceleration's peak over this run was 2.4
/// times the fixed track's and the slab's 3.4 % high. Soil explicit, as
/// in the rolled study.
#[test]
fn a_section_entering_the_window_sees_no_transient_of_the_moves() {
    peaks_on_a_window_against_the_fixed_track(
        intact_line_soil_explicit(),
        following_the_wheels(),
        3,
        100.0,
    );
}

#[test]
fn the_window_holds_as_many_dofs_on_a_100_km_line_as_on_a_short_one() {
    let dofs = |length: f64| {
        let mut moving = LineTrack::new(TrackParams {
            window: settings(),
            ..line(length)
        })
        .unwrap();
        moving.equilibrate(&wheels_at(300.0)).unwrap();
        (moving.model().dof_count(), moving.span())
    };
    let (short, span_short) = dofs(403.2);
    let (long, span_long) = dofs(100_000.0);
    assert_eq!(short, long);
    assert_eq!(span_short, span_long);
    let fixed = TrackModel::new(line(403.2)).unwrap().dof_count();
    assert!(
        short * 3 < fixed,
        "window {short} dofs, fixed track {fixed}"
    );
}

#[test]
fn a_window_has_the_node_columns_of_the_line_on_its_stretch() {
    let p = line(201.6);
    let columns = track_subgrade::mesh::Mesh::columns(&p).unwrap();
    let mut moving = LineTrack::new(TrackParams {
        window: following_the_wheels(),
        ..p.clone()
    })
    .unwrap();
    moving.equilibrate(&wheels_at(55.0)).unwrap();
    for k in 1..=4000 {
        moving
            .step(p.dt, &wheels_at(55.0 + SPEED * p.dt * k as f64))
            .unwrap();
        let span = moving.span();
        let own: Vec<f64> = moving
            .model()
            .mesh()
            .x
            .iter()
            .map(|x| x + span.start)
            .collect();
        let line: Vec<f64> = columns
            .iter()
            .copied()
            .filter(|&x| x > span.start + 1e-9 && x < span.end() - 1e-9)
            .collect();
        assert_eq!(own.len(), line.len() + 2, "window {span:?}");
        for (a, b) in own[1..own.len() - 1].iter().zip(&line) {
            assert!((a - b).abs() < 1e-9, "window {span:?}: {a} against {b}");
        }
    }
    assert!(moving.moves() >= 2);
}

#[test]
fn a_state_taken_before_a_move_restores_across_it() {
    let p = line(201.6);
    let mut moving = LineTrack::new(TrackParams {
        window: following_the_wheels(),
        ..p.clone()
    })
    .unwrap();
    moving.equilibrate(&wheels_at(55.0)).unwrap();
    let run = |moving: &mut LineTrack, from: usize, to: usize| {
        for k in from..to {
            moving
                .step(p.dt, &wheels_at(55.0 + SPEED * p.dt * k as f64))
                .unwrap();
        }
    };
    run(&mut moving, 1, 100);
    let saved = moving.state();
    let moves = moving.moves();
    run(&mut moving, 100, 3000);
    assert!(moving.moves() > moves, "the run must cross a move");
    let first = (moving.section(), moving.rail_displacement(100.0));
    moving.restore(&saved).unwrap();
    run(&mut moving, 100, 3000);
    assert_eq!((moving.section(), moving.rail_displacement(100.0)), first);
    // A window shorter than window.length's 20 slab periods, or past the
    // line's end (40 periods from its start), is refused and changes
    // nothing.
    let now = moving.state();
    for periods in [19, 41] {
        let bad = track_subgrade::line::LineState {
            window_start: 0,
            window_periods: periods,
            ..saved.clone()
        };
        assert!(
            matches!(moving.restore(&bad), Err(ModelError::InvalidState(_))),
            "{periods} periods"
        );
        assert_eq!(moving.state(), now);
    }
}

#[test]
fn wheels_beyond_the_line_or_the_windows_reach_are_errors_that_change_nothing() {
    let p = line(201.6);
    let mut moving = LineTrack::new(TrackParams {
        window: settings(),
        ..p.clone()
    })
    .unwrap();
    moving.equilibrate(&wheels_at(60.0)).unwrap();
    moving.step(p.dt, &wheels_at(60.01)).unwrap();
    let before = moving.state();
    let mut off_line = wheels_at(60.02);
    off_line[0].x = 201.7;
    match moving.step(p.dt, &off_line) {
        Err(ModelError::InvalidInput { value, valid, .. }) => {
            assert_eq!(value, 201.7);
            assert_eq!(valid, InputValid::OnTrackWhileLoaded { length: 201.6 });
        }
        other => panic!("{other:?}"),
    }
    let mut spread = wheels_at(60.02);
    spread[0].x = spread[3].x + 140.0;
    match moving.step(p.dt, &spread) {
        Err(ModelError::InvalidInput {
            valid: InputValid::WithinWindow { .. },
            ..
        }) => {}
        other => panic!("{other:?}"),
    }
    assert_eq!(moving.state(), before);
}

#[test]
fn unusable_lines_and_window_settings_are_refused() {
    let too_long = LineTrack::new(TrackParams {
        window: settings(),
        ..line(2.0e6)
    });
    assert!(
        matches!(&too_long, Err(ModelError::InvalidParameter { value, .. }) if *value == 2.0e6),
        "{:?}",
        too_long.err()
    );
    let rough = TrackParams {
        irregularity_enabled: true,
        ..line(10_080.0)
    };
    // A rough line longer than the direct sum's reach has its profile too.
    let rough = LineTrack::new(TrackParams {
        window: settings(),
        ..rough
    })
    .expect("a rough 10 km line");
    let eta = rough.irregularity(9_000.0);
    assert!(eta != 0.0 && eta.abs() < 0.01, "{eta}");
    for bad in [
        WindowSettings {
            length: 5.0,
            ..settings()
        },
        WindowSettings {
            rear_margin: -1.0,
            ..settings()
        },
        WindowSettings {
            front_margin: f64::NAN,
            ..settings()
        },
        WindowSettings {
            section_margin: f64::INFINITY,
            ..settings()
        },
    ] {
        let refused = LineTrack::new(TrackParams {
            window: bad,
            ..line(201.6)
        });
        let named = |p: &track_subgrade::error::Param| {
            use track_subgrade::params::TrackParam::*;
            matches!(
                p,
                track_subgrade::error::Param::Track(
                    WindowLength | WindowRearMargin | WindowFrontMargin | WindowSectionMargin
                )
            )
        };
        assert!(
            matches!(&refused, Err(ModelError::InvalidParameter { param, .. }) if named(param)),
            "{:?}",
            refused.err()
        );
    }
}

/// The contact on a window sees the line's irregularity, as the fixed
/// track's contact sees its own: the wheels held 1 mm into the rail top
/// (displacement plus irregularity) of the fixed track give the same
/// static contact forces on a window of the same line, within the
/// window's 1 % for displacements (the forces are a stiffness times a
/// displacement). Without the irregularity the compression would change
/// by the profile's value under each wheel, millimetres against 1 mm.
#[test]
fn the_contact_on_a_window_sees_the_lines_irregularity() {
    use track_subgrade::model::ContactWheel;
    let p = TrackParams {
        irregularity_enabled: true,
        ..line(201.6)
    };
    // The Hertz coefficient G of a 0.43 m wheel, m/N^(2/3).
    let hertz = 4.57e-8 * 0.43f64.powf(-0.149);
    let mut fixed = TrackModel::new(p.clone()).unwrap();
    let mut moving = LineTrack::new(TrackParams {
        window_enabled: true,
        window: settings(),
        ..p.clone()
    })
    .unwrap();
    let x = wheels_at(MONITOR).map(|w| w.x);
    let profile = x.map(|x| fixed.irregularity(x));
    assert!(
        profile.iter().any(|eta| eta.abs() > 1e-4),
        "the profile under the wheels is too small to tell: {profile:?} m"
    );
    let wheels = x.map(|x| ContactWheel {
        x,
        wheel_z: fixed.irregularity(x) + 1e-3,
    });
    let (mut on_fixed, mut on_window) = ([0.0; 4], [0.0; 4]);
    fixed
        .equilibrate_with_contact(&wheels, hertz, &mut on_fixed)
        .unwrap();
    moving
        .equilibrate_with_contact(&wheels, hertz, &mut on_window)
        .unwrap();
    for (f, w) in on_fixed.iter().zip(&on_window) {
        println!("fixed {f:.1} N, window {w:.1} N");
        assert!(
            (w - f).abs() <= 0.01 * f.abs(),
            "window {w} N against {f} N"
        );
    }
}

/// A contact step that fails (a wheel pressed 0.5 m into the rail, which
/// would move it beyond the displacement limit) and is undone leaves the
/// line exactly as it was, at every step of a run that crosses moves of
/// the window, so at least one failed step had moved it first; the run
/// then ends bit for bit where a run without the failed steps does.
#[test]
fn a_failed_contact_step_is_undone_even_where_it_moved_the_window() {
    use track_subgrade::model::ContactWheel;
    let p = line(201.6);
    // The Hertz coefficient G of a 0.43 m wheel, m/N^(2/3).
    let hertz = 4.57e-8 * 0.43f64.powf(-0.149);
    // About the rail's static deflection plus the Hertz compression.
    let height = 0.9e-3;
    let wheels = |k: usize| {
        wheels_at(55.0 + SPEED * p.dt * k as f64).map(|w| ContactWheel {
            x: w.x,
            wheel_z: height,
        })
    };
    let started = || {
        let mut line = LineTrack::new(TrackParams {
            window: following_the_wheels(),
            ..p.clone()
        })
        .unwrap();
        let mut forces = [0.0; 4];
        line.equilibrate_with_contact(&wheels(0), hertz, &mut forces)
            .unwrap();
        (line, forces)
    };
    let (mut failing, mut failing_forces) = started();
    let (mut reference, mut reference_forces) = started();
    let mut undone_moves = 0;
    for k in 1..3000 {
        let (before, forces, moves) = (failing.state(), failing_forces, failing.moves());
        let mut pressed = wheels(k);
        pressed[0].wheel_z = 0.5;
        let failed = failing.step_with_contact(p.dt, &pressed, hertz, &mut failing_forces);
        assert!(
            matches!(failed, Err(ModelError::Diverged { .. })),
            "step {k}: {failed:?}"
        );
        undone_moves += usize::from(failing.moves() > moves);
        failing.undo_failed_step().unwrap();
        assert_eq!(failing.state(), before, "step {k}");
        failing_forces = forces;
        for (line, forces) in [
            (&mut failing, &mut failing_forces),
            (&mut reference, &mut reference_forces),
        ] {
            line.step_with_contact(p.dt, &wheels(k), hertz, forces)
                .unwrap();
        }
    }
    assert!(undone_moves > 0, "no failed step moved the window");
    assert_eq!(failing.state(), reference.state());
    assert_eq!(failing_forces, reference_forces);
}

/// A mud-pumping zone the window would have to hold whole is refused when
/// no window the model builds (at most 5000 m, the longest fixed track)
/// can hold it with a loaded wheel's margins beside it: when the line is
/// built, naming the zone's length and the longest that fits, not when
/// the wheels reach it. A zone that fits is accepted, and a train that
/// would need a longer window beside it is refused at its step, with the
/// window it would need, leaving the state as it was.
#[test]
fn zones_no_window_can_hold_are_refused_when_the_line_is_built() {
    let on_line = |length: f64| TrackParams {
        track_length: 20_000.0,
        monitor_x: 1_000.0,
        mud_pumping: MudPumping {
            start: 10_000.0,
            length,
            residual: 0.5,
            ..TrackParams::default().mud_pumping
        },
        window: settings(),
        ..TrackParams::default()
    };
    let longest = match LineTrack::new(on_line(6_000.0)) {
        Err(e @ ModelError::InvalidParameter { .. }) => {
            let text = e.to_string();
            assert!(text.contains("MudPumpingLength = 6e3"), "{text}");
            let bound = text.split("[0, ").nth(1).expect("a range");
            bound[..bound.find(']').expect("its end")]
                .parse::<f64>()
                .expect("a number")
        }
        other => panic!("{:?}", other.err()),
    };
    // The zone, the margins (60 m) and up to two slab periods of rounding.
    let room = 5_000.0 - 60.0;
    assert!(longest <= room && longest >= room - 2.0 * 5.0, "{longest}");
    assert!(LineTrack::new(on_line(longest + 0.5)).is_err());
    let mut fits = LineTrack::new(on_line(longest - 10.0)).expect("a zone that fits");

    let listed = TrackParams {
        features: track_subgrade::line_file::parse(
            "line-file 1\nmud_pumping start=12000 length=6000 residual=0.5\n",
            "long.line",
        )
        .unwrap(),
        ..on_line(6.3)
    };
    match LineTrack::new(listed) {
        Err(e @ ModelError::InvalidFeature { .. }) => {
            let text = e.to_string();
            assert!(
                text.contains("long.line") && text.contains("length"),
                "{text}"
            );
        }
        other => panic!("{:?}", other.err()),
    }

    let before = fits.state();
    let train = [
        WheelLoad {
            x: 9_700.0,
            force: 68.7e3,
        },
        WheelLoad {
            x: 9_990.0,
            force: 68.7e3,
        },
    ];
    match fits.step(1e-4, &train) {
        Err(ModelError::InvalidInput {
            value,
            valid: InputValid::WindowAtMost { start, end, max },
            ..
        }) => {
            assert_eq!((value, max), (9_990.0, 5_000.0));
            assert!(
                start <= 9_700.0 - 30.0 && end > start + max,
                "[{start}, {end}]"
            );
        }
        other => panic!("{other:?}"),
    }
    assert_eq!(fits.state(), before);
}
