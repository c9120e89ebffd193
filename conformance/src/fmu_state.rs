//! Serialized FMU states as a hostile host edits them: the JSON payload changed and the
//! checksum recomputed (it guards against corruption, not against editing).

use crate::rng::Rng;
use fmi2_export::{serialized_payload, with_serialized_payload};

/// The JSON payload of a serialized state.
pub fn payload(bytes: &[u8]) -> serde_json::Value {
    serde_json::from_slice(serialized_payload(bytes).expect("a whole frame"))
        .expect("a JSON payload")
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

/// Every JSON pointer of `value` and of everything inside it.
pub fn pointers(value: &serde_json::Value, at: String, into: &mut Vec<String>) {
    match value {
        serde_json::Value::Object(fields) => {
            for (key, field) in fields {
                pointers(field, format!("{at}/{key}"), into);
            }
        }
        serde_json::Value::Array(items) => {
            for (i, item) in items.iter().enumerate() {
                pointers(item, format!("{at}/{i}"), into);
            }
        }
        _ => {}
    }
    into.push(at);
}

/// One edit of one field of a state's payload: a number's sign or exponent changed or
/// the number replaced, or a whole field (a number, a struct, a list) replaced by
/// another value or removed.
pub fn alter_a_field(rng: &mut Rng, json: &mut serde_json::Value) {
    use serde_json::{json, Value};
    let mut all = Vec::new();
    pointers(json, String::new(), &mut all);
    let numbers: Vec<&String> = all
        .iter()
        .filter(|p| json.pointer(p).is_some_and(Value::is_number))
        .collect();
    let pointer = if rng.chance(0.7) {
        (*rng.pick(&numbers)).clone()
    } else {
        rng.pick(&all).clone()
    };
    let target = json
        .pointer_mut(&pointer)
        .expect("a pointer of this payload");
    let number = target.as_f64();
    let integer = target
        .as_i64()
        .or_else(|| target.as_u64().map(|u| u as i64));
    *target = match (rng.below(7), number) {
        (0, _) if integer.is_some() => json!(integer.unwrap().saturating_neg()),
        (1, _) if integer.is_some() => json!(integer
            .unwrap()
            .saturating_mul(10i64.pow(rng.below(19) as u32))),
        (0, Some(x)) => json!(-x),
        (1, Some(x)) => json!(x * 10f64.powi(rng.below(61) as i32 - 30)),
        (2, Some(x)) => json!(x * 10f64.powi(*rng.pick(&[-300, -150, 150, 300]))),
        (3, _) => {
            let x = rng.nasty_real();
            if x.is_finite() {
                json!(x)
            } else {
                json!(-1e308)
            }
        }
        (4, _) => json!(*rng.pick(&[0.0, -1.0, 1.0, 1e30, -1e-30, 2f64.powi(64)])),
        (5, _) => rng
            .pick(&[
                json!(null),
                json!("Fatal"),
                json!([]),
                json!({}),
                json!([0, 0, 0, 0]),
                json!(true),
            ])
            .clone(),
        _ => {
            // Remove the field (or the item) altogether.
            if let Some((parent, key)) = pointer.rsplit_once('/') {
                match json.pointer_mut(parent) {
                    Some(Value::Object(fields)) => {
                        fields.remove(key);
                    }
                    Some(Value::Array(items)) => {
                        items.pop();
                    }
                    _ => {}
                }
            }
            return;
        }
    };
}

/// Every alteration `alter` knows, of one field.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Alteration {
    Negated,
    TimesTenToThe(i32),
    Zero,
    Null,
    AllZeroList,
    Removed,
}

pub const ALTERATIONS: [Alteration; 8] = [
    Alteration::Negated,
    Alteration::TimesTenToThe(-300),
    Alteration::TimesTenToThe(30),
    Alteration::TimesTenToThe(300),
    Alteration::Zero,
    Alteration::Null,
    Alteration::AllZeroList,
    Alteration::Removed,
];

