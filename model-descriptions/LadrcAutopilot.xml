<?xml version="1.0" encoding="UTF-8"?>
<!-- LadrcAutopilot: the interface of the autopilot FMU. This file is the one source of
     truth: the FMU's build script derives value references from it, the export layer
     reads the variable table and start values from it, and build-fmu fills in the three
     @...@ placeholders when it packages the FMU. Keep min/max on the variables (not on
     types): the export layer enforces them. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="LadrcAutopilot"
  guid="@GUID@"
  description="Sampled-data linear active disturbance rejection heading autopilot: extended state observer, bandwidth-parameterized PD law, rudder servo law and setpoint reference model (Li, Cao, Li 2018, eqs. 14-16, 30-33, 45), with heading wrap-around, rudder-limit indication and off-heading alarm"
  version="0.1.0"
  author="The LADRC ship autopilot FMU authors"
  copyright="Copyright (c) 2026 The LADRC ship autopilot FMU authors"
  license="MIT"
  generationTool="@GENERATION_TOOL@"
  generationDateAndTime="@GENERATION_DATE@"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="LadrcAutopilot"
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
    <Unit name="rad/s2"><BaseUnit s="-2" rad="1"/><DisplayUnit name="deg/s2" factor="57.29577951308232"/></Unit>
    <Unit name="1/s2"><BaseUnit s="-2"/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="1/rad"><BaseUnit rad="-1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>

  <TypeDefinitions>
    <SimpleType name="SteeringMode" description="How hard the autopilot works in waves (with waveFilter on); the calm-water turn is the same in every mode">
      <Enumeration>
        <Item name="economy" value="1" description="least rudder: wave observer LF bandwidth 0.05 rad/s"/>
        <Item name="normal" value="2" description="wave observer LF bandwidth 0.08 rad/s"/>
        <Item name="precise" value="3" description="tightest course: wave observer LF bandwidth 0.15 rad/s"/>
      </Enumeration>
    </SimpleType>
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
        <Rule variable="observerBandwidth" minExclusive="true"/>
        <Rule variable="controlBandwidth" minExclusive="true"/>
        <Rule variable="servoRateLimit" minExclusive="true"/>
        <Rule variable="servoGain" minExclusive="true"/>
        <Rule variable="steeringTimeConstant" minExclusive="true"/>
        <Rule variable="referenceDamping" minExclusive="true"/>
        <Rule variable="referenceNaturalFrequency" minExclusive="true"/>
        <Rule variable="rudderLimit" minExclusive="true"/>
        <Rule variable="headingMonitorLimit" minExclusive="true"/>
        <Rule variable="steeringGearRate" minExclusive="true"/>
        <Rule variable="offHeadingLimit" minExclusive="true"/>
        <Rule variable="rudderDirection" excluded="0"/>
        <Rule variable="shipGain" excluded="0"/>
        <Rule variable="shipTimeConstant" minExclusive="true"/>
        <Rule variable="convergenceTime" minExclusive="true"/>
        <Rule variable="wantedRudderRate" minExclusive="true"/>
        <Rule variable="turnRudderLimit" minExclusive="true"/>
        <Rule variable="waveBandEdge" minExclusive="true"/>
        <Rule variable="nominalSpeed" minExclusive="true"/>
        <Rule variable="turnRate" minExclusive="true"/>
        <Rule variable="turnRadius" minExclusive="true"/>
      </Rules>
    </Tool>
  </VendorAnnotations>

  <!-- Value references: Reals 0-2 and 64-66 inputs, 3-10 and 53-56 outputs, 11-31, 57
       and 67-68 parameters, 32-52 and 58-63 calculated parameters; Booleans 10-13
       inputs, 0-1, 7 and 14-16 outputs, 2 and 8 parameters, 3-6 and 9 calculated
       parameters; Integer 0 and Enumeration 1 parameters, Enumeration 2 output (each
       type is a separate namespace). The heading control system's variables (64 on,
       Booleans 10 on, Enumeration 2) are the connection contract both autopilots share.
       The calculated parameters are worked out in fmi2ExitInitializationMode (and
       previewed in initialization mode) from the parameters then, and stay fixed: the
       section 4 analysis is of the gains in use at initialization. Three loops are
       analysed: the paper's eq. 44 loop (observer fed with the demand u, steering
       machine lag 1/(T_E s + 1); closedLoopBandwidth to largestClosedLoopPoleRealPart,
       the model autoTune designs with), the loop as implemented (implemented*:
       observer fed with the measured rudder, servo-law actuator a/(s + a), a =
       servoRateLimit servoGain, continuous-time, linearized), and with waveFilter on
       the loop as implemented with the wave filter in it (waveFilter*: the wave observer
       and its measurement low-pass instead of the paper's observer, what steers in a
       seaway). The Real outputs are discrete: in Co-Simulation
       that is the standard's convention for a sampled-data system whose values change
       only at its sample instants, and they are held in between. -->
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="headingSetpoint" valueReference="0" causality="input" variability="continuous" description="Wanted heading phi_r, any representation within 1000 turns (e.g. [0, 2 pi), or unwrapped); a new value is reached the short way round">
      <Real unit="rad" displayUnit="deg" start="0" min="-6283.185307179586" max="6283.185307179586"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="heading" valueReference="1" causality="input" variability="continuous" description="Measured heading (gyrocompass), any representation within 1000 turns (wrapped or not); the observer unwraps it">
      <Real unit="rad" displayUnit="deg" start="0" min="-6283.185307179586" max="6283.185307179586"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="rudderAngle" valueReference="2" causality="input" variability="continuous" description="Measured actual rudder angle delta (within +-90 deg); fed to the observer, so saturation and rate limits of the steering gear need no anti-windup">
      <Real unit="rad" displayUnit="deg" start="0" min="-1.5707963267948966" max="1.5707963267948966"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="rudderCommand" valueReference="3" causality="output" variability="discrete" initial="calculated" description="Command delta_r to the steering machine, servo law eqs. 30-33; positive turns to increasing heading. May lead the rudder limit by up to steeringTimeConstant*servoRateLimit">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="rudderDemand" valueReference="4" causality="output" variability="discrete" initial="calculated" description="Rudder demand delta_d of the LADRC law (eq. 16), limited to +-rudderLimit">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="headingReference" valueReference="5" causality="output" variability="discrete" initial="calculated" description="Shaped desired heading phi_d of the reference model (eq. 45), wrapped to [0, 2 pi)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="headingReferenceRate" valueReference="6" causality="output" variability="discrete" initial="calculated" description="Rate phi_d' of the shaped desired heading">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="estimatedHeading" valueReference="7" causality="output" variability="discrete" initial="calculated" description="Heading estimate z1 the control law uses, wrapped to [0, 2 pi): the paper's observer (eqs. 14-15), or in a seaway with waveFilter on the wave observer's">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="estimatedYawRate" valueReference="8" causality="output" variability="discrete" initial="calculated" description="Yaw-rate estimate z2 the control law uses (the paper's observer, or in a seaway with waveFilter on the wave observer's)">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="estimatedDisturbance" valueReference="9" causality="output" variability="discrete" initial="calculated" description="Estimate z3 of the total disturbance f of eq. 13 (includes (b - b0) delta) the control law uses (the paper's observer, or in a seaway with waveFilter on the wave observer's)">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="headingError" valueReference="10" causality="output" variability="discrete" initial="calculated" description="Smallest signed angle heading - headingSetpoint, in [-pi, pi)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="rudderLimitReached" valueReference="0" causality="output" variability="discrete" initial="calculated" description="True while the rudder demand is clipped at +-rudderLimit (IMO A.342(IX) indication)">
      <Boolean/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="offHeadingAlarm" valueReference="1" causality="output" variability="discrete" initial="calculated" description="True when |heading - headingReference| (smallest angle) has exceeded offHeadingLimit for longer than offHeadingDelay">
      <Boolean/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="observerBandwidth" valueReference="11" causality="parameter" variability="tunable" description="Observer bandwidth wo; l1 = 3 wo, l2 = 3 wo^2, l3 = wo^3 (eq. 15)">
      <Real unit="rad/s" start="0.3" min="0" max="100"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="controlBandwidth" valueReference="12" causality="parameter" variability="tunable" description="Control bandwidth wc; kp = wc^2, kd = 2 wc (eq. 16; bound by eq. 29)">
      <Real unit="rad/s" start="0.04" min="0" max="10"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="controlGain" valueReference="13" causality="parameter" variability="tunable" description="Control gain estimate b0, about K/T of the ship, in rad/s2 of yaw acceleration per rad of rudder (eq. 13; at least 1e-9: the rudder demand divides by it)">
      <Real unit="1/s2" start="0.00065" min="1e-9" max="1"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="servoRateLimit" valueReference="14" causality="parameter" variability="tunable" description="Servo law k1: the largest rudder rate the autopilot asks for (eq. 32)">
      <Real unit="rad/s" displayUnit="deg/s" start="0.05" min="0" max="1"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="servoGain" valueReference="15" causality="parameter" variability="tunable" description="Servo law k2, slope of tanh (eq. 32, about 1/k1)">
      <Real unit="1/rad" start="20" min="0" max="10000"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="steeringTimeConstant" valueReference="16" causality="parameter" variability="tunable" description="Time constant T_E of the steering machine as the autopilot assumes it (eqs. 5, 31)">
      <Real unit="s" start="2.5" min="0" max="100"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="referenceDamping" valueReference="17" causality="parameter" variability="tunable" description="Relative damping xi of the setpoint reference model (eq. 45)">
      <Real start="1" min="0" max="10"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="referenceNaturalFrequency" valueReference="18" causality="parameter" variability="tunable" description="Natural frequency wn of the setpoint reference model (eq. 45)">
      <Real unit="rad/s" start="0.03" min="0" max="10"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="rudderLimit" valueReference="19" causality="parameter" variability="tunable" description="Limit of the rudder demand (with autoTune, at least turnRudderLimit)">
      <Real unit="rad" displayUnit="deg" start="0.6108652381980153" min="0" max="1.5707963267948966"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="samplePeriod" valueReference="20" causality="parameter" variability="fixed" description="Sample period of the discrete controller; samples at startTime + k samplePeriod, outputs held between samples">
      <Real unit="s" start="0.1" min="0.001" max="60"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="offHeadingLimit" valueReference="21" causality="parameter" variability="tunable" description="Off-heading alarm limit on |heading - headingReference|">
      <Real unit="rad" displayUnit="deg" start="0.17453292519943295" min="0" max="3.141592653589793"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="offHeadingDelay" valueReference="22" causality="parameter" variability="tunable" description="Time the heading must stay beyond offHeadingLimit before the alarm">
      <Real unit="s" start="20" min="0" max="3600"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="rudderDirection" valueReference="0" causality="parameter" variability="fixed" description="+1: positive rudder turns the hull to increasing heading (Nomoto K > 0); -1: to decreasing heading (K &lt; 0). Multiplies the measured rudder fed to the observer and the demand and command, so b0 stays > 0">
      <Integer start="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="autoTune" valueReference="2" causality="parameter" variability="fixed" description="Set observerBandwidth, controlBandwidth, controlGain, servoRateLimit and servoGain at initialization by the rules of section 5 from the nominal ship and the tuning parameters (see tuned*); fmi2Error at fmi2ExitInitializationMode, with the constraint that failed, if no gains meet them; with waveFilter on also if its gains leave the loop with the wave filter (waveFilter*) unstable or below minimumPhaseMargin or minimumGainMargin">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="shipGain" valueReference="23" causality="parameter" variability="fixed" description="Nomoto gain K of the nominal ship the autopilot is tuned and analysed for, in the hull's sign convention">
      <Real unit="1/s" start="0.0702" min="-10" max="10"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="shipTimeConstant" valueReference="24" causality="parameter" variability="fixed" description="Nomoto time constant T of the nominal ship">
      <Real unit="s" start="141.6738" min="0" max="100000"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="convergenceTime" valueReference="25" causality="parameter" variability="fixed" description="autoTune: wanted time to 98 % of a turn, 4 T1 = 8/wc (section 3.2)">
      <Real unit="s" start="200" min="0" max="100000"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="wantedRudderRate" valueReference="26" causality="parameter" variability="fixed" description="autoTune: largest rudder rate wanted, k1 (section 5 rule 1; k2 = 1/k1)">
      <Real unit="rad/s" displayUnit="deg/s" start="0.05235987755982989" min="0" max="1"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="turnRudderLimit" valueReference="27" causality="parameter" variability="fixed" description="Largest rudder angle wanted in a turn, delta_0 of eq. 29">
      <Real unit="rad" displayUnit="deg" start="0.3490658503988659" min="0" max="1.5707963267948966"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="designHeadingChange" valueReference="28" causality="parameter" variability="fixed" description="Heading change |phi_d - phi_0| of eq. 29; up to 5 deg counts as 0.09 rad">
      <Real unit="rad" displayUnit="deg" start="1" min="0" max="3.141592653589793"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="waveBandEdge" valueReference="29" causality="parameter" variability="fixed" description="autoTune: the closed-loop -3 dB bandwidth must stay below this (section 4.1: 0.33 rad/s for Hs up to 7 m)">
      <Real unit="rad/s" start="0.33" min="0" max="100"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="minimumGainMargin" valueReference="30" causality="parameter" variability="fixed" description="autoTune: smallest accepted gain margin, both ways (gainMargin at least this, lowerGainMargin at most its inverse)">
      <Real start="2" min="1" max="1000"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="minimumPhaseMargin" valueReference="31" causality="parameter" variability="fixed" description="autoTune: smallest accepted phase margin">
      <Real unit="rad" displayUnit="deg" start="0.4363323129985824" min="0" max="1.5707963267948966"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="closedLoopBandwidth" valueReference="32" causality="calculatedParameter" variability="fixed" initial="calculated" description="Highest frequency where |L/(1+L)| of eq. 38 is -3 dB (L = C Gp of eq. 44, corrected eq. 40, nominal ship; the paper's loop: observer fed with u, T_E lag)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="gainMargin" valueReference="33" causality="calculatedParameter" variability="fixed" initial="calculated" description="Upper gain margin of the paper's eq. 44 loop (observer fed with u, T_E lag; autoTune's design model): factor by which the loop gain, i.e. K, may grow before instability (0 when gainMarginExists is false). For the loop as implemented see implemented*">
      <Real/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="phaseCrossoverFrequency" valueReference="34" causality="calculatedParameter" variability="fixed" initial="calculated" description="Frequency of gainMargin, where L is real negative (0 when gainMarginExists is false)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="gainMarginExists" valueReference="3" causality="calculatedParameter" variability="fixed" initial="calculated" description="False when the closed loop is unstable, or when no phase crossover limits the gain (infinite gain margin; closedLoopStable tells which)">
      <Boolean/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="lowerGainMargin" valueReference="35" causality="calculatedParameter" variability="fixed" initial="calculated" description="Lower gain margin (&lt; 1) of the paper's eq. 44 loop: factor to which the loop gain, i.e. K, may fall before instability (the loop has a double integrator: conditionally stable); 0 when the gain may fall to zero or the closed loop is unstable">
      <Real/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="lowerPhaseCrossoverFrequency" valueReference="36" causality="calculatedParameter" variability="fixed" initial="calculated" description="Frequency of lowerGainMargin (0 when it is 0)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="phaseMargin" valueReference="37" causality="calculatedParameter" variability="fixed" initial="calculated" description="Smallest phase margin 180 deg + arg L over the gain crossovers of the paper's eq. 44 loop (observer fed with u, T_E lag; always exists; negative or meaningless when closedLoopStable is false)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="gainCrossoverFrequency" valueReference="38" causality="calculatedParameter" variability="fixed" initial="calculated" description="Frequency of phaseMargin, where |L| = 1">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="closedLoopStable" valueReference="4" causality="calculatedParameter" variability="fixed" initial="calculated" description="All poles of the paper's linear closed loop of section 4 (eq. 43; observer fed with u, T_E lag) lie in the open left half plane, and samplePeriod is short enough for that continuous analysis to hold (hold and one-sample delay, 1.5 samplePeriod, lag the phase at the gain crossover by less than the phase margin; false with a warning otherwise)">
      <Boolean/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="largestClosedLoopPoleRealPart" valueReference="39" causality="calculatedParameter" variability="fixed" initial="calculated" description="Largest real part of the closed-loop poles (&lt; 0 when stable; minus the slowest decay rate)">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="maxControlBandwidth" valueReference="40" causality="calculatedParameter" variability="fixed" initial="calculated" description="(wc)max = |2 K delta_0 / (phi_d - phi_0)| of eq. 29 for turnRudderLimit and designHeadingChange">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="tunedObserverBandwidth" valueReference="41" causality="calculatedParameter" variability="fixed" initial="calculated" description="Observer bandwidth wo in use: autoTune's choice, else observerBandwidth at initialization">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="tunedControlBandwidth" valueReference="42" causality="calculatedParameter" variability="fixed" initial="calculated" description="Control bandwidth wc in use: autoTune's min(8/convergenceTime, maxControlBandwidth), else controlBandwidth at initialization">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="tunedControlGain" valueReference="43" causality="calculatedParameter" variability="fixed" initial="calculated" description="Control gain b0 in use: autoTune's rudderDirection K/T, else controlGain at initialization">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="tunedServoRateLimit" valueReference="44" causality="calculatedParameter" variability="fixed" initial="calculated" description="Servo law k1 in use: autoTune's wantedRudderRate, else servoRateLimit at initialization">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="tunedServoGain" valueReference="45" causality="calculatedParameter" variability="fixed" initial="calculated" description="Servo law k2 in use: autoTune's 1/k1, else servoGain at initialization">
      <Real unit="1/rad"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="implementedPhaseMargin" valueReference="46" causality="calculatedParameter" variability="fixed" initial="calculated" description="Phase margin of the loop as implemented: observer fed with the measured rudder, servo-law actuator a/(s+a), a = k1 k2, continuous-time, linearized, broken at the rudder demand delta_d: the smallest 180 deg + arg L_u over its gain crossovers (negative or meaningless when implementedClosedLoopStable is false)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="implementedGainCrossoverFrequency" valueReference="47" causality="calculatedParameter" variability="fixed" initial="calculated" description="Frequency of implementedPhaseMargin, where |L_u| = 1">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="implementedGainMargin" valueReference="48" causality="calculatedParameter" variability="fixed" initial="calculated" description="Upper gain margin of the loop as implemented: observer fed with the measured rudder, servo-law actuator a/(s+a), a = k1 k2, continuous-time, linearized, broken at the rudder demand: factor by which the actuator gain (rudder per demand, seen by ship and observer) may grow before instability (0 when implementedGainMarginExists is false)">
      <Real/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="implementedGainMarginExists" valueReference="5" causality="calculatedParameter" variability="fixed" initial="calculated" description="False when the implemented closed loop is unstable, or when no phase crossover of L_u limits the gain (infinite gain margin; implementedClosedLoopStable tells which)">
      <Boolean/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="implementedLowerGainMargin" valueReference="49" causality="calculatedParameter" variability="fixed" initial="calculated" description="Lower gain margin (&lt; 1) of the loop as implemented: observer fed with the measured rudder, servo-law actuator a/(s+a), a = k1 k2, continuous-time, linearized, broken at the rudder demand: factor to which the actuator gain may fall before instability; 0 when it may fall to zero or the closed loop is unstable">
      <Real/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="implementedShipGainMargin" valueReference="50" causality="calculatedParameter" variability="fixed" initial="calculated" description="Factor by which the ship's K may grow before the loop as implemented: observer fed with the measured rudder, servo-law actuator a/(s+a), a = k1 k2, continuous-time, linearized goes unstable (its gain margin broken at the heading measurement, where L is proportional to K); 0 when K may grow without bound or the closed loop is unstable">
      <Real/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="implementedLowerShipGainMargin" valueReference="51" causality="calculatedParameter" variability="fixed" initial="calculated" description="Factor (&lt; 1) to which the ship's K may fall before the loop as implemented: observer fed with the measured rudder, servo-law actuator a/(s+a), a = k1 k2, continuous-time, linearized goes unstable (lower gain margin broken at the heading measurement); 0 when K may fall to zero or the closed loop is unstable">
      <Real/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="implementedClosedLoopStable" valueReference="6" causality="calculatedParameter" variability="fixed" initial="calculated" description="All poles of the loop as implemented: observer fed with the measured rudder, servo-law actuator a/(s+a), a = k1 k2, continuous-time, linearized lie in the open left half plane, and samplePeriod is short enough for that continuous analysis to hold (as for closedLoopStable, at both break points)">
      <Boolean/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="implementedLargestClosedLoopPoleRealPart" valueReference="52" causality="calculatedParameter" variability="fixed" initial="calculated" description="Largest real part of the closed-loop poles of the loop as implemented: observer fed with the measured rudder, servo-law actuator a/(s+a), a = k1 k2, continuous-time, linearized (&lt; 0 when stable)">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="estimatedWaveFrequency" valueReference="53" causality="output" variability="discrete" initial="calculated" description="Wave peak (encounter) frequency at the wave filter's notch: waveFrequency when given, else the online estimate from the measured heading (held during turns and in calm water, range 0.3-1.3 rad/s, 0.6 rad/s until the first estimate); 0 with waveFilter off">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="estimatedWaveHeading" valueReference="54" causality="output" variability="discrete" initial="calculated" description="Wave-frequency heading the wave filter takes out: the measured heading less estimatedLowFrequencyHeading (0 with waveFilter off)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="estimatedLowFrequencyHeading" valueReference="55" causality="output" variability="discrete" initial="calculated" description="Low-frequency heading estimate z1 the control law uses, wrapped to [0, 2 pi): without the first-order wave motion in a seaway with waveFilter on (in calm water, and with waveFilter off, the paper's observer's, which follows part of any wave motion)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="rudderTravel" valueReference="56" causality="output" variability="discrete" initial="calculated" description="Accumulated |d delta| of the measured rudder angle over the samples since the start">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="rudderRateLimited" valueReference="7" causality="output" variability="discrete" initial="calculated" description="True at a sample where the servo law asks for its largest rudder rate k1 (at least 95 % of servoRateLimit)">
      <Boolean/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="waveFilter" valueReference="8" causality="parameter" variability="fixed" description="Wave filter on: the extended state observer also models the first-order wave heading (at estimatedWaveFrequency) and sees the heading through a 0.12 rad/s low-pass it models too, with the steering mode's LF bandwidth; off: the paper's controller (observerBandwidth, no filter). Needs samplePeriod of at most about 2 s (the wave band must be below the Nyquist frequency of 1 s blocks): with a longer period the filter never engages and the paper's controller steers">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="waveFrequency" valueReference="57" causality="parameter" variability="fixed" description="Wave peak (encounter) frequency of the notch; 0 = estimate it online from the measured heading">
      <Real unit="rad/s" start="0" min="0" max="3"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="steeringMode" valueReference="1" causality="parameter" variability="tunable" description="economy, normal or precise: the LF observer bandwidth behind the wave filter (no effect with waveFilter off)">
      <Enumeration declaredType="SteeringMode" start="2"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="waveFilterPhaseMargin" valueReference="58" causality="calculatedParameter" variability="fixed" initial="calculated" description="Phase margin of the loop as implemented with the wave filter in it (waveFilter on; what steers in a seaway): wave observer with its measurement low-pass, continuous-time with the continuous observer gain at the sampled observer's error poles, fed with the measured rudder, servo-law actuator a/(s+a), a = k1 k2, linearized, around the nominal ship, for the steering mode at initialization and waveFilterAnalysisFrequency, broken at the rudder demand: the smallest 180 deg + arg L over its gain crossovers (negative or meaningless when waveFilterClosedLoopStable is false; 0 with waveFilter off)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="waveFilterGainCrossoverFrequency" valueReference="59" causality="calculatedParameter" variability="fixed" initial="calculated" description="Frequency of waveFilterPhaseMargin, where |L| = 1 (0 with waveFilter off)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="waveFilterGainMargin" valueReference="60" causality="calculatedParameter" variability="fixed" initial="calculated" description="Upper gain margin of the loop as implemented with the wave filter in it (waveFilter on; what steers in a seaway): wave observer with its measurement low-pass, continuous-time with the continuous observer gain at the sampled observer's error poles, fed with the measured rudder, servo-law actuator a/(s+a), a = k1 k2, linearized, around the nominal ship, for the steering mode at initialization and waveFilterAnalysisFrequency, broken at the rudder demand: factor by which the actuator gain (rudder per demand, seen by ship and observer) may grow before instability; 0 when it may grow without bound, when the closed loop is unstable, or with waveFilter off">
      <Real/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="waveFilterLowerGainMargin" valueReference="61" causality="calculatedParameter" variability="fixed" initial="calculated" description="Lower gain margin (&lt; 1) of the loop as implemented with the wave filter in it (waveFilter on; what steers in a seaway): wave observer with its measurement low-pass, continuous-time with the continuous observer gain at the sampled observer's error poles, fed with the measured rudder, servo-law actuator a/(s+a), a = k1 k2, linearized, around the nominal ship, for the steering mode at initialization and waveFilterAnalysisFrequency, broken at the rudder demand: factor to which the actuator gain may fall before instability; 0 when it may fall to zero, when the closed loop is unstable, or with waveFilter off">
      <Real/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="waveFilterClosedLoopStable" valueReference="9" causality="calculatedParameter" variability="fixed" initial="calculated" description="All eigenvalues of the closed-loop state matrix of the loop as implemented with the wave filter in it (waveFilter on; what steers in a seaway): wave observer with its measurement low-pass, continuous-time with the continuous observer gain at the sampled observer's error poles, fed with the measured rudder, servo-law actuator a/(s+a), a = k1 k2, linearized, around the nominal ship, for the steering mode at initialization and waveFilterAnalysisFrequency lie in the open left half plane, and samplePeriod is short enough for that continuous analysis to hold (as for closedLoopStable, with the filter's extra half sample: 2 samplePeriod of delay); false with waveFilter off">
      <Boolean/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="waveFilterLargestClosedLoopPoleRealPart" valueReference="62" causality="calculatedParameter" variability="fixed" initial="calculated" description="Largest real part of the closed-loop poles of the loop as implemented with the wave filter in it (waveFilter on; what steers in a seaway): wave observer with its measurement low-pass, continuous-time with the continuous observer gain at the sampled observer's error poles, fed with the measured rudder, servo-law actuator a/(s+a), a = k1 k2, linearized, around the nominal ship, for the steering mode at initialization and waveFilterAnalysisFrequency (&lt; 0 when stable; 0 with waveFilter off)">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="waveFilterAnalysisFrequency" valueReference="63" causality="calculatedParameter" variability="fixed" initial="calculated" description="Wave frequency w0 of the wave observer in the waveFilter* analysis: waveFrequency when given, else the online estimator's starting value 0.6 rad/s (the estimate moves while the autopilot runs; the analysis does not follow it); 0 with waveFilter off">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="secondHeading" valueReference="64" causality="input" variability="continuous" description="An independent second heading source (second gyrocompass, magnetic or GNSS compass), any range; used while secondHeadingValid">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="rateOfTurn" valueReference="65" causality="input" variability="continuous" description="A rate-of-turn sensor, positive to increasing heading; used while rateOfTurnValid (dead reckoning when no heading is valid, and a witness of a frozen heading)">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="manualRudderCommand" valueReference="66" causality="input" variability="continuous" description="The helm's (follow-up) order while autopilotEngaged is false; rudderCommand is this order limited to +-rudderLimit">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="headingMonitorLimit" valueReference="67" causality="parameter" variability="tunable" description="Heading monitor limit (ISO 11674 4.3.2): headingMonitorAlarm when heading and secondHeading disagree by more than this for 0.5 s; widened during a turn by 2 s times the rate of turn">
      <Real unit="rad" displayUnit="deg" start="0.08726646259971647" min="0" max="0.5235987755982988"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="steeringGearRate" valueReference="68" causality="parameter" variability="tunable" description="The slowest rate the steering gear is expected to keep (SOLAS II-1/29: 35 deg to 30 deg the other side in 28 s, 2.32 deg/s): steeringFailureAlarm when the rudder lags a gear of this rate by more than 5 deg for 4 s (46 CFR 113.43-3)">
      <Real unit="rad/s" displayUnit="deg/s" start="0.040516571921296936" min="0" max="1"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="headingValid" valueReference="10" causality="input" variability="discrete" description="Status flag of heading (NMEA THS mode A, HDT valid); false: the heading is ignored, whatever value it carries">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="secondHeadingValid" valueReference="11" causality="input" variability="discrete" description="Status flag of secondHeading; false (the start): no second source">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="rateOfTurnValid" valueReference="12" causality="input" variability="discrete" description="Status flag of rateOfTurn; false (the start): no rate-of-turn sensor">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="autopilotEngaged" valueReference="13" causality="input" variability="discrete" description="True: the autopilot steers; false: manual steering (rudderCommand follows manualRudderCommand) while the autopilot tracks the ship, so that engaging again is bumpless">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="headingSensorAlarm" valueReference="14" causality="output" variability="discrete" initial="calculated" description="The primary heading is not in use: flagged invalid, frozen (its value stands still while the ship moves), or implausible (it jumped away from the autopilot's prediction)">
      <Boolean/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="headingMonitorAlarm" valueReference="15" causality="output" variability="discrete" initial="calculated" description="heading and secondHeading, both flagged valid, disagree by more than headingMonitorLimit (widened during a turn) for 0.5 s">
      <Boolean/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="steeringFailureAlarm" valueReference="16" causality="output" variability="discrete" initial="calculated" description="The rudder does not follow the order: it lags a steering gear of steeringGearRate by more than 5 deg for longer than 4 s">
      <Boolean/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="headingSource" valueReference="2" causality="output" variability="discrete" initial="calculated" description="The heading steered on: primary, second, deadReckoning (on rateOfTurn from the last heading) or none (the rudder holds its mean order of the last minute)">
      <Enumeration declaredType="HeadingSource"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="shipSpeed" valueReference="69" causality="input" variability="continuous" description="The ship's speed through the water U (connect the hull's speed): the design is scheduled on it by the Nomoto scaling (K and the frequencies times U / nominalSpeed, b0 times its square, within 0.25 to 2), and the radius mode turns at U / turnRadius. 0 or below (the start: no speed log connected): the nominal design">
      <Real unit="m/s" start="0" min="-50" max="50"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="nominalSpeed" valueReference="70" causality="parameter" variability="fixed" description="The speed U0 at which the design was given (shipGain and shipTimeConstant, controlGain and the bandwidths). Default: 6.945 m/s, the default loading condition's speed in Table 5">
      <Real unit="m/s" start="6.945" min="0" max="50"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="turnRate" valueReference="71" causality="parameter" variability="tunable" description="The rate of turn of the rateOfTurn mode (default 10 deg/min); cut to what the design ship turns at with 64 % of rudderLimit">
      <Real unit="rad/s" displayUnit="deg/min" start="0.0029088820866572155" min="0" max="0.14544410433286079"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="turnRadius" valueReference="72" causality="parameter" variability="tunable" description="The radius of the radius mode (default 1 nautical mile): the turn rate is shipSpeed / turnRadius at each sample">
      <Real unit="m" start="1852" min="0" max="37040"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="turnMode" valueReference="3" causality="parameter" variability="tunable" description="How a new headingSetpoint is reached: heading (the reference model, eq. 45), rateOfTurn (at turnRate) or radius (along turnRadius); in the two turn modes the rate ramps in and out and the desired heading lands on the setpoint without overshoot">
      <Enumeration declaredType="TurnMode" start="1"/>
    </ScalarVariable>
  </ModelVariables>

  <!-- Outputs are computed only at the controller's sample instants, inside fmi2DoStep,
       and held between samples: setting an input without a doStep never changes an
       output. So no output depends directly on an input (dependencies=""), which is
       what the standard asks for Co-Simulation. The initial values (InitialUnknowns) are
       computed in fmi2ExitInitializationMode from all inputs and parameters, as the
       first sample would compute them; so are the calculated parameters. -->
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
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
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
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
