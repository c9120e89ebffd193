<?xml version="1.0" encoding="UTF-8"?>
<!-- The hull's side of the steering connection and its motion in the sea: the rudder command in, the heading (low-frequency plus wave-frequency), yaw rate and rudder angle out (the FMI 3.0 terminal of the hulls).
     Included in a declaration by <Include part="ShipContract" firstReal=".." ...>: see
     model-descriptions/README.md. -->
<Part name="ShipContract">
  <UnitDefinitions>
    <Unit name="rad"><BaseUnit rad="1"/><DisplayUnit name="deg" factor="57.29577951308232"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/><DisplayUnit name="deg/s" factor="57.29577951308232"/></Unit>
    <Unit name="rad/s2"><BaseUnit s="-2" rad="1"/><DisplayUnit name="deg/s2" factor="57.29577951308232"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
  </UnitDefinitions>
  <ModelVariables>
    <ScalarVariable name="rudderCommand" causality="input" variability="continuous" description="Commanded rudder angle delta_r to the steering machine; positive turns to increasing heading">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="heading" causality="output" variability="continuous" initial="calculated" description="Measured heading: low-frequency plus wave-frequency motion, wrapped to [0, 2 pi) like a gyrocompass">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="yawRate" causality="output" variability="continuous" initial="calculated" description="Total yaw rate: low-frequency rate plus the rate of the wave-frequency heading (linearModel: without the white-noise feedthrough of the wave model; jonswap: its exact derivative)">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="rudderAngle" causality="output" variability="continuous" initial="calculated" description="Actual rudder angle delta of the steering machine">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="lowFrequencyHeading" causality="output" variability="continuous" initial="calculated" description="Low-frequency (Nomoto) heading psi_LF, wrapped to [0, 2 pi)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="waveHeading" causality="output" variability="continuous" initial="calculated" description="Wave-frequency heading waveHeadingGain * y_w">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="waveYawAcceleration" causality="output" variability="continuous" initial="calculated" description="Wave yaw-acceleration disturbance w(t) = waveYawGain * y_w of eq. 3">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="lowFrequencyYawRate" causality="output" variability="continuous" initial="calculated" description="Low-frequency yaw rate r_LF">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="waveElevationResponse" causality="output" variability="continuous" initial="calculated" description="Wave output y_w: x_w2 of the linear wave model (eq. 10), or the JONSWAP harmonic sum scaled to the same variance; in the units of the spectrum">
      <Real unit="m"/>
    </ScalarVariable>
  </ModelVariables>
</Part>
