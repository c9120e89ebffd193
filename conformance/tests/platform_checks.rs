//! The state-machine and bad-argument checks of `platform_checks` (the ones the win64
//! check runs under Wine) through both C APIs of every packaged FMU the workspace has,
//! found by the model identifiers its FMU crates declare: FMI 2.0 from
//! `target/fmu/<id>.fmu`, FMI 3.0 from `target/fmu/fmi3/<id>.fmu`.

use fmu_conformance::fmu_file::{model_identifiers, LoadedFmu, LoadedFmu3, Packaged};
use fmu_conformance::platform_checks::{check_fmu, check_fmu3};

#[test]
fn every_fmu_passes_the_state_machine_and_bad_argument_checks_through_fmi_2_and_fmi_3() {
    let identifiers = model_identifiers();
    assert!(identifiers.len() >= 5, "{identifiers:?}");
    for id in identifiers {
        let Some(fmu) = LoadedFmu::fresh(&id) else { continue };
        let passed2 = check_fmu(&fmu).unwrap_or_else(|e| panic!("{e}"));
        let Some(fmu3) = LoadedFmu3::fresh(&id) else { continue };
        let passed3 = check_fmu3(&fmu3).unwrap_or_else(|e| panic!("{e}"));
        println!("{id}: {passed2} checks passed through FMI 2.0, {passed3} through FMI 3.0");
        // The path is the same through both APIs: about as many checks each (FMI 2.0
        // has fmi2SetupExperiment's beside it), and far more than the path's OK calls.
        assert!(passed3 > 50 && passed2 > passed3, "{id}: {passed2} and {passed3}");
    }
}
