<?xml version="1.0" encoding="UTF-8"?>
<!-- The heading control system around an autopilot's control law (crate heading-control): sensor validity, the second compass and the heading monitor, manual steering, alarms, turn modes and speed scheduling.
     Included in a declaration by <Include part="HeadingControl" firstReal=".." ...>: see
     model-descriptions/README.md. -->
<Part name="HeadingControl">
  <UnitDefinitions>
    <Unit name="rad"><BaseUnit rad="1"/><DisplayUnit name="deg" factor="57.29577951308232"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/><DisplayUnit name="deg/s" factor="57.29577951308232"/><DisplayUnit name="deg/min" factor="3437.7467707849396"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="TurnMode" description="How a new setpoint is reached">
      <Enumeration>
        <Item name="heading" value="1" description="the setpoint reference model (eq. 45)"/>
        <Item name="rateOfTurn" value="2" description="at turnRate, the rate ramping in and out"/>
        <Item name="radius" value="3" description="along turnRadius at the ship's speed"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="HeadingSource">
      <Enumeration>
        <Item name="primary" value="1" description="heading"/>
        <Item name="second" value="2" description="secondHeading, with the changeover offset fading out"/>
        <Item name="deadReckoning" value="3" description="the last heading carried on by rateOfTurn"/>
        <Item name="none" value="4" description="no heading: the rudder holds its mean order of the last minute"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <!-- Rules of the fmi2-export tool (its VendorAnnotations). -->
  <Rules>
    <Rule variable="headingMonitorLimit" minExclusive="true"/>
    <Rule variable="steeringGearRate" minExclusive="true"/>
    <Rule variable="nominalSpeed" minExclusive="true"/>
    <Rule variable="turnRate" minExclusive="true"/>
    <Rule variable="turnRadius" minExclusive="true"/>
  </Rules>
  <ModelVariables>
    <ScalarVariable name="secondHeading" causality="input" variability="continuous" description="An independent second heading source (second gyrocompass, magnetic or GNSS compass), any range; used while secondHeadingValid">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rateOfTurn" causality="input" variability="continuous" description="A rate-of-turn sensor, positive to increasing heading; used while rateOfTurnValid (dead reckoning when no heading is valid, and a witness of a frozen heading)">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="manualRudderCommand" causality="input" variability="continuous" description="The helm's (follow-up) order while autopilotEngaged is false; rudderCommand is this order limited to +-rudderLimit">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="headingMonitorLimit" causality="parameter" variability="tunable" description="Heading monitor limit (ISO 11674 4.3.2): headingMonitorAlarm when heading and secondHeading disagree by more than this for 0.5 s; widened during a turn by 2 s times the rate of turn">
      <Real unit="rad" displayUnit="deg" start="0.08726646259971647" min="0" max="0.5235987755982988"/>
    </ScalarVariable>
    <ScalarVariable name="steeringGearRate" causality="parameter" variability="tunable" description="The slowest rate the steering gear is expected to keep (SOLAS II-1/29: 35 deg to 30 deg the other side in 28 s, 2.32 deg/s): steeringFailureAlarm when the rudder lags a gear of this rate by more than 5 deg for 4 s (46 CFR 113.43-3)">
      <Real unit="rad/s" displayUnit="deg/s" start="0.040516571921296936" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="headingValid" causality="input" variability="discrete" description="Status flag of heading (NMEA THS mode A, HDT valid); false: the heading is ignored, whatever value it carries">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="secondHeadingValid" causality="input" variability="discrete" description="Status flag of secondHeading; false (the start): no second source">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="rateOfTurnValid" causality="input" variability="discrete" description="Status flag of rateOfTurn; false (the start): no rate-of-turn sensor">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="autopilotEngaged" causality="input" variability="discrete" description="True: the autopilot steers; false: manual steering (rudderCommand follows manualRudderCommand) while the autopilot tracks the ship, so that engaging again is bumpless">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="headingSensorAlarm" causality="output" variability="discrete" initial="calculated" description="The primary heading is not in use: flagged invalid, frozen (its value stands still while the ship moves), or implausible (it jumped away from the autopilot's prediction)">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="headingMonitorAlarm" causality="output" variability="discrete" initial="calculated" description="heading and secondHeading, both flagged valid, disagree by more than headingMonitorLimit (widened during a turn) for 0.5 s">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="steeringFailureAlarm" causality="output" variability="discrete" initial="calculated" description="The rudder does not follow the order: it lags a steering gear of steeringGearRate by more than 5 deg for longer than 4 s">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="headingSource" causality="output" variability="discrete" initial="calculated" description="The heading steered on: primary, second, deadReckoning (on rateOfTurn from the last heading) or none (the rudder holds its mean order of the last minute)">
      <Enumeration declaredType="HeadingSource"/>
    </ScalarVariable>
    <ScalarVariable name="shipSpeed" causality="input" variability="continuous" description="The ship's speed through the water U (connect the hull's speed): the design is scheduled on it by the Nomoto scaling (K and the frequencies times U / nominalSpeed, b0 times its square, within 0.25 to 2), and the radius mode turns at U / turnRadius. 0 or below (the start: no speed log connected): the nominal design">
      <Real unit="m/s" start="0" min="-50" max="50"/>
    </ScalarVariable>
    <ScalarVariable name="nominalSpeed" causality="parameter" variability="fixed" description="The speed U0 at which the design was given (shipGain and shipTimeConstant, controlGain and the bandwidths). Default: 6.945 m/s, the default loading condition's speed in Table 5">
      <Real unit="m/s" start="6.945" min="0" max="50"/>
    </ScalarVariable>
    <ScalarVariable name="turnRate" causality="parameter" variability="tunable" description="The rate of turn of the rateOfTurn mode (default 10 deg/min); cut to what the design ship turns at with 64 % of rudderLimit">
      <Real unit="rad/s" displayUnit="deg/min" start="0.0029088820866572155" min="0" max="0.14544410433286079"/>
    </ScalarVariable>
    <ScalarVariable name="turnRadius" causality="parameter" variability="tunable" description="The radius of the radius mode (default 1 nautical mile): the turn rate is shipSpeed / turnRadius at each sample">
      <Real unit="m" start="1852" min="0" max="37040"/>
    </ScalarVariable>
    <ScalarVariable name="turnMode" causality="parameter" variability="tunable" description="How a new headingSetpoint is reached: heading (the reference model, eq. 45), rateOfTurn (at turnRate) or radius (along turnRadius); in the two turn modes the rate ramps in and out and the desired heading lands on the setpoint without overshoot">
      <Enumeration declaredType="TurnMode" start="1"/>
    </ScalarVariable>
  </ModelVariables>
</Part>
