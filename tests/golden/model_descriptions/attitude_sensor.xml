<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="attitude_sensor" guid="{b3cd3205-20e4-d290-ea5d-d65611327f11}" description="Sampled attitude and angular-velocity sensor with seeded noise (physics.md 4.7)." generationTool="delta-cosim fmu-kit" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="attitude_sensor" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="1"/>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusDiscard" description="Discarded calls"/>
    <Category name="logStatusError" description="Errors (always logged)"/>
    <Category name="logStatusFatal" description="Fatal errors (always logged)"/>
    <Category name="logAll" description="Everything else: calls that succeeded"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.001"/>
  <VendorAnnotations><Tool name="delta-cosim"><Rate period="1/1000" seconds="0.001" parameter="period"/></Tool></VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="period" valueReference="0" description="Sampling period (&gt; 0); it samples on this clock whatever the communication step" causality="parameter" variability="fixed" initial="exact"> <!-- index 1 -->
      <Real start="0.001" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="noise" valueReference="1" description="Add seeded Gaussian noise" causality="parameter" variability="fixed" initial="exact"> <!-- index 2 -->
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_R" valueReference="2" description="Attitude noise: R_m = R exp(n^), n ~ N(0, sigma_R^2 1)" causality="parameter" variability="fixed" initial="exact"> <!-- index 3 -->
      <Real start="0.001" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_omega" valueReference="3" description="Angular-velocity noise standard deviation" causality="parameter" variability="fixed" initial="exact"> <!-- index 4 -->
      <Real start="0.001" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="seed" valueReference="4" description="Noise seed (same seed, same noise)" causality="parameter" variability="fixed" initial="exact"> <!-- index 5 -->
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="R[1,1]" valueReference="10" description="True attitude R" causality="input" variability="continuous"> <!-- index 6 -->
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R[1,2]" valueReference="11" description="True attitude R" causality="input" variability="continuous"> <!-- index 7 -->
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R[1,3]" valueReference="12" description="True attitude R" causality="input" variability="continuous"> <!-- index 8 -->
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R[2,1]" valueReference="13" description="True attitude R" causality="input" variability="continuous"> <!-- index 9 -->
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R[2,2]" valueReference="14" description="True attitude R" causality="input" variability="continuous"> <!-- index 10 -->
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R[2,3]" valueReference="15" description="True attitude R" causality="input" variability="continuous"> <!-- index 11 -->
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R[3,1]" valueReference="16" description="True attitude R" causality="input" variability="continuous"> <!-- index 12 -->
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R[3,2]" valueReference="17" description="True attitude R" causality="input" variability="continuous"> <!-- index 13 -->
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R[3,3]" valueReference="18" description="True attitude R" causality="input" variability="continuous"> <!-- index 14 -->
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="omega[1]" valueReference="19" description="True body angular velocity" causality="input" variability="continuous"> <!-- index 15 -->
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="omega[2]" valueReference="20" description="True body angular velocity" causality="input" variability="continuous"> <!-- index 16 -->
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="omega[3]" valueReference="21" description="True body angular velocity" causality="input" variability="continuous"> <!-- index 17 -->
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="R_m[1,1]" valueReference="30" description="Measured attitude R_m = R exp(n^)" causality="output" variability="discrete" initial="calculated"> <!-- index 18 -->
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_m[1,2]" valueReference="31" description="Measured attitude R_m = R exp(n^)" causality="output" variability="discrete" initial="calculated"> <!-- index 19 -->
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_m[1,3]" valueReference="32" description="Measured attitude R_m = R exp(n^)" causality="output" variability="discrete" initial="calculated"> <!-- index 20 -->
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_m[2,1]" valueReference="33" description="Measured attitude R_m = R exp(n^)" causality="output" variability="discrete" initial="calculated"> <!-- index 21 -->
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_m[2,2]" valueReference="34" description="Measured attitude R_m = R exp(n^)" causality="output" variability="discrete" initial="calculated"> <!-- index 22 -->
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_m[2,3]" valueReference="35" description="Measured attitude R_m = R exp(n^)" causality="output" variability="discrete" initial="calculated"> <!-- index 23 -->
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_m[3,1]" valueReference="36" description="Measured attitude R_m = R exp(n^)" causality="output" variability="discrete" initial="calculated"> <!-- index 24 -->
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_m[3,2]" valueReference="37" description="Measured attitude R_m = R exp(n^)" causality="output" variability="discrete" initial="calculated"> <!-- index 25 -->
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_m[3,3]" valueReference="38" description="Measured attitude R_m = R exp(n^)" causality="output" variability="discrete" initial="calculated"> <!-- index 26 -->
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="omega_m[1]" valueReference="39" description="Measured angular velocity" causality="output" variability="discrete" initial="calculated"> <!-- index 27 -->
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="omega_m[2]" valueReference="40" description="Measured angular velocity" causality="output" variability="discrete" initial="calculated"> <!-- index 28 -->
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="omega_m[3]" valueReference="41" description="Measured angular velocity" causality="output" variability="discrete" initial="calculated"> <!-- index 29 -->
      <Real unit="rad/s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="18" dependencies="6 7 8 9 10 11 12 13 14"/>
      <Unknown index="19" dependencies="6 7 8 9 10 11 12 13 14"/>
      <Unknown index="20" dependencies="6 7 8 9 10 11 12 13 14"/>
      <Unknown index="21" dependencies="6 7 8 9 10 11 12 13 14"/>
      <Unknown index="22" dependencies="6 7 8 9 10 11 12 13 14"/>
      <Unknown index="23" dependencies="6 7 8 9 10 11 12 13 14"/>
      <Unknown index="24" dependencies="6 7 8 9 10 11 12 13 14"/>
      <Unknown index="25" dependencies="6 7 8 9 10 11 12 13 14"/>
      <Unknown index="26" dependencies="6 7 8 9 10 11 12 13 14"/>
      <Unknown index="27" dependencies="15"/>
      <Unknown index="28" dependencies="16"/>
      <Unknown index="29" dependencies="17"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="18" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14"/>
      <Unknown index="27" dependencies="1 2 3 4 5 15"/>
      <Unknown index="28" dependencies="1 2 3 4 5 16"/>
      <Unknown index="29" dependencies="1 2 3 4 5 17"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
