<?xml version="1.0" encoding="UTF-8"?>
<!-- GyroCompass: the one declaration of the gyrocompass FMU's interface (see
     model-descriptions/README.md). The build expands it, with the shared parts it
     includes and the ModelStructure derived, into the FMI 2.0 template and from that the
     FMI 3.0 description; the export layer reads the variable table and start values
     from the template, and build-fmu fills in the three @...@ placeholders. Keep min/max
     on the variables (not on
     types): the export layer enforces them. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="GyroCompass"
  guid="@GUID@"
  description="Gyrocompass heading and rate-of-turn sensor: uncorrected speed error, follow-up lag, update rate, resolution, latency, seeded noise and scripted faults (freeze, invalid, jump, drift), after ISO 22090-1 and IMO A.424, A.821, MSC.116(73)"
  version="0.1.0"
  author="The LADRC ship autopilot FMU authors"
  copyright="Copyright (c) 2026 The LADRC ship autopilot FMU authors"
  license="MIT"
  generationTool="@GENERATION_TOOL@"
  generationDateAndTime="@GENERATION_DATE@"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="GyroCompass"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>

  <UnitDefinitions>
    <Unit name="rad"><BaseUnit rad="1"/><DisplayUnit name="deg" factor="57.29577951308232"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/><DisplayUnit name="deg/s" factor="57.29577951308232"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/><DisplayUnit name="kn" factor="1.9438444924406046"/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
  </UnitDefinitions>

  <TypeDefinitions>
    <SimpleType name="GyroFault" description="The scripted fault of the gyrocompass, active from faultTime for faultDuration">
      <Enumeration>
        <Item name="none" value="0" description="no fault"/>
        <Item name="freeze" value="1" description="heading and rateOfTurn stop changing (held at their last values), both flags stay valid"/>
        <Item name="invalid" value="2" description="headingValid and rateOfTurnValid false; heading and rateOfTurn hold their last values"/>
        <Item name="jump" value="3" description="heading plus faultSize [rad]"/>
        <Item name="drift" value="4" description="heading plus faultSize [rad/s] times the time since faultTime"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>

  <LogCategories>
    <Category name="logStatusError" description="Calls that return fmi2Error or fmi2Fatal, with the reason"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning or fmi2Discard, with the reason"/>
    <Category name="logCalls" description="Every FMI function call (debug)"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="600" stepSize="0.1"/>

  <VendorAnnotations>
    <!-- The rules of parameter values that min and max cannot say (an open bound, an
         excluded value), read and enforced by this project's export layer, fmi2-export. -->
    <Tool name="fmi2-export">
      <Rules>
        <Rule variable="latitude" minExclusive="true" maxExclusive="true"/>
      </Rules>
    </Tool>
  </VendorAnnotations>

  <!-- Value references: Reals 0-2 inputs, 3-6 outputs, 10-19 parameters, 20 calculated
       parameter; Booleans 0-1 outputs, 2 parameter; Integer 0 and Enumeration 1
       parameters (each type is a separate namespace). -->
  <ModelVariables>
    <ScalarVariable name="trueHeading" valueReference="0" causality="input" variability="continuous" description="True heading of the hull (connect a hull's heading); any turn, within a million rad">
      <Real unit="rad" displayUnit="deg" start="0" min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="yawRate" valueReference="1" causality="input" variability="continuous" description="True rate of turn of the hull (connect a hull's yawRate)">
      <Real unit="rad/s" displayUnit="deg/s" start="0" min="-10" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="speed" valueReference="2" causality="input" variability="continuous" description="Speed over ground along the heading, for the speed error (default 15 kn; connect Kvlcc2Ship's speed, NomotoShip has none)">
      <Real unit="m/s" displayUnit="kn" start="7.7" min="-10" max="30"/>
    </ScalarVariable>
    <ScalarVariable name="heading" valueReference="3" causality="output" variability="discrete" initial="calculated" description="Gyro heading, wrapped to [0, 2 pi) and quantized to resolution, at the last update instant">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="headingValid" valueReference="0" causality="output" variability="discrete" initial="calculated" description="False while the invalid fault is active (NMEA THS mode V), else true">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="rateOfTurn" valueReference="4" causality="output" variability="discrete" initial="calculated" description="Gyro rate of turn (yawRate delayed by latency, with rateNoise) at the last update instant">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="rateOfTurnValid" valueReference="1" causality="output" variability="discrete" initial="calculated" description="False while the invalid fault is active (NMEA ROT status V), else true">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="headingError" valueReference="5" causality="output" variability="discrete" initial="calculated" description="heading less the trueHeading of the same update instant, as the smallest signed angle: every error and fault together">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="speedError" valueReference="6" causality="output" variability="discrete" initial="calculated" description="Uncorrected speed error delta added to the heading at the last update instant, tan(delta) = V cos C / (R Omega cos(latitude) + V sin C), R Omega = 900 kn; 0 when speedErrorCorrected">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="latitude" valueReference="10" causality="parameter" variability="fixed" description="Latitude of the ship, for the speed error (north positive; the speed error does not depend on the sign)">
      <Real unit="rad" displayUnit="deg" start="0.8726646259971648" min="-1.4835298641951802" max="1.4835298641951802"/>
    </ScalarVariable>
    <ScalarVariable name="speedErrorCorrected" valueReference="2" causality="parameter" variability="fixed" description="True: the gyro corrects its speed error (speed and latitude set in, as most do); false: the uncorrected speed error is added to the heading">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="followUpTimeConstant" valueReference="11" causality="parameter" variability="fixed" description="Time constant of the first-order follow-up lag of the heading (0 = none). Default 0.05 s: a lag of 0.5 deg at 10 deg/s, the follow-up limit of ISO 22090-1">
      <Real unit="s" start="0.05" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="samplePeriod" valueReference="12" causality="parameter" variability="fixed" description="Update period of the outputs (1/updateRate; 1 to 50 Hz, default 10 Hz): updates at startTime + k samplePeriod, outputs held between them">
      <Real unit="s" start="0.1" min="0.02" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="resolution" valueReference="13" causality="parameter" variability="fixed" description="Quantum of the heading output (0 = none); default 0.1 deg, the resolution of a gyro's heading sentence">
      <Real unit="rad" displayUnit="deg" start="0.0017453292519943296" min="0" max="0.017453292519943295"/>
    </ScalarVariable>
    <ScalarVariable name="latency" valueReference="14" causality="parameter" variability="fixed" description="Transmission delay: the outputs show the heading and rate of latency seconds ago (interpolated between updates; the first update's before startTime + latency)">
      <Real unit="s" start="0" min="0" max="5"/>
    </ScalarVariable>
    <ScalarVariable name="headingNoise" valueReference="15" causality="parameter" variability="fixed" description="Standard deviation of the Gaussian white noise on the heading, a new sample at every update (0 = none)">
      <Real unit="rad" displayUnit="deg" start="0" min="0" max="0.08726646259971647"/>
    </ScalarVariable>
    <ScalarVariable name="rateNoise" valueReference="16" causality="parameter" variability="fixed" description="Standard deviation of the Gaussian white noise on the rate of turn, a new sample at every update (0 = none)">
      <Real unit="rad/s" displayUnit="deg/s" start="0" min="0" max="0.017453292519943295"/>
    </ScalarVariable>
    <ScalarVariable name="seed" valueReference="0" causality="parameter" variability="fixed" description="Seed of the heading and rate noise (the noise of update k depends on the seed and k only)">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fault" valueReference="1" causality="parameter" variability="fixed" description="The scripted fault: none, freeze, invalid, jump or drift">
      <Enumeration declaredType="GyroFault" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="faultTime" valueReference="17" causality="parameter" variability="fixed" description="Simulation time at which the fault starts: it acts from the first update at or after faultTime">
      <Real unit="s" start="100" min="-1e13" max="1e13"/>
    </ScalarVariable>
    <ScalarVariable name="faultDuration" valueReference="18" causality="parameter" variability="fixed" description="How long the fault lasts: it acts at the updates before faultTime + faultDuration; 0 = until the end of the simulation">
      <Real unit="s" start="0" min="0" max="1e13"/>
    </ScalarVariable>
    <ScalarVariable name="faultSize" valueReference="19" causality="parameter" variability="fixed" description="jump: the step added to the heading [rad]; drift: the rate at which the heading error grows [rad/s]; not used by the other faults">
      <Real start="0" min="-10" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="updateRate" valueReference="20" causality="calculatedParameter" variability="fixed" initial="calculated" description="Update rate of the outputs, 1 / samplePeriod">
      <Real unit="Hz"/>
    </ScalarVariable>
  </ModelVariables>
</fmiModelDescription>
