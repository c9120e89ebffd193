//! fmi2GetFMUstate, SetFMUstate, FreeFMUstate and the three serialization functions.
//! An `fmi2FMUstate` is an address the instance keeps in its registry of FMU states,
//! so these functions never read through a pointer the importer hands in.

use super::{slice, slice_mut, with_instance};
use crate::ffi::*;
use crate::instance::CallError;
use crate::model::Model;

fn null(what: &str) -> CallError {
    CallError::Refused(format!("{what} is NULL"))
}

/// # Safety
/// As the standard describes the arguments.
pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, fmu_state: *mut fmi2FMUstate) -> fmi2Status {
    with_instance::<M>(c, "fmi2GetFMUstate", |instance| {
        if fmu_state.is_null() {
            return Err(null("the FMUstate pointer"));
        }
        *fmu_state = instance.get_fmu_state(*fmu_state)?;
        Ok(())
    })
}

/// # Safety
/// As the standard describes the arguments.
pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, fmu_state: fmi2FMUstate) -> fmi2Status {
    with_instance::<M>(c, "fmi2SetFMUstate", |instance| instance.set_fmu_state(fmu_state))
}

/// # Safety
/// As the standard describes the arguments.
pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, fmu_state: *mut fmi2FMUstate) -> fmi2Status {
    with_instance::<M>(c, "fmi2FreeFMUstate", |instance| {
        if fmu_state.is_null() {
            return Err(null("the FMUstate pointer"));
        }
        if (*fmu_state).is_null() {
            return Ok(());
        }
        instance.free_fmu_state(*fmu_state)?;
        *fmu_state = std::ptr::null_mut();
        Ok(())
    })
}

/// # Safety
/// As the standard describes the arguments.
pub unsafe fn serialized_fmu_state_size<M: Model>(c: fmi2Component, fmu_state: fmi2FMUstate, size: *mut usize) -> fmi2Status {
    with_instance::<M>(c, "fmi2SerializedFMUstateSize", |instance| {
        if size.is_null() {
            return Err(null("size"));
        }
        *size = instance.serialize_fmu_state(fmu_state)?.len();
        Ok(())
    })
}

/// # Safety
/// As the standard describes the arguments.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    fmu_state: fmi2FMUstate,
    serialized_state: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2SerializeFMUstate", |instance| {
        let bytes = instance.serialize_fmu_state(fmu_state)?;
        if size != bytes.len() {
            return Err(CallError::Refused(format!(
                "size is {size} bytes but the state takes {} (ask fmi2SerializedFMUstateSize)",
                bytes.len()
            )));
        }
        let out = slice_mut(serialized_state as *mut u8, size, "serializedState")?;
        out.copy_from_slice(&bytes);
        Ok(())
    })
}

/// # Safety
/// As the standard describes the arguments.
pub unsafe fn de_serialize_fmu_state<M: Model>(
    c: fmi2Component,
    serialized_state: *const fmi2Byte,
    size: usize,
    fmu_state: *mut fmi2FMUstate,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2DeSerializeFMUstate", |instance| {
        if fmu_state.is_null() {
            return Err(null("the FMUstate pointer"));
        }
        let bytes = slice(serialized_state as *const u8, size, "serializedState")?;
        *fmu_state = instance.deserialize_fmu_state(bytes)?;
        Ok(())
    })
}
