//! FMU states as the C API hands them out, knowing nothing of what they hold: the
//! registry of opaque handles, and the frame of a serialized state (self-describing
//! bytes without pointers, carrying a format version and the GUID, protected by a
//! checksum). The checksum only catches corruption: anyone can edit a state and
//! recompute it, so the instance accepts a deserialized state only when its content
//! passes every rule the normal path keeps (`instance::fmu_state`).

use crate::call::{CallError, CallResult};
use std::collections::HashMap;
use std::ffi::c_void;

/// First bytes of every serialized state of this layer.
const MAGIC: &[u8; 8] = b"RSFMI2ST";
/// Bump when the layout of `Snapshot` or of any model's serialized fields changes.
pub const FORMAT_VERSION: u32 = 1;
/// The FMU states an instance has handed out, by handle. An `fmi2FMUstate` is an
/// opaque handle, never dereferenced: a number that this instance never hands out
/// twice (a counter, mixed with the instance's own address so that two instances
/// practically never share one). A handle is valid exactly when it is a key here, so a
/// freed one, or one of another instance or FMU, is refused without being read, and
/// fmi2FreeInstance frees what the importer did not.
pub struct Registry<B> {
    pub(crate) live: HashMap<u64, Box<B>>,
    handed_out: u64,
}

impl<B> Default for Registry<B> {
    fn default() -> Self {
        Registry { live: HashMap::new(), handed_out: 0 }
    }
}

impl<B> Registry<B> {
    /// A new handle for `snapshot`.
    pub(crate) fn insert(&mut self, snapshot: Box<B>) -> *mut c_void {
        // The registry does not move once its instance is boxed behind the component.
        let salt = (self as *const Self as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15);
        let handle = loop {
            self.handed_out += 1;
            let handle = salt ^ self.handed_out;
            if handle != 0 {
                break handle;
            }
        };
        self.live.insert(handle, snapshot);
        handle as usize as *mut c_void
    }

    /// The FMU state behind a handle of this registry.
    pub(crate) fn get(&mut self, pointer: *mut c_void) -> CallResult<&mut B> {
        if pointer.is_null() {
            return Err(CallError::Refused("FMUstate is NULL".into()));
        }
        self.live.get_mut(&(pointer as usize as u64)).map(|b| &mut **b).ok_or_else(|| {
            CallError::Refused(
                "FMUstate is not a live FMU state of this instance (it belongs to another FMU or instance, or was freed)"
                    .into(),
            )
        })
    }

    /// How many FMU states are outstanding.
    pub fn len(&self) -> usize {
        self.live.len()
    }
}

fn fnv1a64(bytes: &[u8]) -> u64 {
    fmi2_description::fnv1a(bytes, fmi2_description::FNV_OFFSET_BASIS)
}

/// The payload framed: magic, format version, GUID, length, payload, checksum.
pub(crate) fn frame(guid: &str, payload: &[u8]) -> Vec<u8> {
    let guid = guid.as_bytes();
    let mut bytes = Vec::with_capacity(payload.len() + guid.len() + 32);
    bytes.extend_from_slice(MAGIC);
    bytes.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    bytes.extend_from_slice(&(guid.len() as u32).to_le_bytes());
    bytes.extend_from_slice(guid);
    bytes.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    bytes.extend_from_slice(payload);
    let checksum = fnv1a64(&bytes);
    bytes.extend_from_slice(&checksum.to_le_bytes());
    bytes
}


/// The payload of `bytes`, refused (with the reason) unless they are an intact state of
/// the FMU `model_identifier` with GUID `guid` in this format version.
pub(crate) fn unframe<'a>(bytes: &'a [u8], guid: &str, model_identifier: &str) -> Result<&'a [u8], String> {
    let truncated = || "truncated".to_string();
    let mut reader = Reader { bytes, at: 0 };
    if reader.take(8).ok_or_else(truncated)? != MAGIC {
        return Err("not an FMU state of this exporter".into());
    }
    let version = reader.u32().ok_or_else(truncated)?;
    if version != FORMAT_VERSION {
        return Err(format!("format version {version}, this FMU reads version {FORMAT_VERSION}"));
    }
    let guid_length = reader.u32().ok_or_else(truncated)? as usize;
    let found = reader.take(guid_length).ok_or_else(truncated)?;
    if found != guid.as_bytes() {
        return Err(format!(
            "it belongs to the FMU with GUID {}, not to {model_identifier} {guid}",
            String::from_utf8_lossy(found)
        ));
    }
    let payload_length = reader.u64().ok_or_else(truncated)? as usize;
    let payload = reader.take(payload_length).ok_or_else(truncated)?;
    let checked_length = reader.at;
    let checksum = reader.u64().ok_or_else(truncated)?;
    if reader.at != bytes.len() {
        return Err("trailing bytes after the state".into());
    }
    if fnv1a64(&bytes[..checked_length]) != checksum {
        return Err("checksum mismatch (corrupted)".into());
    }
    Ok(payload)
}

/// The JSON payload of a serialized state, if its frame is whole (the checksum is not
/// checked). For hosts and tests that examine a state, or edit one as a hostile host
/// would: the checksum guards against corruption, not against editing.
pub fn serialized_payload(bytes: &[u8]) -> Option<&[u8]> {
    let mut reader = Reader { bytes, at: 12 };
    let guid_length = reader.u32()? as usize;
    reader.take(guid_length)?;
    let payload_length = reader.u64()? as usize;
    reader.take(payload_length)
}

/// `bytes` with `payload` in place of its own and sealed again with a valid checksum
/// (see [`serialized_payload`]); `None` if the frame is not whole.
pub fn with_serialized_payload(bytes: &[u8], payload: &[u8]) -> Option<Vec<u8>> {
    let old = serialized_payload(bytes)?;
    let at = old.as_ptr() as usize - bytes.as_ptr() as usize;
    let mut sealed = bytes[..at - 8].to_vec();
    sealed.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    sealed.extend_from_slice(payload);
    let checksum = fnv1a64(&sealed);
    sealed.extend_from_slice(&checksum.to_le_bytes());
    Some(sealed)
}

struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Option<&'a [u8]> {
        let end = self.at.checked_add(n)?;
        let slice = self.bytes.get(self.at..end)?;
        self.at = end;
        Some(slice)
    }

    fn u32(&mut self) -> Option<u32> {
        Some(u32::from_le_bytes(self.take(4)?.try_into().ok()?))
    }

    fn u64(&mut self) -> Option<u64> {
        Some(u64::from_le_bytes(self.take(8)?.try_into().ok()?))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A registry never hands out a handle twice, nor 0 (NULL): 2^20 handles, each a
    /// key of its own. (The handles mix the counter into the registry's address; a
    /// mixing that could repeat, such as `salt | counter`, repeats here unless bits
    /// 3..20 of the salt are all 0, one chance in 2^17.)
    #[test]
    fn handles_are_never_repeated_nor_null() {
        let mut registry = Registry::<()>::default();
        let count = 1 << 20;
        for _ in 0..count {
            assert!(!registry.insert(Box::new(())).is_null());
        }
        assert_eq!(registry.len(), count);
    }
}