/// `json` with the field at `pointer` altered; `None` when the alteration does not
/// apply to it (a number alteration of a non-number).
pub fn alter(
    json: &serde_json::Value,
    pointer: &str,
    alteration: Alteration,
) -> Option<serde_json::Value> {
    use serde_json::{json, Value};
    let mut altered = json.clone();
    if alteration == Alteration::Removed {
        let (parent, key) = pointer.rsplit_once('/')?;
        match altered.pointer_mut(parent)? {
            Value::Object(fields) => {
                fields.remove(key)?;
            }
            Value::Array(items) => {
                let i = key.parse::<usize>().ok()?;
                (i < items.len()).then(|| items.remove(i))?;
            }
            _ => return None,
        }
        return Some(altered);
    }
    let target = altered.pointer_mut(pointer)?;
    let integer = target.as_i64();
    let number = target.as_f64();
    *target = match (alteration, integer, number) {
        (Alteration::Negated, Some(i), _) => json!(i.saturating_neg()),
        (Alteration::Negated, None, Some(x)) => json!(-x),
        (Alteration::TimesTenToThe(k), Some(i), _) if k > 0 => {
            json!(i.saturating_mul(10i64.saturating_pow(k.min(18) as u32)))
        }
        (Alteration::TimesTenToThe(k), _, Some(x)) => {
            let y = x * 10f64.powi(k);
            if y.is_finite() {
                json!(y)
            } else {
                json!(f64::MAX.copysign(x))
            }
        }
        (Alteration::Negated | Alteration::TimesTenToThe(_), _, None) => return None,
        (Alteration::Zero, _, _) => json!(0),
        (Alteration::Null, _, _) => Value::Null,
        (Alteration::AllZeroList, _, _) => json!([0, 0, 0, 0]),
        (Alteration::Removed, _, _) => unreachable!("handled above"),
    };
    Some(altered)
}

/// What [`alter_every_field`] found.
#[derive(Debug, Default)]
pub struct Alterations {
    pub refused: usize,
    pub accepted: usize,
    /// Accepted, and the next step returned fmi2OK.
    pub stepped: usize,
    /// Accepted, and the next step failed (fmi2Error, error state) without hanging.
    pub failed_steps: usize,
}

/// Every (field, alteration) pair of `json` that [`alter`] applies to, the root aside,
/// with the altered payload.
fn every_alteration(json: &serde_json::Value) -> Vec<(String, Alteration, serde_json::Value)> {
    let mut all = Vec::new();
    pointers(json, String::new(), &mut all);
    all.into_iter()
        .filter(|p| !p.is_empty())
        .flat_map(|p| {
            ALTERATIONS.into_iter().filter_map(move |a| alter(json, &p, a).map(|altered| (p.clone(), a, altered)))
        })
        .collect()
}

/// How many (field, alteration) pairs of `good`'s payload [`alter`] applies to: what
/// [`alter_every_field`] tries, each refused or accepted.
pub fn applicable_alterations(good: &[u8]) -> usize {
    every_alteration(&payload(good)).len()
}

