<?xml version="1.0" encoding="UTF-8"?>
<!-- PidAutopilot: the one declaration of the reference PID autopilot FMU's interface (see
     model-descriptions/README.md). The build expands it, with the shared parts it
     includes and the ModelStructure derived, into the FMI 2.0 template and from that the
     FMI 3.0 description; the export layer reads the variable table and start values
     from the template, and build-fmu fills in the three @...@ placeholders. Keep min/max
     on the variables: the export layer enforces them. The connection contract
     (AutopilotContract) is LadrcAutopilot's, so either autopilot steers the same hull. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="PidAutopilot"
  guid="@GUID@"
  description="Reference PID heading autopilot (Fossen, Handbook of Marine Craft Hydrodynamics and Motion Control): pole placement on the Nomoto model, setpoint reference model and reference feed-forward, wave filter (notch at the wave peak frequency and second-order low-pass) on the heading error, integral anti-windup, rudder limit, heading wrap-around and off-heading alarm"
  version="0.1.0"
  author="The LADRC ship autopilot FMU authors"
  copyright="Copyright (c) 2026 The LADRC ship autopilot FMU authors"
  license="MIT"
  generationTool="@GENERATION_TOOL@"
  generationDateAndTime="@GENERATION_DATE@"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="PidAutopilot"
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
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/><DisplayUnit name="deg/s" factor="57.29577951308232"/><DisplayUnit name="deg/min" factor="3437.7467707849396"/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>

  <TypeDefinitions>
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
        <Rule variable="designNaturalFrequency" minExclusive="true"/>
        <Rule variable="designDamping" minExclusive="true"/>
        <Rule variable="shipGain" minExclusive="true"/>
        <Rule variable="shipTimeConstant" minExclusive="true"/>
        <Rule variable="referenceDamping" minExclusive="true"/>
        <Rule variable="referenceNaturalFrequency" minExclusive="true"/>
        <Rule variable="waveFrequency" minExclusive="true"/>
        <Rule variable="lowPassFrequency" minExclusive="true"/>
        <Rule variable="lowPassDamping" minExclusive="true"/>
        <Rule variable="rudderLimit" minExclusive="true"/>
        <Rule variable="offHeadingLimit" minExclusive="true"/>
        <Rule variable="rudderDirection" excluded="0"/>
      </Rules>
    </Tool>
  </VendorAnnotations>

  <!-- Value references: Reals 0-2 and 29-31 inputs, 3-11 outputs, 12-25 and 32-33
       parameters, 26-28 calculated parameters; Booleans 3-6 inputs, 0-1 and 7-9
       outputs, 2 parameter; Integer 0 parameter, Enumeration 1 output (each type is a
       separate namespace). The heading control system's variables (29 on, Booleans 3
       on, Enumeration 1) are the connection contract both autopilots share. The calculated parameters (the gains) are
       worked out in fmi2ExitInitializationMode from the parameters then. The Real
       outputs are discrete: they change only at the sample instants and are held in
       between. -->
  <ModelVariables>
    <Include part="AutopilotContract" firstReal="0">
      <Override variable="heading" description="Measured heading (gyrocompass), any representation within 1000 turns (wrapped or not); unwrapped sample to sample"/>
      <Override variable="rudderAngle" description="Measured actual rudder angle delta (within +-90 deg); read at the first sample only, to start the integral term at it (bumpless engagement)"/>
      <Override variable="rudderCommand" description="Command delta_c to the steering gear: rudderDemand limited to +-rudderLimit; positive turns to increasing heading (times rudderDirection)"/>
    </Include>
    <ScalarVariable name="rudderDemand" valueReference="4" causality="output" variability="discrete" initial="calculated" description="Unlimited PID demand: feedForwardRudder - Kp e_f - Kd e_f' + integralRudder, e_f the filtered heading error">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="headingReference" valueReference="5" causality="output" variability="discrete" initial="calculated" description="Shaped desired heading psi_d of the reference model (Li, Cao, Li 2018 eq. 45), wrapped to [0, 2 pi)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="headingReferenceRate" valueReference="6" causality="output" variability="discrete" initial="calculated" description="Rate r_d = psi_d' of the shaped desired heading">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="filteredHeading" valueReference="7" causality="output" variability="discrete" initial="calculated" description="psi_d + e_f: the heading the control law sees, wave-frequency motion removed by the wave filter (the measured heading when waveFilter is false), wrapped to [0, 2 pi)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="filteredYawRate" valueReference="8" causality="output" variability="discrete" initial="calculated" description="r_d + e_f': the yaw rate the control law sees (derivative of the filtered heading error; the backward difference of the error when waveFilter is false)">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="headingError" valueReference="9" causality="output" variability="discrete" initial="calculated" description="Smallest signed angle heading - headingSetpoint, in [-pi, pi)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="integralRudder" valueReference="10" causality="output" variability="discrete" initial="calculated" description="Integral term of the demand at this sample (with anti-windup; within +-rudderLimit): the rudder that holds the ship against a steady yaw moment">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="feedForwardRudder" valueReference="11" causality="output" variability="discrete" initial="calculated" description="Reference feed-forward (T r_d' + r_d) / K of the design ship">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="rudderLimitReached" valueReference="0" causality="output" variability="discrete" initial="calculated" description="True while the rudder demand is clipped at +-rudderLimit (IMO A.342(IX) indication); the integral then stops growing towards the limit">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="offHeadingAlarm" valueReference="1" causality="output" variability="discrete" initial="calculated" description="True when |heading - headingReference| (smallest angle) has exceeded offHeadingLimit for longer than offHeadingDelay">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="designNaturalFrequency" valueReference="12" causality="parameter" variability="fixed" description="Closed-loop natural frequency wn of the pole placement on the Nomoto model: Kp = T wn^2 / K, Kd = (2 zeta wn T - 1) / K, Ki = Kp wn / 10 (Fossen)">
      <Real unit="rad/s" start="0.025" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="designDamping" valueReference="13" causality="parameter" variability="fixed" description="Closed-loop relative damping zeta of the pole placement">
      <Real start="0.8" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="shipGain" valueReference="14" causality="parameter" variability="fixed" description="Nomoto gain K of the design ship, magnitude (the sign is rudderDirection). Default: the paper's full load, Table 5">
      <Real unit="1/s" start="0.0702" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="shipTimeConstant" valueReference="15" causality="parameter" variability="fixed" description="Nomoto time constant T of the design ship">
      <Real unit="s" start="141.6738" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="referenceDamping" valueReference="16" causality="parameter" variability="fixed" description="Relative damping xi of the setpoint reference model (eq. 45)">
      <Real start="1" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="referenceNaturalFrequency" valueReference="17" causality="parameter" variability="fixed" description="Natural frequency wn of the setpoint reference model (eq. 45)">
      <Real unit="rad/s" start="0.03" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="waveFrequency" valueReference="18" causality="parameter" variability="fixed" description="Centre w of the notch, the wave peak (encounter) frequency. Default 0.5: between the Pierson-Moskowitz peaks of Hs 5 m (0.56) and 7 m (0.47), the seas where rudder activity matters; in lower seas the low-pass alone removes most of the faster wave motion">
      <Real unit="rad/s" start="0.5" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="notchDamping" valueReference="19" causality="parameter" variability="fixed" description="zeta_n of the notch h_n(s) = (s^2 + 2 zeta_n w s + w^2) / (s^2 + 2 w s + w^2): its gain at w (0.1 = -20 dB)">
      <Real start="0.1" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="lowPassFrequency" valueReference="20" causality="parameter" variability="fixed" description="Corner wf of the second-order low-pass wf^2 / (s^2 + 2 zeta_f wf s + wf^2) after the notch">
      <Real unit="rad/s" start="0.12" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="lowPassDamping" valueReference="21" causality="parameter" variability="fixed" description="Relative damping zeta_f of the low-pass (1/sqrt(2): Butterworth)">
      <Real start="0.7071067811865476" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="rudderLimit" valueReference="22" causality="parameter" variability="tunable" description="Limit of the rudder command (set it no larger than the steering gear's own limit, so that the integral's anti-windup sees the limit that acts)">
      <Real unit="rad" displayUnit="deg" start="0.6108652381980153" min="0" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="samplePeriod" valueReference="23" causality="parameter" variability="fixed" description="Sample period of the discrete controller; samples at startTime + k samplePeriod, outputs held between samples">
      <Real unit="s" start="0.1" min="0.001" max="60"/>
    </ScalarVariable>
    <ScalarVariable name="offHeadingLimit" valueReference="24" causality="parameter" variability="tunable" description="Off-heading alarm limit on |heading - headingReference|">
      <Real unit="rad" displayUnit="deg" start="0.17453292519943295" min="0" max="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="offHeadingDelay" valueReference="25" causality="parameter" variability="tunable" description="Time the heading must stay beyond offHeadingLimit before the alarm">
      <Real unit="s" start="20" min="0" max="3600"/>
    </ScalarVariable>
    <ScalarVariable name="rudderDirection" valueReference="0" causality="parameter" variability="fixed" description="+1: positive rudder turns the hull to increasing heading (Nomoto K &gt; 0); -1: to decreasing heading. Multiplies the rudder measured and the demand and command, so shipGain stays &gt; 0">
      <Integer start="1" min="-1" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="waveFilter" valueReference="2" causality="parameter" variability="fixed" description="Filter the heading error through the notch and the low-pass before the PID law (default); false: the raw error, its derivative the backward difference over one sample">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="proportionalGain" valueReference="26" causality="calculatedParameter" variability="fixed" initial="calculated" description="Kp = T wn^2 / K of the design, in rad of rudder per rad of heading error">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="derivativeGain" valueReference="27" causality="calculatedParameter" variability="fixed" initial="calculated" description="Kd = (2 zeta wn T - 1) / K of the design, in rad of rudder per rad/s of heading-error rate">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="integralGain" valueReference="28" causality="calculatedParameter" variability="fixed" initial="calculated" description="Ki = Kp wn / 10 of the design, in rad of rudder per rad s of integrated heading error">
      <Real unit="1/s"/>
    </ScalarVariable>
    <Include part="HeadingControl" firstReal="29" firstInteger="1" firstBoolean="3"/>
  </ModelVariables>
</fmiModelDescription>
