<?xml version="1.0" encoding="UTF-8"?>
<!-- What every hull has besides its equations: the steering gear's lag and limits, and the heading it starts on.
     Included in a declaration in pieces, each where it belongs,
     by <Include part="Hull" only=".." firstReal=".."/>: see model-descriptions/README.md. -->
<Part name="Hull">
  <UnitDefinitions>
    <Unit name="rad"><BaseUnit rad="1"/><DisplayUnit name="deg" factor="57.29577951308232"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/><DisplayUnit name="deg/s" factor="57.29577951308232"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <!-- Rules of the fmi2-export tool (its VendorAnnotations). -->
  <Rules>
    <Rule variable="steeringTimeConstant" minExclusive="true"/>
    <Rule variable="rudderLimit" minExclusive="true"/>
    <Rule variable="rudderRateLimit" minExclusive="true"/>
  </Rules>
  <ModelVariables>
    <ScalarVariable name="steeringTimeConstant" causality="parameter" variability="fixed" description="Time constant of the steering gear's lag">
      <Real unit="s" start="2.5" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="rudderLimit" causality="parameter" variability="fixed" description="Mechanical rudder angle limit">
      <Real unit="rad" displayUnit="deg" start="0.6108652381980153" min="0" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="rudderRateLimit" causality="parameter" variability="fixed" description="Mechanical rudder rate limit (3..6 deg/s on real ships)">
      <Real unit="rad/s" displayUnit="deg/s" start="0.06981317007977318" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="initialHeading" causality="parameter" variability="fixed" description="Heading at the start time (within 10 turns either way)">
      <Real unit="rad" displayUnit="deg" start="0" min="-62.83185307179586" max="62.83185307179586"/>
    </ScalarVariable>
  </ModelVariables>
</Part>
