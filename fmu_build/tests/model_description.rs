//! The committed modelDescription/modelDescription.xml must be what the
//! variable table generates now: a changed variable without a regenerated
//! file (`cargo run --release -p fmu_build`) fails here.

use std::path::Path;

use fmu_build::model_description::Fmi;

#[test]
fn committed_model_description_is_current() {
    let fresh = fmu_build::model_description::generate(4, Fmi::V2).expect("generation");
    let path =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../modelDescription/modelDescription.xml");
    let committed = std::fs::read_to_string(&path).expect("modelDescription/modelDescription.xml");
    assert!(
        committed == fresh,
        "{} is stale: regenerate it with `cargo run --release -p fmu_build`",
        path.display()
    );
}

#[test]
fn every_wheel_count_describes_its_own_variables() {
    for wheels in track_fmu::SUPPORTED_WHEELS {
        let xml = fmu_build::model_description::generate(wheels, Fmi::V2).expect("generation");
        assert!(xml.contains(&format!("name=\"wheel[{wheels}].eta\"")));
        assert!(!xml.contains(&format!("name=\"wheel[{}].x\"", wheels + 1)));
        let compliance = xml.contains("name=\"wheel[1].compliance[1]\"");
        assert_eq!(
            compliance,
            wheels <= track_fmu::COMPLIANCE_OUTPUT_WHEELS,
            "{wheels} wheels"
        );
        let html = fmu_build::documentation::generate(wheels);
        assert!(html.contains(&format!("wheel[{wheels}].F")));
    }
}

#[test]
fn committed_contact_model_description_is_current() {
    let fresh = fmu_build::model_description::generate_contact(4, Fmi::V2).expect("generation");
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../modelDescription/TrackSubgradeContact/modelDescription.xml");
    let committed = std::fs::read_to_string(&path)
        .expect("modelDescription/TrackSubgradeContact/modelDescription.xml");
    assert!(
        committed == fresh,
        "{} is stale: regenerate it with `cargo run --release -p fmu_build`",
        path.display()
    );
}

#[test]
fn committed_vehicle_model_description_is_current() {
    let fresh = fmu_build::model_description::generate_vehicle(1, Fmi::V2).expect("generation");
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../modelDescription/VehicleCRH2C/modelDescription.xml");
    let committed =
        std::fs::read_to_string(&path).expect("modelDescription/VehicleCRH2C/modelDescription.xml");
    assert!(
        committed == fresh,
        "{} is stale: regenerate it with `cargo run --release -p fmu_build`",
        path.display()
    );
}

#[test]
fn vehicle_documentation_lists_every_variable() {
    let html = fmu_build::vehicle_documentation::generate();
    for v in vehicle_fmu::variables::table().variables {
        assert!(
            html.contains(&format!("<code>{}</code>", v.name)),
            "{}",
            v.name
        );
    }
    assert!(html.contains("assumed"));
    assert_ne!(
        vehicle_fmu::variables::table().guid(),
        track_fmu::variables::table(4).guid()
    );
}

#[test]
fn committed_force_in_vehicle_model_description_is_current() {
    let fresh =
        fmu_build::model_description::generate_force_in_vehicle(1, Fmi::V2).expect("generation");
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../modelDescription/VehicleCRH2CForceIn/modelDescription.xml");
    let committed = std::fs::read_to_string(&path)
        .expect("modelDescription/VehicleCRH2CForceIn/modelDescription.xml");
    assert!(
        committed == fresh,
        "{} is stale: regenerate it with `cargo run --release -p fmu_build`",
        path.display()
    );
}

#[test]
fn committed_fmi3_model_descriptions_are_current() {
    use fmu_build::model_description as md;
    let fmus = [
        ("TrackSubgrade", md::generate(4, Fmi::V3)),
        ("TrackSubgradeContact", md::generate_contact(4, Fmi::V3)),
        ("VehicleCRH2C", md::generate_vehicle(1, Fmi::V3)),
        (
            "VehicleCRH2CForceIn",
            md::generate_force_in_vehicle(1, Fmi::V3),
        ),
    ];
    for (id, fresh) in fmus {
        let fresh = fresh.expect("generation");
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!(
            "../modelDescription/fmi3/{id}/modelDescription.xml"
        ));
        let committed = std::fs::read_to_string(&path).expect("committed FMI 3.0 description");
        assert!(
            committed == fresh,
            "{} is stale: regenerate it with `cargo run --release -p fmu_build`",
            path.display()
        );
    }
}
