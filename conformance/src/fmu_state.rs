//! Serialized FMU states as a hostile host edits them: the JSON payload changed and the
//! checksum recomputed (it guards against corruption, not against editing).

use fmi2_export::snapshot::{serialized_payload, with_serialized_payload};

/// The JSON payload of a serialized state.
pub fn payload(bytes: &[u8]) -> serde_json::Value {
    serde_json::from_slice(serialized_payload(bytes).expect("a whole frame")).expect("a JSON payload")
}

/// A serialized state with `payload` in place of its own, sealed with a valid checksum.
pub fn with_payload(bytes: &[u8], payload: &serde_json::Value) -> Vec<u8> {
    with_serialized_payload(bytes, &serde_json::to_vec(payload).unwrap()).expect("a whole frame")
}

/// `bytes` with its payload changed by `edit` and re-sealed.
pub fn edited(bytes: &[u8], edit: impl FnOnce(&mut serde_json::Value)) -> Vec<u8> {
    let mut json = payload(bytes);
    edit(&mut json);
    with_payload(bytes, &json)
}
