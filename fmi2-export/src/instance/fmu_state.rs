//! FMU state of an instance: fmi2GetFMUstate/SetFMUstate take a copy of the whole
//! instance (model, FMI state, experiment, time) into the registry of `snapshot`; a
//! serialized state is framed by `snapshot` and accepted back only when its content
//! passes every rule the normal path keeps (`check_content`).

use super::{check_experiment, time_tolerance, Experiment, Instance};
use crate::call::{CallError, CallResult};
use crate::machine::{Call, State};
use crate::model::{Model, Restored};
use crate::snapshot;
use crate::values::{check_value, get_one, Value};
use fmi2_description::{BaseType, Causality};
use serde::{Deserialize, Serialize};
use std::ffi::c_void;

/// One FMU state: a copy of everything the instance is.
#[derive(Clone, Serialize, Deserialize)]
#[serde(bound = "M: Model")]
pub(crate) struct SnapshotBody<M: Model> {
    model: M,
    state: State,
    experiment: Experiment,
    time: f64,
    drift: f64,
}

impl<M: Model> Instance<M> {
    fn body(&self) -> SnapshotBody<M> {
        SnapshotBody {
            model: self.model.clone(),
            state: self.state,
            experiment: self.experiment,
            time: self.time,
            drift: self.drift,
        }
    }

    fn restore(&mut self, body: SnapshotBody<M>) {
        self.model = body.model;
        self.state = body.state;
        self.experiment = body.experiment;
        self.time = body.time;
        self.drift = body.drift;
        self.initialized_view = None;
    }

    /// fmi2GetFMUstate: a new FMU state, or over `existing` (one of this instance's).
    pub fn get_fmu_state(&mut self, existing: *mut c_void) -> CallResult<*mut c_void> {
        self.require(Call::FmuState)?;
        let body = self.body();
        if existing.is_null() {
            Ok(self.snapshots.insert(Box::new(body)))
        } else {
            *self.snapshots.get(existing)? = body;
            Ok(existing)
        }
    }

    pub fn set_fmu_state(&mut self, pointer: *mut c_void) -> CallResult {
        self.require(Call::FmuState)?;
        let body = self.snapshots.get(pointer)?.clone();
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
        let body = &*self.snapshots.get(pointer)?;
        let payload = serde_json::to_vec(body)
            .map_err(|e| CallError::Failed(format!("cannot serialize the FMU state: {e}")))?;
        Ok(snapshot::frame(&self.description.guid, &payload))
    }

    /// fmi2DeSerializeFMUstate: a new FMU state of this instance from bytes.
    pub fn deserialize_fmu_state(&mut self, bytes: &[u8]) -> CallResult<*mut c_void> {
        let snapshot = self.deserialize_snapshot(bytes)?;
        Ok(self.snapshots.insert(snapshot))
    }

    /// fmi2DeSerializeFMUstate: a new snapshot from bytes, refused unless they are an
    /// intact state of this very FMU in this format version whose content keeps every rule.
    fn deserialize_snapshot(&self, bytes: &[u8]) -> CallResult<Box<SnapshotBody<M>>> {
        self.require(Call::FmuState)?;
        let refuse = |why: &str| CallError::Refused(format!("serialized FMU state refused: {why}"));
        let payload = snapshot::unframe(bytes, &self.description.guid, &self.description.model_identifier)
            .map_err(|why| refuse(&why))?;
        let body: SnapshotBody<M> = serde_json::from_slice(payload)
            .map_err(|e| refuse(&format!("unreadable content ({e})")))?;
        self.check_content(&body).map_err(|rule| refuse(&format!("its content breaks a rule: {rule}")))?;
        Ok(Box::new(body))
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
                drift: body.drift,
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
            _ => time >= start_time && stop_time.is_none_or(|stop| time <= stop + time_tolerance(stop, start_time)),
        };
        // (The drift is finite: JSON has no other numbers.)
        if restored == Restored::BeforeInitialization && body.drift != 0.0 {
            return Err(format!(
                "the drift {} s of the communication points must be 0 before initialization",
                body.drift
            ));
        }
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
            Err(format!("the model cannot be rebuilt from it ({})", crate::call::panic_message(payload.as_ref())))
        })
    }
}
