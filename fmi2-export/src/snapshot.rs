//! FMU state: fmi2GetFMUstate/SetFMUstate take a snapshot of the whole instance (model,
//! FMI state, experiment, time); the serialized form is self-describing bytes without
//! pointers, carrying a format version and the GUID, and protected by a checksum.

use crate::instance::{CallError, CallResult, Experiment, Instance};
use crate::machine::{Call, State};
use crate::model::Model;
use serde::{Deserialize, Serialize};

/// First bytes of every serialized state of this layer.
const MAGIC: &[u8; 8] = b"RSFMI2ST";
/// Bump when the layout of `Snapshot` or of any model's serialized fields changes.
pub const FORMAT_VERSION: u32 = 1;
/// Marks a live snapshot allocated by this layer.
const SNAPSHOT_TAG: u64 = 0x5348_4950_5354_4154;

/// The common first fields of every snapshot, whatever the model, so a pointer can be
/// checked before it is read as the snapshot of a particular model.
#[repr(C)]
pub struct SnapshotHeader {
    tag: u64,
    guid_hash: u64,
}

#[repr(C)]
pub struct Snapshot<M: Model> {
    header: SnapshotHeader,
    body: SnapshotBody<M>,
}

#[derive(Clone, Serialize, Deserialize)]
#[serde(bound = "M: Model")]
struct SnapshotBody<M: Model> {
    model: M,
    state: State,
    experiment: Experiment,
    time: f64,
}

fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    for b in bytes {
        hash ^= u64::from(*b);
        hash = hash.wrapping_mul(0x0000_0100_0000_01b3);
    }
    hash
}

impl<M: Model> Instance<M> {
    fn guid_hash(&self) -> u64 {
        crate::model_tag::<M>()
    }

    fn body(&self) -> SnapshotBody<M> {
        SnapshotBody {
            model: self.model.clone(),
            state: self.state,
            experiment: self.experiment,
            time: self.time,
        }
    }

    fn restore(&mut self, body: SnapshotBody<M>) {
        self.model = body.model;
        self.state = body.state;
        self.experiment = body.experiment;
        self.time = body.time;
        self.initialized_view = None;
    }

    /// fmi2GetFMUstate, into a new snapshot or over an existing one of this FMU.
    pub fn get_fmu_state(&self, existing: Option<&mut Snapshot<M>>) -> CallResult<Option<Box<Snapshot<M>>>> {
        self.require(Call::FmuState)?;
        let body = self.body();
        match existing {
            Some(snapshot) => {
                snapshot.body = body;
                Ok(None)
            }
            None => Ok(Some(Box::new(Snapshot {
                header: SnapshotHeader { tag: SNAPSHOT_TAG, guid_hash: self.guid_hash() },
                body,
            }))),
        }
    }

    pub fn set_fmu_state(&mut self, snapshot: &Snapshot<M>) -> CallResult {
        self.require(Call::FmuState)?;
        self.restore(snapshot.body.clone());
        Ok(())
    }

    /// Checks that a pointer handed in as an FMU state is a live snapshot of this FMU.
    ///
    /// # Safety
    /// `pointer` must be NULL or point to readable memory of at least the header's size.
    pub unsafe fn snapshot_from_pointer<'a>(&self, pointer: *mut std::ffi::c_void) -> CallResult<&'a mut Snapshot<M>> {
        if pointer.is_null() {
            return Err(CallError::Refused("FMUstate is NULL".into()));
        }
        let header = &*(pointer as *const SnapshotHeader);
        if header.tag != SNAPSHOT_TAG {
            return Err(CallError::Refused("FMUstate is not a live FMU state of this FMU (freed or foreign)".into()));
        }
        if header.guid_hash != self.guid_hash() {
            return Err(CallError::Refused(format!(
                "FMUstate belongs to another FMU, not to {}",
                self.description.model_identifier
            )));
        }
        Ok(&mut *(pointer as *mut Snapshot<M>))
    }

    /// The serialized form of a snapshot.
    pub fn serialize_snapshot(&self, snapshot: &Snapshot<M>) -> CallResult<Vec<u8>> {
        self.require(Call::FmuState)?;
        let payload = serde_json::to_vec(&snapshot.body)
            .map_err(|e| CallError::Failed(format!("cannot serialize the FMU state: {e}")))?;
        let guid = self.description.guid.as_bytes();
        let mut bytes = Vec::with_capacity(payload.len() + guid.len() + 32);
        bytes.extend_from_slice(MAGIC);
        bytes.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        bytes.extend_from_slice(&(guid.len() as u32).to_le_bytes());
        bytes.extend_from_slice(guid);
        bytes.extend_from_slice(&(payload.len() as u64).to_le_bytes());
        bytes.extend_from_slice(&payload);
        let checksum = fnv1a64(&bytes);
        bytes.extend_from_slice(&checksum.to_le_bytes());
        Ok(bytes)
    }

    /// fmi2DeSerializeFMUstate: a new snapshot from bytes, refused unless they are an
    /// intact state of this very FMU in this format version.
    pub fn deserialize_snapshot(&self, bytes: &[u8]) -> CallResult<Box<Snapshot<M>>> {
        self.require(Call::FmuState)?;
        let refuse = |why: &str| CallError::Refused(format!("serialized FMU state refused: {why}"));
        let mut reader = Reader { bytes, at: 0 };
        if reader.take(8).ok_or_else(|| refuse("truncated"))? != MAGIC {
            return Err(refuse("not an FMU state of this exporter"));
        }
        let version = reader.u32().ok_or_else(|| refuse("truncated"))?;
        if version != FORMAT_VERSION {
            return Err(refuse(&format!("format version {version}, this FMU reads version {FORMAT_VERSION}")));
        }
        let guid_length = reader.u32().ok_or_else(|| refuse("truncated"))? as usize;
        let guid = reader.take(guid_length).ok_or_else(|| refuse("truncated"))?;
        if guid != self.description.guid.as_bytes() {
            return Err(refuse(&format!(
                "it belongs to the FMU with GUID {}, not to {} {}",
                String::from_utf8_lossy(guid),
                self.description.model_identifier,
                self.description.guid
            )));
        }
        let payload_length = reader.u64().ok_or_else(|| refuse("truncated"))? as usize;
        let payload = reader.take(payload_length).ok_or_else(|| refuse("truncated"))?;
        let checked_length = reader.at;
        let checksum = reader.u64().ok_or_else(|| refuse("truncated"))?;
        if reader.at != bytes.len() {
            return Err(refuse("trailing bytes after the state"));
        }
        if fnv1a64(&bytes[..checked_length]) != checksum {
            return Err(refuse("checksum mismatch (corrupted)"));
        }
        let body: SnapshotBody<M> = serde_json::from_slice(payload)
            .map_err(|e| refuse(&format!("unreadable content ({e})")))?;
        Ok(Box::new(Snapshot {
            header: SnapshotHeader { tag: SNAPSHOT_TAG, guid_hash: self.guid_hash() },
            body,
        }))
    }
}

impl<M: Model> Drop for Snapshot<M> {
    fn drop(&mut self) {
        // A freed snapshot that is handed in again is recognised as not live (as far as
        // the allocator leaves the memory alone, which is all a C API can do).
        self.header.tag = 0;
    }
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
