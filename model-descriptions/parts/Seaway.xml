<?xml version="1.0" encoding="UTF-8"?>
<!-- The sea of both hulls (crate ship-waves): its height, the linear wave model's damping, the noise seed, the gains from the wave output to the heading and the yaw acceleration, the internal time grid, the spectrum's peak and the frequency the ship meets it at.
     Included in a declaration in pieces by <Include part="Seaway" only=".." firstReal=".." ...>: see
     model-descriptions/README.md. -->
<Part name="Seaway">
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="rad/m"><BaseUnit rad="1" m="-1"/></Unit>
    <Unit name="rad/(m.s2)"><BaseUnit rad="1" m="-1" s="-2"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/><DisplayUnit name="deg/s" factor="57.29577951308232"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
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
    <ScalarVariable name="internalStepSize" causality="parameter" variability="fixed" description="Fixed internal integration step and white-noise sample period; trajectories are identical for communication steps that are multiples of it">
      <Real unit="s" start="0.01" min="0.0001" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="peakEncounterFrequency" causality="output" variability="continuous" initial="calculated" description="Frequency at which the ship meets the spectrum's peak now, |wp - wp^2 U cos(beta) / g| (jonswap); wavePeakFrequency for linearModel (no encounter shift); 0 in calm water">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wavePeakFrequency" causality="calculatedParameter" variability="fixed" initial="calculated" description="Peak frequency wp of the spectrum (eq. 9, the same for both spectra; 0 in calm water)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="waveGain" causality="calculatedParameter" variability="fixed" initial="calculated" description="Gain Kw = 2 lambda wp sqrt(S(wp)) of the linear wave model (0 in calm water)">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
</Part>
