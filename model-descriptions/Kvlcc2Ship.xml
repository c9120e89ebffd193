<?xml version="1.0" encoding="UTF-8"?>
<!-- Kvlcc2Ship: the one declaration of the KVLCC2 ship FMU's interface (see
     model-descriptions/README.md). The build expands it, with the shared parts it
     includes and the ModelStructure derived, into the FMI 2.0 template and from that the
     FMI 3.0 description; the export layer reads the variable table and start values
     from the template, and build-fmu fills in the three @...@ placeholders. Keep min/max
     on the variables (not on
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
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
  </UnitDefinitions>

  <TypeDefinitions>
    <SimpleType name="Scale" description="Which KVLCC2: the 7 m free-running model or the full-scale ship, Froude-scaled from it">
      <Enumeration>
        <Item name="model7m" value="1" description="the 7 m model of the MMG paper's free-running tests, U0 = 1.179 m/s"/>
        <Item name="fullScale" value="2" description="the 320 m ship, geometrically similar, U0 = 15.5 kn"/>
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
      </Rules>
    </Tool>
  </VendorAnnotations>

  <ModelVariables>
    <Include part="ShipContract" firstReal="0">
      <Override variable="rudderCommand" description="Commanded rudder angle to the steering gear; positive turns to increasing heading (starboard helm, the MMG paper's positive delta)"/>
      <Override variable="lowFrequencyHeading" description="Heading psi of the MMG model (without the wave-frequency heading), wrapped to [0, 2 pi)"/>
      <Override variable="waveHeading" description="Wave-frequency heading waveHeadingGain * y_w (the gain Froude-scaled to the chosen scale)"/>
      <Override variable="waveYawAcceleration" description="Low-frequency wave yaw-acceleration disturbance w(t) = waveYawGain * y_w added to the yaw acceleration r' (the gain Froude-scaled to the chosen scale)"/>
      <Override variable="lowFrequencyYawRate" description="Yaw rate r of the MMG model"/>
    </Include>
    <Include part="Seaway" only="peakEncounterFrequency" firstReal="9">
      <Override variable="peakEncounterFrequency" description="Frequency at which the ship meets the spectrum's peak now, |wp - wp^2 V / g| with V the ship's velocity along the waves (jonswap); wavePeakFrequency for linearModel; 0 in calm water"/>
    </Include>
    <ScalarVariable name="surgeVelocity" valueReference="10" causality="output" variability="continuous" initial="calculated" description="Surge velocity u (forward)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="swayVelocity" valueReference="11" causality="output" variability="continuous" initial="calculated" description="Sway velocity v_m at midship (positive to starboard)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="speed" valueReference="12" causality="output" variability="continuous" initial="calculated" description="Speed through the water U = sqrt(u^2 + v_m^2)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="driftAngle" valueReference="13" causality="output" variability="continuous" initial="calculated" description="Drift angle beta = atan2(-v_m, u) at midship (MMG sign: positive in a starboard turn)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="northPosition" valueReference="14" causality="output" variability="continuous" initial="calculated" description="North position of midship from the start">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="eastPosition" valueReference="15" causality="output" variability="continuous" initial="calculated" description="East position of midship from the start">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="continuousHeading" valueReference="16" causality="output" variability="continuous" initial="calculated" description="Measured heading as heading, but continuous (not wrapped: counts turns)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="scale" valueReference="1" causality="parameter" variability="fixed" description="The ship: model7m (the 7 m free-running model of the MMG paper) or fullScale (320 m, Froude-scaled from it)">
      <Enumeration declaredType="Scale" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="propellerSpeed" valueReference="20" causality="parameter" variability="fixed" description="Propeller speed n at the chosen scale; 0 = the self-propulsion point at the approach speed (10.4 1/s for the 7 m model, 1.538 1/s at full scale)">
      <Real unit="1/s" start="0" min="0" max="200"/>
    </ScalarVariable>
    <Include part="Hull" only="steeringTimeConstant rudderLimit rudderRateLimit" firstReal="22">
      <Override variable="steeringTimeConstant" description="Time constant of the steering gear's lag, given at full scale (Froude-scaled for the 7 m model)" start="1"/>
      <Override variable="rudderLimit" description="Rudder angle limit (35 deg)"/>
      <Override variable="rudderRateLimit" description="Rudder rate limit, given at full scale (IMO 2.32 deg/s; Froude-scaled for the 7 m model: 15.7 deg/s)" start="0.040491638646268445"/>
    </Include>
    <Include part="Seaway" only="significantWaveHeight waveDamping waveSeed waveHeadingGain waveYawGain" firstReal="25" firstInteger="0">
      <Override variable="significantWaveHeight" description="Significant wave height Hs of the sea at the chosen scale (Pierson-Moskowitz for linearModel, JONSWAP for jonswap); 0 = calm water"/>
      <Override variable="waveHeadingGain" description="Gain from y_w to the wave-frequency heading, given at full scale (default: NomotoShip's 0.0164 rad/m Froude-scaled from 185 m to 320 m; x 320/L at the chosen scale)" start="0.00948125"/>
      <Override variable="waveYawGain" description="Gain from y_w to the yaw-acceleration disturbance w(t), given at full scale (default: NomotoShip's 0.0003 Froude-scaled from 185 m to 320 m; x (320/L)^2 at the chosen scale)" start="0.00010026855468749999"/>
    </Include>
    <Include part="Hull" only="initialHeading" firstReal="29">
      <Override variable="initialHeading" description="Heading at the start time (within 10 turns either way); the ship starts straight ahead at the approach speed"/>
    </Include>
    <Include part="Seaway" only="internalStepSize" firstReal="31">
      <Override variable="internalStepSize" description="Fixed internal RK4 step and white-noise sample period; trajectories are identical for communication steps that are multiples of it" start="0.05"/>
    </Include>
    <ScalarVariable name="shipLength" valueReference="40" causality="calculatedParameter" variability="fixed" initial="calculated" description="Length between perpendiculars L of the chosen scale">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="serviceSpeed" valueReference="41" causality="calculatedParameter" variability="fixed" initial="calculated" description="Approach speed U0 of the chosen scale (Froude number 0.142: 1.179 m/s for the 7 m model, 15.5 kn at full scale), the initial speed">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="effectivePropellerSpeed" valueReference="42" causality="calculatedParameter" variability="fixed" initial="calculated" description="Propeller speed n in use (propellerSpeed, or the self-propulsion point when 0)">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="effectiveRudderRateLimit" valueReference="43" causality="calculatedParameter" variability="fixed" initial="calculated" description="Rudder rate limit in use at the chosen scale">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="effectiveSteeringTimeConstant" valueReference="46" causality="calculatedParameter" variability="fixed" initial="calculated" description="Steering time constant in use at the chosen scale">
      <Real unit="s"/>
    </ScalarVariable>
    <Include part="Seaway" only="wavePeakFrequency waveGain" firstReal="44">
      <Override variable="wavePeakFrequency" description="Peak frequency wp of the spectrum (the same for both spectra; 0 in calm water)"/>
    </Include>
    <Include part="JonswapSea" only="waveSpectrum jonswapGamma waveComponents" firstReal="32" firstInteger="2">
      <Override variable="waveSpectrum" description="The sea: linearModel (default) or jonswap (harmonics at their encounter frequencies)"/>
      <Override variable="jonswapGamma" description="Peak enhancement factor gamma of the JONSWAP spectrum (1 = Pierson-Moskowitz; used when waveSpectrum = jonswap)"/>
      <Override variable="waveComponents" description="Number of harmonics of the JONSWAP sea, one per equal-energy band (used when waveSpectrum = jonswap)"/>
    </Include>
    <Include part="JonswapSea" only="waveDirection" firstReal="34"/>
  </ModelVariables>

</fmiModelDescription>
