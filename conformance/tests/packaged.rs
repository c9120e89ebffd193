//! The packaged FMUs themselves: every FMU crate of the workspace has its
//! target/fmu/<modelIdentifier>.fmu and target/fmu/fmi3/<modelIdentifier>.fmu, fresh,
//! loading, with that identifier. Under CI a
//! missing or stale one fails (inside `Packaged::fresh`) and `fresh` may not return
//! without an FMU; elsewhere a missing or stale one is a skip, as in the other tests.

use fmu_conformance::fmu_file::{model_identifiers, under_ci, LoadedFmu, LoadedFmu3, Packaged};

#[test]
fn every_fmu_crate_has_its_fresh_fmu() {
    let identifiers = model_identifiers();
    assert!(identifiers.len() >= 4, "{identifiers:?}");
    for identifier in identifiers {
        match LoadedFmu::fresh(&identifier) {
            Some(fmu) => {
                assert_eq!(fmu.description.model_identifier, identifier);
                let again = LoadedFmu::packaged(&identifier).expect("found fresh, so packaged").expect("it loads");
                assert_eq!(again.archive, fmu.archive);
            }
            None => assert!(!under_ci(), "{identifier}: no FMU, and no failure, under CI"),
        }
        match LoadedFmu3::fresh(&identifier) {
            Some(fmu) => {
                assert_eq!(fmu.description.model_identifier, identifier);
                assert_eq!(fmu.api.version(), "3.0");
                assert!(fmu.archive.ends_with(format!("fmi3/{identifier}.fmu")), "{}", fmu.archive.display());
                let again = LoadedFmu3::packaged(&identifier).expect("found fresh, so packaged").expect("it loads");
                assert_eq!(again.archive, fmu.archive);
            }
            None => assert!(!under_ci(), "{identifier}: no FMI 3.0 FMU, and no failure, under CI"),
        }
    }
}

/// `under_ci` is what the tests' CI rule reads: true where `CI` is set to something.
#[test]
fn under_ci_reads_the_ci_variable() {
    assert_eq!(under_ci(), std::env::var_os("CI").is_some_and(|v| !v.is_empty()));
}
