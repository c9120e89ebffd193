<?xml version="1.0" encoding="UTF-8"?>
<!-- NomotoShip: the one declaration of the ship FMU's interface (see
     model-descriptions/README.md). The build expands it, with the shared parts it
     includes and the ModelStructure derived, into the FMI 2.0 template and from that the
     FMI 3.0 description; the export layer reads the variable table and start values
     from the template, and build-fmu fills in the three @...@ placeholders. Keep min/max
     on the variables (not on
     types): the export layer enforces them. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="NomotoShip"
  guid="@GUID@"
  description="First-order Nomoto ship with rate- and angle-limited steering machine and Pierson-Moskowitz wave disturbance (Li, Cao, Li 2018, eqs. 1-11), or a JONSWAP sea seen at encounter frequencies"
  version="0.1.0"
  author="The LADRC ship autopilot FMU authors"
  copyright="Copyright (c) 2026 The LADRC ship autopilot FMU authors"
  license="MIT"
  generationTool="@GENERATION_TOOL@"
  generationDateAndTime="@GENERATION_DATE@"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="NomotoShip"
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
    <SimpleType name="LoadingCondition" description="Loading condition of the 57,000 dwt bulk carrier, Table 5 of the paper, by increasing draft">
      <Enumeration>
        <Item name="custom" value="0" description="use nomotoGain and nomotoTimeConstant"/>
        <Item name="ballast_6_3m" value="1" description="draft 6.3 m, 7.2 m/s"/>
        <Item name="ballast_6_8m" value="2" description="draft 6.8 m, 7.2 m/s"/>
        <Item name="ballast_8_0m" value="3" description="draft 8.0 m, 7.2 m/s"/>
        <Item name="half_9_5m" value="4" description="draft 9.5 m, 7.07 m/s"/>
        <Item name="half_10_0m" value="5" description="draft 10.0 m, 7.07 m/s"/>
        <Item name="half_10_5m" value="6" description="draft 10.5 m, 7.07 m/s"/>
        <Item name="full_10_9m" value="7" description="draft 10.9 m, 6.945 m/s"/>
        <Item name="full_11_4m" value="8" description="draft 11.4 m, 6.945 m/s"/>
        <Item name="full_12_8m" value="9" description="draft 12.8 m, 6.945 m/s"/>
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
        <Rule variable="nomotoGain" minExclusive="true"/>
        <Rule variable="nomotoTimeConstant" minExclusive="true"/>
      </Rules>
    </Tool>
  </VendorAnnotations>

  <ModelVariables>
    <Include part="ShipContract" firstReal="0"/>
    <ScalarVariable name="loadingCondition" valueReference="1" causality="parameter" variability="fixed" description="Table 5 loading condition (1..9 by increasing draft); 0 = custom nomotoGain and nomotoTimeConstant">
      <Enumeration declaredType="LoadingCondition" start="9"/>
    </ScalarVariable>
    <ScalarVariable name="nomotoGain" valueReference="20" causality="parameter" variability="fixed" description="Nomoto gain K, used when loadingCondition = custom">
      <Real unit="1/s" start="0.0702" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="nomotoTimeConstant" valueReference="21" causality="parameter" variability="fixed" description="Nomoto time constant T, used when loadingCondition = custom">
      <Real unit="s" start="141.6738" min="0" max="100000"/>
    </ScalarVariable>
    <Include part="Hull" only="steeringTimeConstant rudderLimit rudderRateLimit" firstReal="22">
      <Override variable="steeringTimeConstant" description="Time constant T_E of the steering machine (eq. 5)"/>
    </Include>
    <Include part="Seaway" only="significantWaveHeight waveDamping waveSeed waveHeadingGain waveYawGain" firstReal="25" firstInteger="0"/>
    <Include part="Hull" only="initialHeading" firstReal="29">
      <Override variable="initialHeading" description="Low-frequency heading at the start time (within 10 turns either way)"/>
    </Include>
    <ScalarVariable name="initialYawRate" valueReference="30" causality="parameter" variability="fixed" description="Low-frequency yaw rate at the start time">
      <Real unit="rad/s" displayUnit="deg/s" start="0" min="-1" max="1"/>
    </ScalarVariable>
    <Include part="Seaway" only="internalStepSize" firstReal="31"/>
    <ScalarVariable name="effectiveNomotoGain" valueReference="40" causality="calculatedParameter" variability="fixed" initial="calculated" description="Nomoto gain K in use (from the loading condition, or nomotoGain when custom)">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="effectiveNomotoTimeConstant" valueReference="41" causality="calculatedParameter" variability="fixed" initial="calculated" description="Nomoto time constant T in use">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="draft" valueReference="42" causality="calculatedParameter" variability="fixed" initial="calculated" description="Draft of the loading condition (0 when custom)">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="loadingConditionSpeed" valueReference="43" causality="calculatedParameter" variability="fixed" initial="calculated" description="Speed of the loading condition in Table 5 (0 when custom); the encounter frequency uses shipSpeed">
      <Real unit="m/s"/>
    </ScalarVariable>
    <Include part="Seaway" only="wavePeakFrequency waveGain" firstReal="44"/>
    <Include part="JonswapSea" only="waveSpectrum jonswapGamma waveComponents" firstReal="32" firstInteger="2"/>
    <ScalarVariable name="shipSpeed" valueReference="33" causality="parameter" variability="fixed" description="Speed through the water U for the encounter frequency of the JONSWAP sea (default: 6.945 m/s, the default loading condition's speed in Table 5; at most 25 m/s, about 50 kn, beyond any displacement ship)">
      <Real unit="m/s" start="6.945" min="0" max="25"/>
    </ScalarVariable>
    <Include part="JonswapSea" only="waveDirection" firstReal="34"/>
    <Include part="Seaway" only="peakEncounterFrequency" firstReal="9"/>
  </ModelVariables>

</fmiModelDescription>
