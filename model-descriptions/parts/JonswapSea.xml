<?xml version="1.0" encoding="UTF-8"?>
<!-- The choice of the sea's spectrum, the JONSWAP sea's shape and harmonics and the waves' direction (crate ship-waves).
     Included in a declaration in pieces by <Include part="JonswapSea" only=".." firstReal=".." ...>: see
     model-descriptions/README.md. -->
<Part name="JonswapSea">
  <UnitDefinitions>
    <Unit name="rad"><BaseUnit rad="1"/><DisplayUnit name="deg" factor="57.29577951308232"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="WaveSpectrum" description="How the sea is made">
      <Enumeration>
        <Item name="linearModel" value="1" description="the paper's second-order linear wave model driven by white noise (eqs. 8, 10), fitted to the Pierson-Moskowitz spectrum; no encounter shift"/>
        <Item name="jonswap" value="2" description="a JONSWAP spectrum (DNV-RP-C205) as a sum of waveComponents seeded harmonics seen at their encounter frequencies, scaled to the variance of the linear model's y_w"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <ModelVariables>
    <ScalarVariable name="waveSpectrum" causality="parameter" variability="fixed" description="The sea: linearModel (the paper's, default) or jonswap (harmonics at their encounter frequencies)">
      <Enumeration declaredType="WaveSpectrum" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="jonswapGamma" causality="parameter" variability="fixed" description="Peak enhancement factor gamma of the JONSWAP spectrum (1 = Pierson-Moskowitz; used when waveSpectrum = jonswap). The range 1..5 is that of DNV-RP-C205's gamma(Tp, Hs), in which Goda's normalisation keeps the area within 1 %">
      <Real start="3.3" min="1" max="5"/>
    </ScalarVariable>
    <ScalarVariable name="waveComponents" causality="parameter" variability="fixed" description="Number of harmonics of the JONSWAP sea, one per equal-energy band (used when waveSpectrum = jonswap): fewer than 100 give a visibly lumpy spectrum, more than 5000 cost 25 times the default for nothing">
      <Integer start="200" min="100" max="5000"/>
    </ScalarVariable>
    <ScalarVariable name="waveDirection" causality="parameter" variability="fixed" description="Direction the waves travel towards, in the heading frame (0 = north, clockwise); pi with heading 0 is head seas (used when waveSpectrum = jonswap)">
      <Real unit="rad" displayUnit="deg" start="3.141592653589793" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
  </ModelVariables>
</Part>
