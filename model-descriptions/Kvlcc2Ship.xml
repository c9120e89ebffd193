<?xml version="1.0" encoding="UTF-8"?>
<!-- Kvlcc2Ship: the interface of the KVLCC2 ship FMU. This file is the one source of
     truth: the FMU's build script derives value references from it, the export layer
     reads the variable table and start values from it, and build-fmu fills in the three
     @...@ placeholders when it packages the FMU. Keep min/max on the variables (not on
     types): the export layer enforces them. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Kvlcc2Ship"
  guid="@GUID@"
  description="KVLCC2 tanker by the MMG standard method (Yasukawa and Yoshimura 2015), 3 DOF at midship, 7 m model or 320 m ship, with a rate- and angle-limited steering gear, in NomotoShip's Pierson-Moskowitz or JONSWAP sea"
  version="0.1.0"
  author="The LADRC ship autopilot FMU authors"
  copyright="Copyright (c) 2026 The LADRC ship autopilot FMU authors"
  license="MIT"
  generationTool="@GENERATION_TOOL@"
  generationDateAndTime="@GENERATION_DATE@"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="Kvlcc2Ship"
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
    <Unit name="rad/s2"><BaseUnit s="-2" rad="1"/><DisplayUnit name="deg/s2" factor="57.29577951308232"/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="rad/m"><BaseUnit rad="1" m="-1"/></Unit>
    <Unit name="rad/(m.s2)"><BaseUnit rad="1" m="-1" s="-2"/></Unit>
  </UnitDefinitions>

  <TypeDefinitions>
    <SimpleType name="Scale" description="Which KVLCC2: the 7 m free-running model or the full-scale ship, Froude-scaled from it">
      <Enumeration>
        <Item name="model7m" value="1" description="the 7 m model of the MMG paper's free-running tests, U0 = 1.179 m/s"/>
        <Item name="fullScale" value="2" description="the 320 m ship, geometrically similar, U0 = 15.5 kn"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="WaveSpectrum" description="How the sea is made">
      <Enumeration>
        <Item name="linearModel" value="1" description="NomotoShip's second-order linear wave model driven by white noise, fitted to the Pierson-Moskowitz spectrum; no encounter shift"/>
        <Item name="jonswap" value="2" description="a JONSWAP spectrum (DNV-RP-C205) as a sum of waveComponents seeded harmonics seen at their encounter frequencies, scaled to the variance of the linear model's y_w"/>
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
        <Rule variable="steeringTimeConstant" minExclusive="true"/>
        <Rule variable="rudderLimit" minExclusive="true"/>
        <Rule variable="rudderRateLimit" minExclusive="true"/>
        <Rule variable="waveDamping" minExclusive="true"/>
      </Rules>
    </Tool>
  </VendorAnnotations>

  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="rudderCommand" valueReference="0" causality="input" variability="continuous" description="Commanded rudder angle to the steering gear; positive turns to increasing heading (starboard helm, the MMG paper's positive delta)">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="heading" valueReference="1" causality="output" variability="continuous" initial="calculated" description="Measured heading: low-frequency plus wave-frequency motion, wrapped to [0, 2 pi) like a gyrocompass">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="yawRate" valueReference="2" causality="output" variability="continuous" initial="calculated" description="Total yaw rate: low-frequency rate r plus the rate of the wave-frequency heading (linearModel: without the white-noise feedthrough of the wave model; jonswap: its exact derivative)">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="rudderAngle" valueReference="3" causality="output" variability="continuous" initial="calculated" description="Actual rudder angle delta of the steering gear">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="lowFrequencyHeading" valueReference="4" causality="output" variability="continuous" initial="calculated" description="Heading psi of the MMG model (without the wave-frequency heading), wrapped to [0, 2 pi)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="waveHeading" valueReference="5" causality="output" variability="continuous" initial="calculated" description="Wave-frequency heading waveHeadingGain * y_w (the gain Froude-scaled to the chosen scale)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="waveYawAcceleration" valueReference="6" causality="output" variability="continuous" initial="calculated" description="Low-frequency wave yaw-acceleration disturbance w(t) = waveYawGain * y_w added to the yaw acceleration r' (the gain Froude-scaled to the chosen scale)">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="lowFrequencyYawRate" valueReference="7" causality="output" variability="continuous" initial="calculated" description="Yaw rate r of the MMG model">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="waveElevationResponse" valueReference="8" causality="output" variability="continuous" initial="calculated" description="Wave output y_w: x_w2 of the linear wave model, or the JONSWAP harmonic sum scaled to the same variance; in the units of the spectrum">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="peakEncounterFrequency" valueReference="9" causality="output" variability="continuous" initial="calculated" description="Frequency at which the ship meets the spectrum's peak now, |wp - wp^2 V / g| with V the ship's velocity along the waves (jonswap); wavePeakFrequency for linearModel; 0 in calm water">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="surgeVelocity" valueReference="10" causality="output" variability="continuous" initial="calculated" description="Surge velocity u (forward)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="swayVelocity" valueReference="11" causality="output" variability="continuous" initial="calculated" description="Sway velocity v_m at midship (positive to starboard)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="speed" valueReference="12" causality="output" variability="continuous" initial="calculated" description="Speed through the water U = sqrt(u^2 + v_m^2)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="driftAngle" valueReference="13" causality="output" variability="continuous" initial="calculated" description="Drift angle beta = atan2(-v_m, u) at midship (MMG sign: positive in a starboard turn)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="northPosition" valueReference="14" causality="output" variability="continuous" initial="calculated" description="North position of midship from the start">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="eastPosition" valueReference="15" causality="output" variability="continuous" initial="calculated" description="East position of midship from the start">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="continuousHeading" valueReference="16" causality="output" variability="continuous" initial="calculated" description="Measured heading as heading, but continuous (not wrapped: counts turns)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="scale" valueReference="1" causality="parameter" variability="fixed" description="The ship: model7m (the 7 m free-running model of the MMG paper) or fullScale (320 m, Froude-scaled from it)">
      <Enumeration declaredType="Scale" start="2"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="propellerSpeed" valueReference="20" causality="parameter" variability="fixed" description="Propeller speed n at the chosen scale; 0 = the self-propulsion point at the approach speed (10.4 1/s for the 7 m model, 1.538 1/s at full scale)">
      <Real unit="1/s" start="0" min="0" max="200"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="steeringTimeConstant" valueReference="22" causality="parameter" variability="fixed" description="Time constant of the steering gear's lag, given at full scale (Froude-scaled for the 7 m model)">
      <Real unit="s" start="1" min="0" max="100"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="rudderLimit" valueReference="23" causality="parameter" variability="fixed" description="Rudder angle limit (35 deg)">
      <Real unit="rad" displayUnit="deg" start="0.6108652381980153" min="0" max="1.5707963267948966"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="rudderRateLimit" valueReference="24" causality="parameter" variability="fixed" description="Rudder rate limit, given at full scale (IMO 2.32 deg/s; Froude-scaled for the 7 m model: 15.7 deg/s)">
      <Real unit="rad/s" displayUnit="deg/s" start="0.040491638646268445" min="0" max="1"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="significantWaveHeight" valueReference="25" causality="parameter" variability="fixed" description="Significant wave height Hs of the sea at the chosen scale (Pierson-Moskowitz for linearModel, JONSWAP for jonswap); 0 = calm water">
      <Real unit="m" start="0" min="0" max="20"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="waveDamping" valueReference="26" causality="parameter" variability="fixed" description="Relative damping lambda of the linear wave model">
      <Real start="0.2567" min="0" max="10"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="waveSeed" valueReference="0" causality="parameter" variability="fixed" description="Seed of the white noise (linearModel) or of the harmonics (jonswap)">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="waveHeadingGain" valueReference="27" causality="parameter" variability="fixed" description="Gain from y_w to the wave-frequency heading, given at full scale (default: NomotoShip's 0.0164 rad/m Froude-scaled from 185 m to 320 m; x 320/L at the chosen scale)">
      <Real unit="rad/m" start="0.00948125" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="waveYawGain" valueReference="28" causality="parameter" variability="fixed" description="Gain from y_w to the yaw-acceleration disturbance w(t), given at full scale (default: NomotoShip's 0.0003 Froude-scaled from 185 m to 320 m; x (320/L)^2 at the chosen scale)">
      <Real unit="rad/(m.s2)" start="0.00010026855468749999" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="initialHeading" valueReference="29" causality="parameter" variability="fixed" description="Heading at the start time (within 10 turns either way); the ship starts straight ahead at the approach speed">
      <Real unit="rad" displayUnit="deg" start="0" min="-62.83185307179586" max="62.83185307179586"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="internalStepSize" valueReference="31" causality="parameter" variability="fixed" description="Fixed internal RK4 step and white-noise sample period; trajectories are identical for communication steps that are multiples of it">
      <Real unit="s" start="0.05" min="0.0001" max="1"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="shipLength" valueReference="40" causality="calculatedParameter" variability="fixed" initial="calculated" description="Length between perpendiculars L of the chosen scale">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="serviceSpeed" valueReference="41" causality="calculatedParameter" variability="fixed" initial="calculated" description="Approach speed U0 of the chosen scale (Froude number 0.142: 1.179 m/s for the 7 m model, 15.5 kn at full scale), the initial speed">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="effectivePropellerSpeed" valueReference="42" causality="calculatedParameter" variability="fixed" initial="calculated" description="Propeller speed n in use (propellerSpeed, or the self-propulsion point when 0)">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="effectiveRudderRateLimit" valueReference="43" causality="calculatedParameter" variability="fixed" initial="calculated" description="Rudder rate limit in use at the chosen scale">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="effectiveSteeringTimeConstant" valueReference="46" causality="calculatedParameter" variability="fixed" initial="calculated" description="Steering time constant in use at the chosen scale">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="wavePeakFrequency" valueReference="44" causality="calculatedParameter" variability="fixed" initial="calculated" description="Peak frequency wp of the spectrum (the same for both spectra; 0 in calm water)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="waveGain" valueReference="45" causality="calculatedParameter" variability="fixed" initial="calculated" description="Gain Kw = 2 lambda wp sqrt(S(wp)) of the linear wave model (0 in calm water)">
      <Real/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="waveSpectrum" valueReference="2" causality="parameter" variability="fixed" description="The sea: linearModel (default) or jonswap (harmonics at their encounter frequencies)">
      <Enumeration declaredType="WaveSpectrum" start="1"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="jonswapGamma" valueReference="32" causality="parameter" variability="fixed" description="Peak enhancement factor gamma of the JONSWAP spectrum (1 = Pierson-Moskowitz; used when waveSpectrum = jonswap)">
      <Real start="3.3" min="1" max="5"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="waveComponents" valueReference="3" causality="parameter" variability="fixed" description="Number of harmonics of the JONSWAP sea, one per equal-energy band (used when waveSpectrum = jonswap)">
      <Integer start="200" min="100" max="5000"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="waveDirection" valueReference="34" causality="parameter" variability="fixed" description="Direction the waves travel towards, in the heading frame (0 = north, clockwise); pi with heading 0 is head seas (used when waveSpectrum = jonswap)">
      <Real unit="rad" displayUnit="deg" start="3.141592653589793" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies=""/>
      <Unknown index="3" dependencies=""/>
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
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2"/>
      <Unknown index="3"/>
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
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
