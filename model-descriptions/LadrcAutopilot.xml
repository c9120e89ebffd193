<?xml version="1.0" encoding="UTF-8"?>
<!-- LadrcAutopilot: the one declaration of the autopilot FMU's interface (see
     model-descriptions/README.md). The build expands it, with the shared parts it
     includes and the ModelStructure derived, into the FMI 2.0 template and from that the
     FMI 3.0 description; the export layer reads the variable table and start values
     from the template, and build-fmu fills in the three @...@ placeholders. Keep min/max
     on the variables (not on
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
        <Rule variable="offHeadingLimit" minExclusive="true"/>
        <Rule variable="rudderDirection" excluded="0"/>
        <Rule variable="shipGain" excluded="0"/>
        <Rule variable="shipTimeConstant" minExclusive="true"/>
        <Rule variable="convergenceTime" minExclusive="true"/>
        <Rule variable="wantedRudderRate" minExclusive="true"/>
        <Rule variable="turnRudderLimit" minExclusive="true"/>
        <Rule variable="waveBandEdge" minExclusive="true"/>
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
    <Include part="AutopilotContract" firstReal="0"/>
    <ScalarVariable name="rudderDemand" valueReference="4" causality="output" variability="discrete" initial="calculated" description="Rudder demand delta_d of the LADRC law (eq. 16), limited to +-rudderLimit">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="headingReference" valueReference="5" causality="output" variability="discrete" initial="calculated" description="Shaped desired heading phi_d of the reference model (eq. 45), wrapped to [0, 2 pi)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="headingReferenceRate" valueReference="6" causality="output" variability="discrete" initial="calculated" description="Rate phi_d' of the shaped desired heading">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="estimatedHeading" valueReference="7" causality="output" variability="discrete" initial="calculated" description="Heading estimate z1 the control law uses, wrapped to [0, 2 pi): the paper's observer (eqs. 14-15), or in a seaway with waveFilter on the wave observer's">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="estimatedYawRate" valueReference="8" causality="output" variability="discrete" initial="calculated" description="Yaw-rate estimate z2 the control law uses (the paper's observer, or in a seaway with waveFilter on the wave observer's)">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="estimatedDisturbance" valueReference="9" causality="output" variability="discrete" initial="calculated" description="Estimate z3 of the total disturbance f of eq. 13 (includes (b - b0) delta) the control law uses (the paper's observer, or in a seaway with waveFilter on the wave observer's)">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="headingError" valueReference="10" causality="output" variability="discrete" initial="calculated" description="Smallest signed angle heading - headingSetpoint, in [-pi, pi)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="rudderLimitReached" valueReference="0" causality="output" variability="discrete" initial="calculated" description="True while the rudder demand is clipped at +-rudderLimit (IMO A.342(IX) indication)">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="offHeadingAlarm" valueReference="1" causality="output" variability="discrete" initial="calculated" description="True when |heading - headingReference| (smallest angle) has exceeded offHeadingLimit for longer than offHeadingDelay">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="observerBandwidth" valueReference="11" causality="parameter" variability="tunable" description="Observer bandwidth wo; l1 = 3 wo, l2 = 3 wo^2, l3 = wo^3 (eq. 15)">
      <Real unit="rad/s" start="0.3" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="controlBandwidth" valueReference="12" causality="parameter" variability="tunable" description="Control bandwidth wc; kp = wc^2, kd = 2 wc (eq. 16; bound by eq. 29)">
      <Real unit="rad/s" start="0.04" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="controlGain" valueReference="13" causality="parameter" variability="tunable" description="Control gain estimate b0, about K/T of the ship, in rad/s2 of yaw acceleration per rad of rudder (eq. 13; at least 1e-9: the rudder demand divides by it)">
      <Real unit="1/s2" start="0.00065" min="1e-9" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="servoRateLimit" valueReference="14" causality="parameter" variability="tunable" description="Servo law k1: the largest rudder rate the autopilot asks for (eq. 32)">
      <Real unit="rad/s" displayUnit="deg/s" start="0.05" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="servoGain" valueReference="15" causality="parameter" variability="tunable" description="Servo law k2, slope of tanh (eq. 32, about 1/k1)">
      <Real unit="1/rad" start="20" min="0" max="10000"/>
    </ScalarVariable>
    <ScalarVariable name="steeringTimeConstant" valueReference="16" causality="parameter" variability="tunable" description="Time constant T_E of the steering machine as the autopilot assumes it (eqs. 5, 31)">
      <Real unit="s" start="2.5" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="referenceDamping" valueReference="17" causality="parameter" variability="tunable" description="Relative damping xi of the setpoint reference model (eq. 45)">
      <Real start="1" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="referenceNaturalFrequency" valueReference="18" causality="parameter" variability="tunable" description="Natural frequency wn of the setpoint reference model (eq. 45)">
      <Real unit="rad/s" start="0.03" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="rudderLimit" valueReference="19" causality="parameter" variability="tunable" description="Limit of the rudder demand (with autoTune, at least turnRudderLimit)">
      <Real unit="rad" displayUnit="deg" start="0.6108652381980153" min="0" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="samplePeriod" valueReference="20" causality="parameter" variability="fixed" description="Sample period of the discrete controller; samples at startTime + k samplePeriod, outputs held between samples">
      <Real unit="s" start="0.1" min="0.001" max="60"/>
    </ScalarVariable>
    <ScalarVariable name="offHeadingLimit" valueReference="21" causality="parameter" variability="tunable" description="Off-heading alarm limit on |heading - headingReference|">
      <Real unit="rad" displayUnit="deg" start="0.17453292519943295" min="0" max="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="offHeadingDelay" valueReference="22" causality="parameter" variability="tunable" description="Time the heading must stay beyond offHeadingLimit before the alarm">
      <Real unit="s" start="20" min="0" max="3600"/>
    </ScalarVariable>
    <ScalarVariable name="rudderDirection" valueReference="0" causality="parameter" variability="fixed" description="+1: positive rudder turns the hull to increasing heading (Nomoto K > 0); -1: to decreasing heading (K &lt; 0). Multiplies the measured rudder fed to the observer and the demand and command, so b0 stays > 0">
      <Integer start="1" min="-1" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="autoTune" valueReference="2" causality="parameter" variability="fixed" description="Set observerBandwidth, controlBandwidth, controlGain, servoRateLimit and servoGain at initialization by the rules of section 5 from the nominal ship and the tuning parameters (see tuned*); fmi2Error at fmi2ExitInitializationMode, with the constraint that failed, if no gains meet them; with waveFilter on also if its gains leave the loop with the wave filter (waveFilter*) unstable or below minimumPhaseMargin or minimumGainMargin">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="shipGain" valueReference="23" causality="parameter" variability="fixed" description="Nomoto gain K of the nominal ship the autopilot is tuned and analysed for, in the hull's sign convention">
      <Real unit="1/s" start="0.0702" min="-10" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="shipTimeConstant" valueReference="24" causality="parameter" variability="fixed" description="Nomoto time constant T of the nominal ship">
      <Real unit="s" start="141.6738" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="convergenceTime" valueReference="25" causality="parameter" variability="fixed" description="autoTune: wanted time to 98 % of a turn, 4 T1 = 8/wc (section 3.2)">
      <Real unit="s" start="200" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="wantedRudderRate" valueReference="26" causality="parameter" variability="fixed" description="autoTune: largest rudder rate wanted, k1 (section 5 rule 1; k2 = 1/k1)">
      <Real unit="rad/s" displayUnit="deg/s" start="0.05235987755982989" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="turnRudderLimit" valueReference="27" causality="parameter" variability="fixed" description="Largest rudder angle wanted in a turn, delta_0 of eq. 29">
      <Real unit="rad" displayUnit="deg" start="0.3490658503988659" min="0" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="designHeadingChange" valueReference="28" causality="parameter" variability="fixed" description="Heading change |phi_d - phi_0| of eq. 29; up to 5 deg counts as 0.09 rad">
      <Real unit="rad" displayUnit="deg" start="1" min="0" max="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="waveBandEdge" valueReference="29" causality="parameter" variability="fixed" description="autoTune: the closed-loop -3 dB bandwidth must stay below this (section 4.1: 0.33 rad/s for Hs up to 7 m)">
      <Real unit="rad/s" start="0.33" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="minimumGainMargin" valueReference="30" causality="parameter" variability="fixed" description="autoTune: smallest accepted gain margin, both ways (gainMargin at least this, lowerGainMargin at most its inverse)">
      <Real start="2" min="1" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="minimumPhaseMargin" valueReference="31" causality="parameter" variability="fixed" description="autoTune: smallest accepted phase margin">
      <Real unit="rad" displayUnit="deg" start="0.4363323129985824" min="0" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="closedLoopBandwidth" valueReference="32" causality="calculatedParameter" variability="fixed" initial="calculated" description="Highest frequency where |L/(1+L)| of eq. 38 is -3 dB (L = C Gp of eq. 44, corrected eq. 40, nominal ship; the paper's loop: observer fed with u, T_E lag)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="gainMargin" valueReference="33" causality="calculatedParameter" variability="fixed" initial="calculated" description="Upper gain margin of the paper's eq. 44 loop (observer fed with u, T_E lag; autoTune's design model): factor by which the loop gain, i.e. K, may grow before instability (0 when gainMarginExists is false). For the loop as implemented see implemented*">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="phaseCrossoverFrequency" valueReference="34" causality="calculatedParameter" variability="fixed" initial="calculated" description="Frequency of gainMargin, where L is real negative (0 when gainMarginExists is false)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="gainMarginExists" valueReference="3" causality="calculatedParameter" variability="fixed" initial="calculated" description="False when the closed loop is unstable, or when no phase crossover limits the gain (infinite gain margin; closedLoopStable tells which)">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="lowerGainMargin" valueReference="35" causality="calculatedParameter" variability="fixed" initial="calculated" description="Lower gain margin (&lt; 1) of the paper's eq. 44 loop: factor to which the loop gain, i.e. K, may fall before instability (the loop has a double integrator: conditionally stable); 0 when the gain may fall to zero or the closed loop is unstable">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="lowerPhaseCrossoverFrequency" valueReference="36" causality="calculatedParameter" variability="fixed" initial="calculated" description="Frequency of lowerGainMargin (0 when it is 0)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="phaseMargin" valueReference="37" causality="calculatedParameter" variability="fixed" initial="calculated" description="Smallest phase margin 180 deg + arg L over the gain crossovers of the paper's eq. 44 loop (observer fed with u, T_E lag; always exists; negative or meaningless when closedLoopStable is false)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="gainCrossoverFrequency" valueReference="38" causality="calculatedParameter" variability="fixed" initial="calculated" description="Frequency of phaseMargin, where |L| = 1">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="closedLoopStable" valueReference="4" causality="calculatedParameter" variability="fixed" initial="calculated" description="All poles of the paper's linear closed loop of section 4 (eq. 43; observer fed with u, T_E lag) lie in the open left half plane, and samplePeriod is short enough for that continuous analysis to hold (hold and one-sample delay, 1.5 samplePeriod, lag the phase at the gain crossover by less than the phase margin; false with a warning otherwise)">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="largestClosedLoopPoleRealPart" valueReference="39" causality="calculatedParameter" variability="fixed" initial="calculated" description="Largest real part of the closed-loop poles (&lt; 0 when stable; minus the slowest decay rate)">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="maxControlBandwidth" valueReference="40" causality="calculatedParameter" variability="fixed" initial="calculated" description="(wc)max = |2 K delta_0 / (phi_d - phi_0)| of eq. 29 for turnRudderLimit and designHeadingChange">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="tunedObserverBandwidth" valueReference="41" causality="calculatedParameter" variability="fixed" initial="calculated" description="Observer bandwidth wo in use: autoTune's choice, else observerBandwidth at initialization">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="tunedControlBandwidth" valueReference="42" causality="calculatedParameter" variability="fixed" initial="calculated" description="Control bandwidth wc in use: autoTune's min(8/convergenceTime, maxControlBandwidth), else controlBandwidth at initialization">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="tunedControlGain" valueReference="43" causality="calculatedParameter" variability="fixed" initial="calculated" description="Control gain b0 in use: autoTune's rudderDirection K/T, else controlGain at initialization">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="tunedServoRateLimit" valueReference="44" causality="calculatedParameter" variability="fixed" initial="calculated" description="Servo law k1 in use: autoTune's wantedRudderRate, else servoRateLimit at initialization">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="tunedServoGain" valueReference="45" causality="calculatedParameter" variability="fixed" initial="calculated" description="Servo law k2 in use: autoTune's 1/k1, else servoGain at initialization">
      <Real unit="1/rad"/>
    </ScalarVariable>
    <ScalarVariable name="implementedPhaseMargin" valueReference="46" causality="calculatedParameter" variability="fixed" initial="calculated" description="Phase margin of the loop as implemented: observer fed with the measured rudder, servo-law actuator a/(s+a), a = k1 k2, continuous-time, linearized, broken at the rudder demand delta_d: the smallest 180 deg + arg L_u over its gain crossovers (negative or meaningless when implementedClosedLoopStable is false)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="implementedGainCrossoverFrequency" valueReference="47" causality="calculatedParameter" variability="fixed" initial="calculated" description="Frequency of implementedPhaseMargin, where |L_u| = 1">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="implementedGainMargin" valueReference="48" causality="calculatedParameter" variability="fixed" initial="calculated" description="Upper gain margin of the loop as implemented: observer fed with the measured rudder, servo-law actuator a/(s+a), a = k1 k2, continuous-time, linearized, broken at the rudder demand: factor by which the actuator gain (rudder per demand, seen by ship and observer) may grow before instability (0 when implementedGainMarginExists is false)">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="implementedGainMarginExists" valueReference="5" causality="calculatedParameter" variability="fixed" initial="calculated" description="False when the implemented closed loop is unstable, or when no phase crossover of L_u limits the gain (infinite gain margin; implementedClosedLoopStable tells which)">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="implementedLowerGainMargin" valueReference="49" causality="calculatedParameter" variability="fixed" initial="calculated" description="Lower gain margin (&lt; 1) of the loop as implemented: observer fed with the measured rudder, servo-law actuator a/(s+a), a = k1 k2, continuous-time, linearized, broken at the rudder demand: factor to which the actuator gain may fall before instability; 0 when it may fall to zero or the closed loop is unstable">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="implementedShipGainMargin" valueReference="50" causality="calculatedParameter" variability="fixed" initial="calculated" description="Factor by which the ship's K may grow before the loop as implemented: observer fed with the measured rudder, servo-law actuator a/(s+a), a = k1 k2, continuous-time, linearized goes unstable (its gain margin broken at the heading measurement, where L is proportional to K); 0 when K may grow without bound or the closed loop is unstable">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="implementedLowerShipGainMargin" valueReference="51" causality="calculatedParameter" variability="fixed" initial="calculated" description="Factor (&lt; 1) to which the ship's K may fall before the loop as implemented: observer fed with the measured rudder, servo-law actuator a/(s+a), a = k1 k2, continuous-time, linearized goes unstable (lower gain margin broken at the heading measurement); 0 when K may fall to zero or the closed loop is unstable">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="implementedClosedLoopStable" valueReference="6" causality="calculatedParameter" variability="fixed" initial="calculated" description="All poles of the loop as implemented: observer fed with the measured rudder, servo-law actuator a/(s+a), a = k1 k2, continuous-time, linearized lie in the open left half plane, and samplePeriod is short enough for that continuous analysis to hold (as for closedLoopStable, at both break points)">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="implementedLargestClosedLoopPoleRealPart" valueReference="52" causality="calculatedParameter" variability="fixed" initial="calculated" description="Largest real part of the closed-loop poles of the loop as implemented: observer fed with the measured rudder, servo-law actuator a/(s+a), a = k1 k2, continuous-time, linearized (&lt; 0 when stable)">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="estimatedWaveFrequency" valueReference="53" causality="output" variability="discrete" initial="calculated" description="Wave peak (encounter) frequency at the wave filter's notch: waveFrequency when given, else the online estimate from the measured heading (held during turns and in calm water, range 0.3-1.3 rad/s, 0.6 rad/s until the first estimate); 0 with waveFilter off">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="estimatedWaveHeading" valueReference="54" causality="output" variability="discrete" initial="calculated" description="Wave-frequency heading the wave filter takes out: the measured heading less estimatedLowFrequencyHeading (0 with waveFilter off)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="estimatedLowFrequencyHeading" valueReference="55" causality="output" variability="discrete" initial="calculated" description="Low-frequency heading estimate z1 the control law uses, wrapped to [0, 2 pi): without the first-order wave motion in a seaway with waveFilter on (in calm water, and with waveFilter off, the paper's observer's, which follows part of any wave motion)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="rudderTravel" valueReference="56" causality="output" variability="discrete" initial="calculated" description="Accumulated |d delta| of the measured rudder angle over the samples since the start">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="rudderRateLimited" valueReference="7" causality="output" variability="discrete" initial="calculated" description="True at a sample where the servo law asks for its largest rudder rate k1 (at least 95 % of servoRateLimit)">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="waveFilter" valueReference="8" causality="parameter" variability="fixed" description="Wave filter on: the extended state observer also models the first-order wave heading (at estimatedWaveFrequency) and sees the heading through a 0.12 rad/s low-pass it models too, with the steering mode's LF bandwidth; off: the paper's controller (observerBandwidth, no filter). Needs samplePeriod of at most about 2 s (the wave band must be below the Nyquist frequency of 1 s blocks): with a longer period the filter never engages and the paper's controller steers">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="waveFrequency" valueReference="57" causality="parameter" variability="fixed" description="Wave peak (encounter) frequency of the notch; 0 = estimate it online from the measured heading">
      <Real unit="rad/s" start="0" min="0" max="3"/>
    </ScalarVariable>
    <ScalarVariable name="steeringMode" valueReference="1" causality="parameter" variability="tunable" description="economy, normal or precise: the LF observer bandwidth behind the wave filter (no effect with waveFilter off)">
      <Enumeration declaredType="SteeringMode" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="waveFilterPhaseMargin" valueReference="58" causality="calculatedParameter" variability="fixed" initial="calculated" description="Phase margin of the loop as implemented with the wave filter in it (waveFilter on; what steers in a seaway): wave observer with its measurement low-pass, continuous-time with the continuous observer gain at the sampled observer's error poles, fed with the measured rudder, servo-law actuator a/(s+a), a = k1 k2, linearized, around the nominal ship, for the steering mode at initialization and waveFilterAnalysisFrequency, broken at the rudder demand: the smallest 180 deg + arg L over its gain crossovers (negative or meaningless when waveFilterClosedLoopStable is false; 0 with waveFilter off)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="waveFilterGainCrossoverFrequency" valueReference="59" causality="calculatedParameter" variability="fixed" initial="calculated" description="Frequency of waveFilterPhaseMargin, where |L| = 1 (0 with waveFilter off)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="waveFilterGainMargin" valueReference="60" causality="calculatedParameter" variability="fixed" initial="calculated" description="Upper gain margin of the loop as implemented with the wave filter in it (waveFilter on; what steers in a seaway): wave observer with its measurement low-pass, continuous-time with the continuous observer gain at the sampled observer's error poles, fed with the measured rudder, servo-law actuator a/(s+a), a = k1 k2, linearized, around the nominal ship, for the steering mode at initialization and waveFilterAnalysisFrequency, broken at the rudder demand: factor by which the actuator gain (rudder per demand, seen by ship and observer) may grow before instability; 0 when it may grow without bound, when the closed loop is unstable, or with waveFilter off">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="waveFilterLowerGainMargin" valueReference="61" causality="calculatedParameter" variability="fixed" initial="calculated" description="Lower gain margin (&lt; 1) of the loop as implemented with the wave filter in it (waveFilter on; what steers in a seaway): wave observer with its measurement low-pass, continuous-time with the continuous observer gain at the sampled observer's error poles, fed with the measured rudder, servo-law actuator a/(s+a), a = k1 k2, linearized, around the nominal ship, for the steering mode at initialization and waveFilterAnalysisFrequency, broken at the rudder demand: factor to which the actuator gain may fall before instability; 0 when it may fall to zero, when the closed loop is unstable, or with waveFilter off">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="waveFilterClosedLoopStable" valueReference="9" causality="calculatedParameter" variability="fixed" initial="calculated" description="All eigenvalues of the closed-loop state matrix of the loop as implemented with the wave filter in it (waveFilter on; what steers in a seaway): wave observer with its measurement low-pass, continuous-time with the continuous observer gain at the sampled observer's error poles, fed with the measured rudder, servo-law actuator a/(s+a), a = k1 k2, linearized, around the nominal ship, for the steering mode at initialization and waveFilterAnalysisFrequency lie in the open left half plane, and samplePeriod is short enough for that continuous analysis to hold (as for closedLoopStable, with the filter's extra half sample: 2 samplePeriod of delay); false with waveFilter off">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="waveFilterLargestClosedLoopPoleRealPart" valueReference="62" causality="calculatedParameter" variability="fixed" initial="calculated" description="Largest real part of the closed-loop poles of the loop as implemented with the wave filter in it (waveFilter on; what steers in a seaway): wave observer with its measurement low-pass, continuous-time with the continuous observer gain at the sampled observer's error poles, fed with the measured rudder, servo-law actuator a/(s+a), a = k1 k2, linearized, around the nominal ship, for the steering mode at initialization and waveFilterAnalysisFrequency (&lt; 0 when stable; 0 with waveFilter off)">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="waveFilterAnalysisFrequency" valueReference="63" causality="calculatedParameter" variability="fixed" initial="calculated" description="Wave frequency w0 of the wave observer in the waveFilter* analysis: waveFrequency when given, else the online estimator's starting value 0.6 rad/s (the estimate moves while the autopilot runs; the analysis does not follow it); 0 with waveFilter off">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <Include part="HeadingControl" firstReal="64" firstInteger="2" firstBoolean="10"/>
  </ModelVariables>
</fmiModelDescription>
