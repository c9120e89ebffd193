<?xml version="1.0" encoding="UTF-8"?>
<!-- The autopilot's side of the steering connection: the heading wanted and measured and the rudder angle in, the rudder command out (the FMI 3.0 terminal of the autopilots).
     Included in a declaration by <Include part="AutopilotContract" firstReal=".." ...>: see
     model-descriptions/README.md. -->
<Part name="AutopilotContract">
  <UnitDefinitions>
    <Unit name="rad"><BaseUnit rad="1"/><DisplayUnit name="deg" factor="57.29577951308232"/></Unit>
  </UnitDefinitions>
  <ModelVariables>
    <ScalarVariable name="headingSetpoint" causality="input" variability="continuous" description="Wanted heading, any representation within 1000 turns (e.g. [0, 2 pi), or unwrapped); a new value is reached the short way round">
      <Real unit="rad" displayUnit="deg" start="0" min="-6283.185307179586" max="6283.185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="heading" causality="input" variability="continuous" description="Measured heading (gyrocompass), any representation within 1000 turns (wrapped or not); the observer unwraps it">
      <Real unit="rad" displayUnit="deg" start="0" min="-6283.185307179586" max="6283.185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="rudderAngle" causality="input" variability="continuous" description="Measured actual rudder angle delta (within +-90 deg); fed to the observer, so saturation and rate limits of the steering gear need no anti-windup">
      <Real unit="rad" displayUnit="deg" start="0" min="-1.5707963267948966" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="rudderCommand" causality="output" variability="discrete" initial="calculated" description="Command delta_r to the steering machine, servo law eqs. 30-33; positive turns to increasing heading. May lead the rudder limit by up to steeringTimeConstant*servoRateLimit">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
  </ModelVariables>
</Part>
