//! FMU state: fmi2GetFMUstate/SetFMUstate take a snapshot of the whole instance (model,
//! FMI state, experiment, time); the serialized form is self-describing bytes without
//! pointers, carrying a format version and the GUID, and protected by a checksum.
//! The checksum only catches corruption: anyone can edit a state and recompute it, so
//! a deserialized state is accepted only when its content passes every rule the
//! normal path keeps (see `check_content`).

use crate::instance::{check_experiment, time_tolerance, CallError, CallResult, Experiment, Instance};
use crate::machine::{Call, State};
use crate::model::{Model, Restored};
use crate::values::{check_value, get_one, Value};
use fmi2_description::{BaseType, Causality};
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::ffi::c_void;

/// First bytes of every serialized state of this layer.
const MAGIC: &[u8; 8] = b"RSFMI2ST";
/// Bump when the layout of `Snapshot` or of any model's serialized fields changes.
pub const FORMAT_VERSION: u32 = 1;
/// One FMU state: a copy of everything the instance is.
pub struct Snapshot<M: Model> {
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

/// The FMU states an instance has handed out, by handle. An `fmi2FMUstate` is an
/// opaque handle, never dereferenced: a number that this instance never hands out
/// twice (a counter, mixed with the instance's own address so that two instances
/// practically never share one). A handle is valid exactly when it is a key here, so a
/// freed one, or one of another instance or FMU, is refused without being read, and
/// fmi2FreeInstance frees what the importer did not.
pub struct Registry<M: Model> {
    live: HashMap<u64, Box<Snapshot<M>>>,
    handed_out: u64,
}

impl<M: Model> Default for Registry<M> {
    fn default() -> Self {
        Registry { live: HashMap::new(), handed_out: 0 }
    }
}

impl<M: Model> Registry<M> {
    fn insert(&mut self, snapshot: Box<Snapshot<M>>) -> *mut c_void {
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

    fn get(&mut self, pointer: *mut c_void) -> CallResult<&mut Snapshot<M>> {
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

    pub fn is_empty(&self) -> bool {
        self.live.is_empty()
    }
}

fn fnv1a64(bytes: &[u8]) -> u64 {
    fmi2_description::fnv1a(bytes, fmi2_description::FNV_OFFSET_BASIS)
}

impl<M: Model> Instance<M> {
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

    /// fmi2GetFMUstate: a new FMU state, or over `existing` (one of this instance's).
    pub fn get_fmu_state(&mut self, existing: *mut c_void) -> CallResult<*mut c_void> {
        self.require(Call::FmuState)?;
        let body = self.body();
        if existing.is_null() {
            Ok(self.snapshots.insert(Box::new(Snapshot { body })))
        } else {
            self.snapshots.get(existing)?.body = body;
            Ok(existing)
        }
    }

    pub fn set_fmu_state(&mut self, pointer: *mut c_void) -> CallResult {
        self.require(Call::FmuState)?;
        let body = self.snapshots.get(pointer)?.body.clone();
        self.restore(body);
        Ok(())
    }

    /// fmi2FreeFMUstate of one of this instance's FMU states.
    pub fn free_fmu_state(&mut self, pointer: *mut c_void) -> CallResult {
        self.require(Call::FmuState)?;
        self.snapshots.get(pointer)?;
        self.snapshots.live.remove(&(pointer as usize as u64));
        Ok(())
    }

    /// The serialized form of one of this instance's FMU states.
    pub fn serialize_fmu_state(&mut self, pointer: *mut c_void) -> CallResult<Vec<u8>> {
        self.require(Call::FmuState)?;
        let body = &self.snapshots.get(pointer)?.body;
        let payload = serde_json::to_vec(body)
            .map_err(|e| CallError::Failed(format!("cannot serialize the FMU state: {e}")))?;
        Ok(self.frame(&payload))
    }

    /// fmi2DeSerializeFMUstate: a new FMU state of this instance from bytes.
    pub fn deserialize_fmu_state(&mut self, bytes: &[u8]) -> CallResult<*mut c_void> {
        let snapshot = self.deserialize_snapshot(bytes)?;
        Ok(self.snapshots.insert(snapshot))
    }

    /// The payload framed: magic, format version, GUID, length, payload, checksum.
    fn frame(&self, payload: &[u8]) -> Vec<u8> {
        let guid = self.description.guid.as_bytes();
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

    /// fmi2DeSerializeFMUstate: a new snapshot from bytes, refused unless they are an
    /// intact state of this very FMU in this format version whose content keeps every rule.
    fn deserialize_snapshot(&self, bytes: &[u8]) -> CallResult<Box<Snapshot<M>>> {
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
        self.check_content(&body).map_err(|rule| refuse(&format!("its content breaks a rule: {rule}")))?;
        Ok(Box::new(Snapshot { body }))
    }

    /// The rules that the normal path keeps, run again on a deserialized state: a
    /// state of this layer's life cycle, the experiment of fmi2SetupExperiment, a time
    /// in it, every parameter and input within the bounds of the model description,
    /// every Real finite, and the model's own rules ([`Model::check_restored`]).
    fn check_content(&self, body: &SnapshotBody<M>) -> Result<(), String> {
        let restored = match body.state {
            State::Instantiated | State::InitializationMode => Restored::BeforeInitialization,
            State::StepComplete | State::Terminated => Restored::Initialized {
                start_time: body.experiment.start_time,
                time: body.time,
            },
            State::Error => Restored::InError,
            // Fatal is never recorded (no call is allowed in it); StepFailed is never
            // entered (no step ends in fmi2Discard).
            other => return Err(format!("the FMI state '{}' is not one an FMU state can hold", other.name())),
        };
        let Experiment { start_time, stop_time } = body.experiment;
        check_experiment(start_time, stop_time)?;
        let time = body.time;
        let in_experiment = match restored {
            Restored::BeforeInitialization => time == start_time,
            _ => time >= start_time && stop_time.is_none_or(|stop| time <= stop + time_tolerance(stop)),
        };
        if !in_experiment {
            return Err(format!(
                "time {time} is not a communication point of the experiment from {start_time} to {stop_time:?} in the {} state",
                body.state.name()
            ));
        }
        for variable in &self.description.variables {
            let known = matches!(variable.causality, Causality::Parameter | Causality::Input);
            let access = variable.access_type();
            if !known && access != BaseType::Real {
                continue;
            }
            let name = &variable.name;
            let value = get_one(&body.model, variable.value_reference, access)
                .ok_or_else(|| format!("'{name}' has no value"))?;
            match value {
                Value::Real(x) if !x.is_finite() => return Err(format!("'{name}' is not finite ({x})")),
                _ if known => check_value(variable, value).map_err(|rule| format!("'{name}' {rule}"))?,
                _ => {}
            }
        }
        // Content far outside every rule may make a model's own computation panic
        // (e.g. a matrix exponential of an overflowing matrix): that, too, refuses it.
        let check = std::panic::AssertUnwindSafe(|| body.model.check_restored(restored));
        std::panic::catch_unwind(check).unwrap_or_else(|payload| {
            Err(format!("the model cannot be rebuilt from it ({})", crate::abi::panic_message(payload.as_ref())))
        })
    }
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
