<?xml version="1.0" encoding="UTF-8"?>
<!-- PidAutopilot: the interface of the reference PID autopilot FMU. As for the other FMUs
     this file is the one source of truth: the crate's build script derives value
     references from it, the export layer reads the variable table and start values from
     it, build-fmu fills in the three @...@ placeholders. Keep min/max on the variables:
     the export layer enforces them. The connection contract (headingSetpoint, heading,
     rudderAngle in; rudderCommand out) is LadrcAutopilot's, so either autopilot steers
     the same hull. -->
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
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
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
        <Rule variable="headingMonitorLimit" minExclusive="true"/>
        <Rule variable="steeringGearRate" minExclusive="true"/>
        <Rule variable="offHeadingLimit" minExclusive="true"/>
        <Rule variable="rudderDirection" excluded="0"/>
        <Rule variable="nominalSpeed" minExclusive="true"/>
        <Rule variable="turnRate" minExclusive="true"/>
        <Rule variable="turnRadius" minExclusive="true"/>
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
    <!-- 1 -->
    <ScalarVariable name="headingSetpoint" valueReference="0" causality="input" variability="continuous" description="Wanted heading psi_r, any range (e.g. [0, 2 pi)); a new value is reached the short way round">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="heading" valueReference="1" causality="input" variability="continuous" description="Measured heading (gyrocompass), any range; unwrapped sample to sample">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="rudderAngle" valueReference="2" causality="input" variability="continuous" description="Measured actual rudder angle delta (within +-90 deg); read at the first sample only, to start the integral term at it (bumpless engagement)">
      <Real unit="rad" displayUnit="deg" start="0" min="-1.5707963267948966" max="1.5707963267948966"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="rudderCommand" valueReference="3" causality="output" variability="discrete" initial="calculated" description="Command delta_c to the steering gear: rudderDemand limited to +-rudderLimit; positive turns to increasing heading (times rudderDirection)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="rudderDemand" valueReference="4" causality="output" variability="discrete" initial="calculated" description="Unlimited PID demand: feedForwardRudder - Kp e_f - Kd e_f' + integralRudder, e_f the filtered heading error">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="headingReference" valueReference="5" causality="output" variability="discrete" initial="calculated" description="Shaped desired heading psi_d of the reference model (Li, Cao, Li 2018 eq. 45), wrapped to [0, 2 pi)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="headingReferenceRate" valueReference="6" causality="output" variability="discrete" initial="calculated" description="Rate r_d = psi_d' of the shaped desired heading">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="filteredHeading" valueReference="7" causality="output" variability="discrete" initial="calculated" description="psi_d + e_f: the heading the control law sees, wave-frequency motion removed by the wave filter (the measured heading when waveFilter is false), wrapped to [0, 2 pi)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="filteredYawRate" valueReference="8" causality="output" variability="discrete" initial="calculated" description="r_d + e_f': the yaw rate the control law sees (derivative of the filtered heading error; the backward difference of the error when waveFilter is false)">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="headingError" valueReference="9" causality="output" variability="discrete" initial="calculated" description="Smallest signed angle heading - headingSetpoint, in [-pi, pi)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="integralRudder" valueReference="10" causality="output" variability="discrete" initial="calculated" description="Integral term of the demand at this sample (with anti-windup; within +-rudderLimit): the rudder that holds the ship against a steady yaw moment">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="feedForwardRudder" valueReference="11" causality="output" variability="discrete" initial="calculated" description="Reference feed-forward (T r_d' + r_d) / K of the design ship">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="rudderLimitReached" valueReference="0" causality="output" variability="discrete" initial="calculated" description="True while the rudder demand is clipped at +-rudderLimit (IMO A.342(IX) indication); the integral then stops growing towards the limit">
      <Boolean/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="offHeadingAlarm" valueReference="1" causality="output" variability="discrete" initial="calculated" description="True when |heading - headingReference| (smallest angle) has exceeded offHeadingLimit for longer than offHeadingDelay">
      <Boolean/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="designNaturalFrequency" valueReference="12" causality="parameter" variability="fixed" description="Closed-loop natural frequency wn of the pole placement on the Nomoto model: Kp = T wn^2 / K, Kd = (2 zeta wn T - 1) / K, Ki = Kp wn / 10 (Fossen)">
      <Real unit="rad/s" start="0.025" min="0" max="10"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="designDamping" valueReference="13" causality="parameter" variability="fixed" description="Closed-loop relative damping zeta of the pole placement">
      <Real start="0.8" min="0" max="10"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="shipGain" valueReference="14" causality="parameter" variability="fixed" description="Nomoto gain K of the design ship, magnitude (the sign is rudderDirection). Default: the paper's full load, Table 5">
      <Real unit="1/s" start="0.0702" min="0" max="10"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="shipTimeConstant" valueReference="15" causality="parameter" variability="fixed" description="Nomoto time constant T of the design ship">
      <Real unit="s" start="141.6738" min="0" max="100000"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="referenceDamping" valueReference="16" causality="parameter" variability="fixed" description="Relative damping xi of the setpoint reference model (eq. 45)">
      <Real start="1" min="0" max="10"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="referenceNaturalFrequency" valueReference="17" causality="parameter" variability="fixed" description="Natural frequency wn of the setpoint reference model (eq. 45)">
      <Real unit="rad/s" start="0.03" min="0" max="10"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="waveFrequency" valueReference="18" causality="parameter" variability="fixed" description="Centre w of the notch, the wave peak (encounter) frequency. Default 0.5: between the Pierson-Moskowitz peaks of Hs 5 m (0.56) and 7 m (0.47), the seas where rudder activity matters; in lower seas the low-pass alone removes most of the faster wave motion">
      <Real unit="rad/s" start="0.5" min="0" max="100"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="notchDamping" valueReference="19" causality="parameter" variability="fixed" description="zeta_n of the notch h_n(s) = (s^2 + 2 zeta_n w s + w^2) / (s^2 + 2 w s + w^2): its gain at w (0.1 = -20 dB)">
      <Real start="0.1" min="0" max="1"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="lowPassFrequency" valueReference="20" causality="parameter" variability="fixed" description="Corner wf of the second-order low-pass wf^2 / (s^2 + 2 zeta_f wf s + wf^2) after the notch">
      <Real unit="rad/s" start="0.12" min="0" max="100"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="lowPassDamping" valueReference="21" causality="parameter" variability="fixed" description="Relative damping zeta_f of the low-pass (1/sqrt(2): Butterworth)">
      <Real start="0.7071067811865476" min="0" max="10"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="rudderLimit" valueReference="22" causality="parameter" variability="tunable" description="Limit of the rudder command (set it no larger than the steering gear's own limit, so that the integral's anti-windup sees the limit that acts)">
      <Real unit="rad" displayUnit="deg" start="0.6108652381980153" min="0" max="1.5707963267948966"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="samplePeriod" valueReference="23" causality="parameter" variability="fixed" description="Sample period of the discrete controller; samples at startTime + k samplePeriod, outputs held between samples">
      <Real unit="s" start="0.1" min="0.001" max="60"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="offHeadingLimit" valueReference="24" causality="parameter" variability="tunable" description="Off-heading alarm limit on |heading - headingReference|">
      <Real unit="rad" displayUnit="deg" start="0.17453292519943295" min="0" max="3.141592653589793"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="offHeadingDelay" valueReference="25" causality="parameter" variability="tunable" description="Time the heading must stay beyond offHeadingLimit before the alarm">
      <Real unit="s" start="20" min="0" max="3600"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="rudderDirection" valueReference="0" causality="parameter" variability="fixed" description="+1: positive rudder turns the hull to increasing heading (Nomoto K &gt; 0); -1: to decreasing heading. Multiplies the rudder measured and the demand and command, so shipGain stays &gt; 0">
      <Integer start="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="waveFilter" valueReference="2" causality="parameter" variability="fixed" description="Filter the heading error through the notch and the low-pass before the PID law (default); false: the raw error, its derivative the backward difference over one sample">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="proportionalGain" valueReference="26" causality="calculatedParameter" variability="fixed" initial="calculated" description="Kp = T wn^2 / K of the design, in rad of rudder per rad of heading error">
      <Real/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="derivativeGain" valueReference="27" causality="calculatedParameter" variability="fixed" initial="calculated" description="Kd = (2 zeta wn T - 1) / K of the design, in rad of rudder per rad/s of heading-error rate">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="integralGain" valueReference="28" causality="calculatedParameter" variability="fixed" initial="calculated" description="Ki = Kp wn / 10 of the design, in rad of rudder per rad s of integrated heading error">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="secondHeading" valueReference="29" causality="input" variability="continuous" description="An independent second heading source (second gyrocompass, magnetic or GNSS compass), any range; used while secondHeadingValid">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="rateOfTurn" valueReference="30" causality="input" variability="continuous" description="A rate-of-turn sensor, positive to increasing heading; used while rateOfTurnValid (dead reckoning when no heading is valid, and a witness of a frozen heading)">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="manualRudderCommand" valueReference="31" causality="input" variability="continuous" description="The helm's (follow-up) order while autopilotEngaged is false; rudderCommand is this order limited to +-rudderLimit">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="headingMonitorLimit" valueReference="32" causality="parameter" variability="tunable" description="Heading monitor limit (ISO 11674 4.3.2): headingMonitorAlarm when heading and secondHeading disagree by more than this for 0.5 s; widened during a turn by 2 s times the rate of turn">
      <Real unit="rad" displayUnit="deg" start="0.08726646259971647" min="0" max="0.5235987755982988"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="steeringGearRate" valueReference="33" causality="parameter" variability="tunable" description="The slowest rate the steering gear is expected to keep (SOLAS II-1/29: 35 deg to 30 deg the other side in 28 s, 2.32 deg/s): steeringFailureAlarm when the rudder lags a gear of this rate by more than 5 deg for 4 s (46 CFR 113.43-3)">
      <Real unit="rad/s" displayUnit="deg/s" start="0.040516571921296936" min="0" max="1"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="headingValid" valueReference="3" causality="input" variability="discrete" description="Status flag of heading (NMEA THS mode A, HDT valid); false: the heading is ignored, whatever value it carries">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="secondHeadingValid" valueReference="4" causality="input" variability="discrete" description="Status flag of secondHeading; false (the start): no second source">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="rateOfTurnValid" valueReference="5" causality="input" variability="discrete" description="Status flag of rateOfTurn; false (the start): no rate-of-turn sensor">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="autopilotEngaged" valueReference="6" causality="input" variability="discrete" description="True: the autopilot steers; false: manual steering (rudderCommand follows manualRudderCommand) while the autopilot tracks the ship, so that engaging again is bumpless">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="headingSensorAlarm" valueReference="7" causality="output" variability="discrete" initial="calculated" description="The primary heading is not in use: flagged invalid, frozen (its value stands still while the ship moves), or implausible (it jumped away from the autopilot's prediction)">
      <Boolean/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="headingMonitorAlarm" valueReference="8" causality="output" variability="discrete" initial="calculated" description="heading and secondHeading, both flagged valid, disagree by more than headingMonitorLimit (widened during a turn) for 0.5 s">
      <Boolean/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="steeringFailureAlarm" valueReference="9" causality="output" variability="discrete" initial="calculated" description="The rudder does not follow the order: it lags a steering gear of steeringGearRate by more than 5 deg for longer than 4 s">
      <Boolean/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="headingSource" valueReference="1" causality="output" variability="discrete" initial="calculated" description="The heading steered on: primary, second, deadReckoning (on rateOfTurn from the last heading) or none (the rudder holds its mean order of the last minute)">
      <Enumeration declaredType="HeadingSource"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="shipSpeed" valueReference="34" causality="input" variability="continuous" description="The ship's speed through the water U (connect the hull's speed): the design is scheduled on it by the Nomoto scaling (K and the frequencies times U / nominalSpeed, b0 times its square, within 0.25 to 2), and the radius mode turns at U / turnRadius. 0 or below (the start: no speed log connected): the nominal design">
      <Real unit="m/s" start="0" min="-50" max="50"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="nominalSpeed" valueReference="35" causality="parameter" variability="fixed" description="The speed U0 at which the design was given (shipGain and shipTimeConstant, controlGain and the bandwidths). Default: 6.945 m/s, the default loading condition's speed in Table 5">
      <Real unit="m/s" start="6.945" min="0" max="50"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="turnRate" valueReference="36" causality="parameter" variability="tunable" description="The rate of turn of the rateOfTurn mode (default 10 deg/min); cut to what the design ship turns at with 64 % of rudderLimit">
      <Real unit="rad/s" displayUnit="deg/min" start="0.0029088820866572155" min="0" max="0.14544410433286079"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="turnRadius" valueReference="37" causality="parameter" variability="tunable" description="The radius of the radius mode (default 1 nautical mile): the turn rate is shipSpeed / turnRadius at each sample">
      <Real unit="m" start="1852" min="0" max="37040"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="turnMode" valueReference="2" causality="parameter" variability="tunable" description="How a new headingSetpoint is reached: heading (the reference model, eq. 45), rateOfTurn (at turnRate) or radius (along turnRadius); in the two turn modes the rate ramps in and out and the desired heading lands on the setpoint without overshoot">
      <Enumeration declaredType="TurnMode" start="1"/>
    </ScalarVariable>
  </ModelVariables>

  <!-- Outputs are computed only at the sample instants, inside fmi2DoStep, and held
       between samples: no output depends directly on an input (dependencies=""). The
       initial values are computed in fmi2ExitInitializationMode from all inputs and
       parameters, as the first sample would compute them. -->
  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
