//! The calls that describe the FMU and its status: fmi2GetTypesPlatform,
//! fmi2GetVersion, and the fmi2Get*Status queries this FMU cannot answer (it never
//! returns fmi2Pending), which are discarded with a line naming the status kind.

mod common;

use common::*;
use fmi2_export::abi;
use fmi2_export::ffi::*;
use std::ffi::CStr;

type C = Counter;

#[test]
fn the_platform_and_version_strings_are_the_standards() {
    let (platform, version) = (abi::get_types_platform(), abi::get_version());
    assert!(!platform.is_null() && !version.is_null());
    let (platform, version) = unsafe { (CStr::from_ptr(platform), CStr::from_ptr(version)) };
    assert_eq!(platform.to_str(), Ok("default"));
    assert_eq!(version.to_str(), Ok("2.0"));
}

#[test]
fn status_queries_without_an_answer_are_discarded_naming_the_kind() {
    let log = Log::default();
    let f = callbacks(&log);
    let c = ready(&f);
    let kinds = [
        (fmi2DoStepStatus, "fmi2DoStepStatus"),
        (fmi2PendingStatus, "fmi2PendingStatus"),
        (fmi2LastSuccessfulTime, "fmi2LastSuccessfulTime"),
        (fmi2Terminated, "fmi2Terminated"),
        (17, "status kind 17"),
    ];
    unsafe {
        for (kind, name) in kinds {
            log.clear();
            let mut status = fmi2Status::fmi2OK;
            assert_eq!(abi::get_status::<C>(c, kind, &mut status), fmi2Status::fmi2Discard);
            let mut integer = 0;
            assert_eq!(abi::get_integer_status::<C>(c, kind, &mut integer), fmi2Status::fmi2Discard);
            let messages: Vec<String> = log.lines().into_iter().map(|line| line.3).collect();
            assert_eq!(
                messages,
                [
                    format!("fmi2GetStatus: {name} is not available through fmi2GetStatus: this FMU never returns fmi2Pending"),
                    format!(
                        "fmi2GetIntegerStatus: {name} is not available through fmi2GetIntegerStatus: this FMU never returns fmi2Pending"
                    ),
                ],
            );
        }
        // The two it answers: the last successful time, and never terminated by itself.
        let (mut time, mut terminated) = (f64::NAN, fmi2True);
        ok(abi::get_real_status::<C>(c, fmi2LastSuccessfulTime, &mut time));
        ok(abi::get_boolean_status::<C>(c, fmi2Terminated, &mut terminated));
        assert_eq!((time, terminated), (0.0, fmi2False));
        abi::free_instance::<C>(c);
    }
}
