//! The steering connection as one FMI 3.0 terminal: a hull gives `heading` and
//! `rudderAngle` and takes `rudderCommand`; an autopilot the reverse. A tool that reads
//! `terminalsAndIcons/terminalsAndIcons.xml` connects the two terminals in one step:
//! matching rule `plug`, members by name, each output to the input of the same name.

use crate::xml::{empty, end, start};
use fmi2_description::{BaseType, Causality, ModelDescription};

/// The name of the terminal in both kinds of FMU.
pub const STEERING_TERMINAL: &str = "steering";
/// The kind that tells a tool which terminals fit together.
const TERMINAL_KIND: &str = "shipcosim.HeadingSteering";
/// The members of the connection and the side that gives each.
const MEMBERS: [(&str, SteeringRole); 3] =
    [("heading", SteeringRole::Hull), ("rudderAngle", SteeringRole::Hull), ("rudderCommand", SteeringRole::Autopilot)];

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SteeringRole {
    Hull,
    Autopilot,
}

/// Which side of the steering connection the FMU is: every member a Real, an output on
/// the side that gives it and an input on the other. `None` for any other FMU (a
/// sensor that outputs a heading and takes no rudder command, say).
pub fn steering_role(description: &ModelDescription) -> Option<SteeringRole> {
    let causality = |name: &str| {
        description
            .by_name(name)
            .filter(|v| v.base_type == BaseType::Real)
            .map(|v| v.causality)
    };
    [SteeringRole::Hull, SteeringRole::Autopilot].into_iter().find(|&role| {
        MEMBERS.iter().all(|&(name, giver)| {
            let expected = if giver == role { Causality::Output } else { Causality::Input };
            causality(name) == Some(expected)
        })
    })
}

/// `terminalsAndIcons.xml` with the steering terminal, for a hull or an autopilot.
pub fn terminals_and_icons(description: &ModelDescription) -> Option<String> {
    let role = steering_role(description)?;
    let what = match role {
        SteeringRole::Hull => "the hull's side: heading and rudder angle out, rudder command in",
        SteeringRole::Autopilot => "the autopilot's side: heading and rudder angle in, rudder command out",
    };
    let description_text = format!("Heading steering connection between a hull and an autopilot; {what}");
    let mut out = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    out.push_str(&start(0, "fmiTerminalsAndIcons", [("fmiVersion", "3.0")]));
    out.push_str("  <Terminals>\n");
    out.push_str(&start(
        4,
        "Terminal",
        [
            ("name", STEERING_TERMINAL),
            ("matchingRule", "plug"),
            ("terminalKind", TERMINAL_KIND),
            ("description", description_text.as_str()),
        ],
    ));
    for (name, _) in MEMBERS {
        out.push_str(&empty(6, "TerminalMemberVariable", [("variableName", name), ("memberName", name), ("variableKind", "signal")]));
    }
    out.push_str(&end(4, "Terminal"));
    out.push_str("  </Terminals>\n");
    out.push_str(&end(0, "fmiTerminalsAndIcons"));
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn description(name: &str) -> ModelDescription {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
        fmi2_description::parse(&fmi2_description::declaration::template(root, name).unwrap()).unwrap()
    }

    #[test]
    fn hulls_and_autopilots_have_the_terminal_and_the_gyrocompass_not() {
        assert_eq!(steering_role(&description("NomotoShip")), Some(SteeringRole::Hull));
        assert_eq!(steering_role(&description("Kvlcc2Ship")), Some(SteeringRole::Hull));
        assert_eq!(steering_role(&description("LadrcAutopilot")), Some(SteeringRole::Autopilot));
        assert_eq!(steering_role(&description("PidAutopilot")), Some(SteeringRole::Autopilot));
        assert_eq!(steering_role(&description("GyroCompass")), None);
        assert!(terminals_and_icons(&description("GyroCompass")).is_none());
        let xml = terminals_and_icons(&description("NomotoShip")).unwrap();
        assert!(xml.contains("<Terminal name=\"steering\" matchingRule=\"plug\""), "{xml}");
        assert_eq!(xml.matches("<TerminalMemberVariable").count(), 3);
        assert!(xml.contains("variableName=\"rudderCommand\" memberName=\"rudderCommand\""));
    }
}
