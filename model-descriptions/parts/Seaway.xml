<?xml version="1.0" encoding="UTF-8"?>
<!-- The sea of both hulls (crate ship-waves): its height, the linear wave model's damping, the noise seed and the gains from the wave output to the heading and the yaw acceleration.
     Included in a declaration by <Include part="Seaway" firstReal=".." ...>: see
     model-descriptions/README.md. -->
<Part name="Seaway">
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="rad/m"><BaseUnit rad="1" m="-1"/></Unit>
    <Unit name="rad/(m.s2)"><BaseUnit rad="1" m="-1" s="-2"/></Unit>
  </UnitDefinitions>
  <!-- Rules of the fmi2-export tool (its VendorAnnotations). -->
  <Rules>
    <Rule variable="waveDamping" minExclusive="true"/>
  </Rules>
  <ModelVariables>
    <ScalarVariable name="significantWaveHeight" causality="parameter" variability="fixed" description="Significant wave height Hs of the sea (Pierson-Moskowitz for linearModel, JONSWAP for jonswap); 0 = calm water">
      <Real unit="m" start="0" min="0" max="20"/>
    </ScalarVariable>
    <ScalarVariable name="waveDamping" causality="parameter" variability="fixed" description="Relative damping lambda of the linear wave model (eq. 10)">
      <Real start="0.2567" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="waveSeed" causality="parameter" variability="fixed" description="Seed of the white noise (linearModel) or of the harmonics (jonswap)">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="waveHeadingGain" causality="parameter" variability="fixed" description="Gain from y_w to the wave-frequency heading (default: about 1 deg standard deviation at Hs = 7 m)">
      <Real unit="rad/m" start="0.0164" min="-1" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="waveYawGain" causality="parameter" variability="fixed" description="Gain from y_w to the yaw-acceleration disturbance w(t) of eq. 3 (default: about 0.5 deg standard deviation of low-frequency heading at Hs = 7 m, full load, rudder amidships)">
      <Real unit="rad/(m.s2)" start="0.0003" min="-1" max="1"/>
    </ScalarVariable>
  </ModelVariables>
</Part>