/// Every alteration of every field of `good`, a serialized step-complete state of `s`,
/// through either C API: deserializing either refuses it with Error and one log line,
/// leaving the instance unchanged, or accepts it, and then the instance set to it takes
/// a step of `step` that returns (OK, or Error in the error state); a call that does not
/// return within 30 s aborts the test (a hang).
pub fn alter_every_field<H: crate::host::Host + ?Sized>(s: &mut H, good: &[u8], step: f64) -> Alterations {
    use crate::host::Status;
    let watchdog = crate::watchdog::Watchdog::new(std::time::Duration::from_secs(30));
    let json = payload(good);
    let time = json["time"].as_f64().expect("the time of the state");
    let mut found = Alterations::default();
    s.restore(good).expect("the good state restores");
    for (pointer, alteration, altered) in every_alteration(&json) {
        let bytes = with_payload(good, &altered);
        let what = format!("{} {pointer} {alteration:?}", s.abi());
        s.take_log();
        watchdog.calling(format!("deserializing {what}"));
        let (status, handed_out) = s.deserialize(&bytes);
        watchdog.returned();
        let lines = s.take_log();
        if status != Status::Ok {
            assert_eq!(status, Status::Error, "{what}");
            assert!(!handed_out && lines.len() == 1, "{what}: {lines:?}");
            assert_eq!(
                s.serialize().unwrap(),
                good,
                "{what}: a refused state changed the instance"
            );
            found.refused += 1;
            continue;
        }
        found.accepted += 1;
        s.restore(&bytes).unwrap_or_else(|status| panic!("{what}: deserialized, then refused to set: {status:?}"));
        s.set_time(altered["time"].as_f64().unwrap_or(time));
        watchdog.calling(format!("doStep after {what}"));
        let stepped = s.step(step);
        watchdog.returned();
        match stepped {
            Status::Ok => found.stepped += 1,
            Status::Error => found.failed_steps += 1,
            other => panic!("{what}: doStep gave {other:?}"),
        }
        s.restore(good).expect("the good state restores");
        s.set_time(time);
    }
    found
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::{json, Value};

    fn sample() -> Value {
        json!({"time": 2.5, "n": 7, "list": [1.5, 2], "s": {"x": -3.0}, "name": "a"})
    }

    /// A frame as the layer writes one (12 bytes of header, the GUID's length and
    /// bytes, the payload's length and bytes, a checksum); only its layout matters here.
    fn frame(payload: &Value) -> Vec<u8> {
        let mut bytes = vec![7u8; 12];
        bytes.extend_from_slice(&3u32.to_le_bytes());
        bytes.extend_from_slice(b"abc");
        let json = serde_json::to_vec(payload).unwrap();
        bytes.extend_from_slice(&(json.len() as u64).to_le_bytes());
        bytes.extend_from_slice(&json);
        bytes.extend_from_slice(&[0u8; 8]);
        bytes
    }

    #[test]
    fn an_edited_frame_carries_the_edited_payload_and_the_same_header() {
        let bytes = frame(&sample());
        assert_eq!(payload(&bytes), sample());
        let edited = edited(&bytes, |json| json["n"] = json!(8));
        let mut expected = sample();
        expected["n"] = json!(8);
        assert_eq!(payload(&edited), expected);
        assert_eq!(edited[..19], bytes[..19]);
        assert_eq!(with_payload(&bytes, &expected), edited);
    }

    #[test]
    fn pointers_name_every_field_and_item_and_the_root() {
        let mut all = Vec::new();
        pointers(&sample(), String::new(), &mut all);
        all.sort();
        assert_eq!(all, ["", "/list", "/list/0", "/list/1", "/n", "/name", "/s", "/s/x", "/time"]);
    }

    #[test]
    fn each_alteration_does_what_it_says() {
        let json = sample();
        let at = |pointer: &str, alteration| alter(&json, pointer, alteration).map(|v| v.pointer(pointer).cloned());
        assert_eq!(at("/n", Alteration::Negated), Some(Some(json!(-7))));
        assert_eq!(at("/time", Alteration::Negated), Some(Some(json!(-2.5))));
        assert_eq!(at("/name", Alteration::Negated), None);
        assert_eq!(at("/s", Alteration::TimesTenToThe(30)), None);
        // Integers scale by at most 10^18, saturating; by 10^-k they become Reals.
        assert_eq!(at("/n", Alteration::TimesTenToThe(2)), Some(Some(json!(700))));
        assert_eq!(at("/n", Alteration::TimesTenToThe(0)), Some(Some(json!(7.0))));
        assert_eq!(at("/n", Alteration::TimesTenToThe(300)), Some(Some(json!(7_000_000_000_000_000_000i64))));
        assert_eq!(alter(&json!({"n": 10}), "/n", Alteration::TimesTenToThe(19)), Some(json!({"n": i64::MAX})));
        let real = |pointer: &str, k| at(pointer, Alteration::TimesTenToThe(k)).unwrap().unwrap().as_f64().unwrap();
        assert!((real("/n", -300) / 7e-300 - 1.0).abs() < 1e-14);
        // Reals scale, and where they would overflow they become the largest finite.
        assert!((real("/time", 30) / 2.5e30 - 1.0).abs() < 1e-14);
        assert!((real("/s/x", -30) / -3e-30 - 1.0).abs() < 1e-14);
        assert_eq!(at("/s/x", Alteration::TimesTenToThe(308)), Some(Some(json!(f64::MIN))));
        assert_eq!(at("/time", Alteration::TimesTenToThe(308)), Some(Some(json!(f64::MAX))));
        assert_eq!(at("/s", Alteration::Zero), Some(Some(json!(0))));
        assert_eq!(at("/name", Alteration::Null), Some(Some(Value::Null)));
        assert_eq!(at("/time", Alteration::AllZeroList), Some(Some(json!([0, 0, 0, 0]))));
        let minimum = json!({"n": i64::MIN});
        assert_eq!(alter(&minimum, "/n", Alteration::Negated), Some(json!({"n": i64::MAX})));
        // The rest of the payload is untouched.
        let mut expected = sample();
        expected["time"] = json!(0);
        assert_eq!(alter(&json, "/time", Alteration::Zero), Some(expected));
    }

    /// The sample's 8 fields (the root aside): each of its 5 numbers takes the 4
    /// number alterations, every field zero, null, the list of zeros and removal.
    #[test]
    fn the_applicable_alterations_are_counted() {
        assert_eq!(applicable_alterations(&frame(&sample())), 5 * 4 + 8 * 4);
    }

    /// The alterations of every field: the number scaled towards 0 and towards
    /// infinity, among the others.
    #[test]
    fn every_field_is_scaled_both_ways() {
        let exponents: Vec<i32> = ALTERATIONS
            .iter()
            .filter_map(|a| match a {
                Alteration::TimesTenToThe(k) => Some(*k),
                _ => None,
            })
            .collect();
        assert!(exponents.iter().any(|&k| k < -100) && exponents.iter().any(|&k| k > 100), "{exponents:?}");
    }

    #[test]
    fn a_removal_takes_out_one_field_or_item_or_nothing() {
        let json = sample();
        let mut expected = sample();
        expected["s"] = json!({});
        assert_eq!(alter(&json, "/s/x", Alteration::Removed), Some(expected));
        let mut expected = sample();
        expected["list"] = json!([2]);
        assert_eq!(alter(&json, "/list/0", Alteration::Removed), Some(expected));
        let mut expected = sample();
        expected["list"] = json!([1.5]);
        assert_eq!(alter(&json, "/list/1", Alteration::Removed), Some(expected));
        for pointer in ["", "/list/2", "/list/x", "/name/z", "/missing", "/nowhere/x"] {
            assert_eq!(alter(&json, pointer, Alteration::Removed), None, "{pointer}");
        }
    }

    /// The random edit of the fuzz test: over many draws, each kind its comment names
    /// occurs (a field removed from an object and from a list; an integer's sign or
    /// exponent changed, still an integer; a Real's sign changed, its exponent by up to
    /// 30 and by 150 or more; a number replaced by one of the chosen values or by
    /// another; a field replaced by a non-number), and every draw changes one field of
    /// the sample at most (with what is inside it; the root is a field too).
    #[test]
    fn a_random_edit_is_of_every_kind() {
        let mut rng = Rng::new(2);
        let original = sample();
        let mut all = Vec::new();
        pointers(&original, String::new(), &mut all);
        let mut kinds = [0usize; 11];
        for _ in 0..3000 {
            let mut json = original.clone();
            alter_a_field(&mut rng, &mut json);
            let changed: Vec<&String> = all
                .iter()
                .filter(|p| json.pointer(p) != original.pointer(p))
                .collect();
            // The edited field: the deepest changed pointer that every changed pointer
            // is inside of or contains (its ancestors change with it), and whose parent
            // is still the same kind of container (a replaced object's only field is
            // not the edit: the object is).
            let within = |q: &str, p: &str| q == p || q.starts_with(&format!("{p}/"));
            let parent_kept = |p: &str| match p.rsplit_once('/') {
                None => true,
                Some((parent, _)) => matches!(
                    (original.pointer(parent), json.pointer(parent)),
                    (Some(Value::Object(_)), Some(Value::Object(_))) | (Some(Value::Array(_)), Some(Value::Array(_)))
                ),
            };
            let Some(pointer) = changed
                .iter()
                .filter(|p| changed.iter().all(|q| within(q, p) || within(p, q)) && parent_kept(p))
                .max_by_key(|p| p.len())
            else {
                continue;
            };
            let (old, new) = (original.pointer(pointer).unwrap(), json.pointer(pointer));
            let same_shape = |a: &Value, b: &Value| match (a, b) {
                (Value::Object(x), Value::Object(y)) => x.len() == y.len(),
                (Value::Array(x), Value::Array(y)) => x.len() == y.len(),
                _ => false,
            };
            assert!(!new.is_some_and(|new| same_shape(old, new)), "two fields edited: {json} from {original}");
            let in_a_list = pointer.rsplit_once('/').is_some_and(|(parent, _)| original.pointer(parent).is_some_and(Value::is_array));
            // The power of ten between the old and the new number, if it is one.
            let decades = |x: f64, y: f64| {
                let k = (y / x).log10().round();
                (y / x > 0.0 && k != 0.0 && ((y / x) / 10f64.powf(k) - 1.0).abs() < 1e-9).then_some(k)
            };
            // Of the chosen replacements, those a nasty Real does not give.
            let chosen = |v: &Value| v.is_f64() && [1e30, -1e-30, 2f64.powi(64)].iter().any(|&x| v.as_f64() == Some(x));
            let scaled = |new: &Value| decades(old.as_f64()?, new.as_f64()?);
            let kind = match new {
                None if in_a_list => 1,
                None => 0,
                Some(new) if chosen(new) => 7,
                Some(new) if old.is_i64() && new.is_i64() && new.as_i64() == old.as_i64().map(|i| -i) => 2,
                Some(new) if old.is_i64() && new.is_i64() && scaled(new).is_some() => 3,
                Some(new) if old.is_f64() && new.as_f64() == old.as_f64().map(|x| -x) => 4,
                Some(new) if old.is_f64() && new.is_f64() && scaled(new).is_some_and(|k| k.abs() <= 30.0) => 5,
                // (an integer too: by 10^-k it becomes a Real)
                Some(new) if new.is_f64() && scaled(new).is_some_and(|k| k.abs() >= 150.0) => 6,
                Some(new) if [0.0, -1.0, 1.0].iter().any(|&x| new.as_f64() == Some(x)) => 10,
                Some(new) if new.is_number() => 8,
                Some(_) => 9,
            };
            kinds[kind] += 1;
        }
        assert!(
            kinds.iter().all(|&k| k > 10),
            "removed from an object, from a list; an integer negated, scaled; a Real negated, scaled by up to \
             10^30, by 10^150 or more; replaced by 1e30, -1e-30 or 2^64, by another number, by a \
             non-number, by 0 or +-1: {kinds:?}"
        );
    }
}
